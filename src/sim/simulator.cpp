#include "fuzzyforce/sim/simulator.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/build.hpp"

namespace fuzzyforce {

namespace {

// a start closer to the surface than this counts as on it (rigid models), m
constexpr double kOnSurfaceTol = 1e-9;
// free flight: a penetration beyond this ends the flight with an impact, m
constexpr double kImpactTol = 1e-12;
// rigid_unilateral: rebound speeds below this stick (ends a Zeno sequence of bounces), m/s
constexpr double kStickSpeed = 1e-6;
// contact transitions located inside one step before the step gives up locating more
constexpr int kMaxEventsPerStep = 8;
// bisection steps locating a transition: 2^-50 of dt
constexpr int kEventBisections = 50;
// algebraic-loop secant iterations
constexpr int kMaxLoopIterations = 30;

void size_sample(SimSample& s, int n, int m) {
  s.q = VectorQ::Zero(n);
  s.dq = VectorQ::Zero(n);
  s.qdd = VectorQ::Zero(n);
  s.x = VectorX::Zero(m);
  s.xdot = VectorX::Zero(m);
  s.xddot = VectorX::Zero(m);
  s.ref = make_reference();
  s.force = VectorX::Zero(m);
  s.normal = VectorX::Zero(m);
  s.tangent = VectorX::Zero(m);
  s.fdist = VectorX::Zero(m);
  s.tau = VectorQ::Zero(n);
  s.ctrl.tau = VectorQ::Zero(n);
}

}  // namespace

Simulator::~Simulator() = default;

Simulator::Simulator(const Scenario& sc) : sc_(sc), trajectory_(sc.trajectory) {
  const std::string& src = sc.source;
  try {
    plant_ = make_robot(sc.robot);
    nominal_ = make_robot(sc.robot);
    surface_ = make_surface(sc.surface);
    controller_ = make_controller(sc.controller, *nominal_, make_force_targets(sc.force));
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(fmt::format("{}: {}", src, e.what()));
  }
  dt_ = sc.simulation.dt;
  n_steps_ = std::llround(sc.simulation.duration / dt_);
  control_every_ =
      sc.simulation.control_period > 0.0 ? std::llround(sc.simulation.control_period / dt_) : 0;
  if (sc.simulation.control_period > 0.0 && control_every_ < 1) control_every_ = 1;

  const int n = plant_->dof(), m = plant_->task_dim();
  size_sample(now_, n, m);
  size_sample(stage_, n, m);
  size_sample(probe_, n, m);
  pd_ = make_data(*plant_);
  sq_.closest = VectorX::Zero(m);
  sq_.normal = VectorX::Zero(m);
  sq_.tangent = VectorX::Zero(m);
  sq_.hessian = MatrixX::Zero(m, m);
  cin_ = make_control_input(*plant_);
  llt_ = Eigen::LLT<MatrixQ>(n);
  held_tau_ = VectorQ::Zero(n);
  controller_->activate();

  // start state
  VectorQ q(n), dq = VectorQ::Zero(n);
  if (sc.initial.at_reference) {
    Reference r0 = make_reference();
    trajectory_.evaluate(0.0, r0);
    if (!plant_->inverse_kinematics(r0.x, sc.initial.elbow_positive, q)) {
      throw ScenarioError(fmt::format(
          "{}: initial.at: the reference at t = 0, ({:.6g}, {:.6g}) m, is out of reach of the arm",
          src, r0.x[0], r0.x[1]));
    }
  } else {
    for (int i = 0; i < n; ++i) q[i] = sc.initial.q[static_cast<size_t>(i)];
    if (!sc.initial.dq.empty()) {
      for (int i = 0; i < n; ++i) dq[i] = sc.initial.dq[static_cast<size_t>(i)];
    }
  }
  VectorX x0;
  plant_->forward_kinematics(q, x0);
  surface_->query(x0, sq_);
  const ContactModelType cm = sc.contact.model;
  if (is_rigid(cm)) {
    if (sq_.distance > kOnSurfaceTol ||
        (cm == ContactModelType::kRigidBilateral && std::abs(sq_.distance) > kOnSurfaceTol)) {
      throw ScenarioError(fmt::format(
          "{}: initial: a {} contact needs the end effector on the surface at t = 0, found it "
          "{:.3g} m {} it",
          src, to_string(cm), std::abs(sq_.distance), sq_.distance > 0 ? "inside" : "outside"));
    }
    contact_mode_ = std::abs(sq_.distance) <= kOnSurfaceTol;
  }
  Status st = evaluate(0.0, q, dq, true, 0.5 * dt_, contact_mode_, now_);
  if (st == Status::kOk && cm == ContactModelType::kRigidUnilateral && contact_mode_ &&
      now_.fn < 0.0) {
    contact_mode_ = false;
    st = evaluate(0.0, q, dq, true, 0.5 * dt_, contact_mode_, now_);
  }
  if (st != Status::kOk) {
    throw ScenarioError(fmt::format("{}: initial: the start state cannot be simulated ({})", src,
                                    to_string(st)));
  }
}

Simulator::Snapshot Simulator::snapshot() const {
  return Snapshot{k_, contact_mode_, openings_, impacts_, lambda_warm_, held_tau_, now_};
}

void Simulator::restore(const Snapshot& s) noexcept {
  k_ = s.k;
  contact_mode_ = s.contact_mode;
  openings_ = s.openings;
  impacts_ = s.impacts;
  lambda_warm_ = s.lambda_warm;
  held_tau_ = s.held_tau;
  now_ = s.now;
  failure_.clear();
}

bool Simulator::set_disturbance_magnitude(std::size_t index, double magnitude) noexcept {
  if (index >= sc_.disturbances.size()) return false;
  sc_.disturbances[index].magnitude = magnitude;
  return true;
}

bool Simulator::control_instant(long k) const noexcept {
  return control_every_ == 0 || k % control_every_ == 0;
}

void Simulator::set_failure(Status st, const char* where) noexcept {
  // the only allocation outside configure, and only once the run has already failed
  try {
    failure_ = fmt::format("{} at t = {:.6f} s ({}); q = ({:.6g}, {:.6g}), dq = ({:.6g}, {:.6g})",
                           to_string(st), now_.t, where, now_.q[0], now_.q[1], now_.dq[0],
                           now_.dq[1]);
  } catch (...) {
    failure_.clear();
  }
}

Status Simulator::control(SimSample& s) noexcept {
  cin_.t = s.t;
  cin_.q = s.q;
  cin_.dq = s.dq;
  cin_.force = s.force;
  cin_.normal = s.normal;
  cin_.x_d = s.ref.x;
  cin_.v_d = s.ref.v;
  cin_.a_d = s.ref.a;
  const Status st = controller_->update(cin_, s.ctrl);
  held_tau_ = s.ctrl.tau;
  s.tau = s.ctrl.tau;
  return st;
}

void Simulator::accelerations(SimSample& s) noexcept {
  // eq. 1 with the disturbance of Section 4: M qdd = tau + J^T (f + f_dist) - C dq - G
  VectorQ rhs = s.tau - pd_.c - pd_.g;
  rhs.noalias() += pd_.J.transpose() * (s.force + s.fdist);
  s.qdd = llt_.solve(rhs);
  s.xddot = pd_.Jdot_dq;
  s.xddot.noalias() += pd_.J * s.qdd;
}

Status Simulator::evaluate(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                           double t_dist, bool contact_mode, SimSample& out) noexcept {
  out.t = t;
  out.q = q;
  out.dq = dq;
  plant_->compute(q, dq, pd_);
  llt_.compute(pd_.M);
  if (llt_.info() != Eigen::Success) return Status::kSingular;
  out.x = pd_.x;
  out.xdot = pd_.xdot;
  surface_->query(pd_.x, sq_);
  out.normal = sq_.normal;
  out.tangent = sq_.tangent;
  out.delta = sq_.distance;
  trajectory_.evaluate(t, out.ref);

  // disturbance pulses, switched on and off by the step's midpoint (exact impulse when the
  // pulse edges fall on step boundaries)
  out.fdist.setZero();
  for (const auto& d : sc_.disturbances) {
    if (!(t_dist >= d.start && t_dist < d.start + d.duration)) continue;
    switch (d.direction) {
      case DisturbanceDirection::kOutwardNormal: out.fdist += d.magnitude * out.normal; break;
      case DisturbanceDirection::kInwardNormal: out.fdist -= d.magnitude * out.normal; break;
      case DisturbanceDirection::kTangent: out.fdist += d.magnitude * out.tangent; break;
      case DisturbanceDirection::kFixed: {
        const double nrm = std::hypot(d.vector[0], d.vector[1]);
        out.fdist[0] += d.magnitude * d.vector[0] / nrm;
        out.fdist[1] += d.magnitude * d.vector[1] / nrm;
        break;
      }
    }
  }

  out.contact_mode = contact_mode;
  out.loop_iterations = 0;
  out.loop_residual = 0.0;
  Status st = Status::kOk;
  if (is_rigid(sc_.contact.model) && contact_mode) {
    st = solve_rigid(t, q, dq, control_now, out);
  } else {
    const double ddelta = -out.normal.dot(out.xdot);
    out.fn = compliant_normal_force(sc_.contact, out.delta, ddelta);
    out.force = out.fn * out.normal;
    if (control_now) {
      st = control(out);
    } else {
      out.tau = held_tau_;
    }
    accelerations(out);
  }
  if (st != Status::kOk) return st;
  if (!out.qdd.allFinite()) return Status::kNonFinite;
  return Status::kOk;
}

Status Simulator::solve_rigid(double, const VectorQ&, const VectorQ&, bool control_now,
                              SimSample& out) noexcept {
  // constraint d(x) = 0 at acceleration level, with d_dot = -n^T x_dot and
  // d_ddot = -n^T x_ddot + x_dot^T H x_dot (H: Hessian of d), Baumgarte-stabilised:
  // r(lambda) = d_ddot + 2 w d_dot + w^2 d = 0, lambda the signed normal force
  const double w = sc_.contact.baumgarte_frequency;
  const double d = out.delta;
  const double d_dot = -out.normal.dot(out.xdot);
  const double curv = out.xdot.dot(sq_.hessian * out.xdot);
  const double bias = curv + 2.0 * w * d_dot + w * w * d;
  Status st = Status::kOk;
  auto residual = [&](double lambda) noexcept {
    out.fn = lambda;
    out.force = lambda * out.normal;
    if (control_now) {
      st = control(out);
    } else {
      out.tau = held_tau_;
    }
    accelerations(out);
    return -out.normal.dot(out.xddot) + bias;
  };
  // secant from the last solution; exact after one step when r is affine in lambda
  double l0 = lambda_warm_;
  double r0 = residual(l0);
  if (st != Status::kOk) return st;
  const double scale = 1.0 + std::abs(bias) + std::abs(out.normal.dot(out.xddot));
  if (std::abs(r0) <= 1e-14 * scale) {
    out.loop_residual = std::abs(r0);
    return Status::kOk;
  }
  double l1 = l0 + 1e-3 * (1.0 + std::abs(l0));
  double r1 = residual(l1);
  int it = 1;
  for (; it < kMaxLoopIterations; ++it) {
    if (st != Status::kOk) return st;
    if (std::abs(r1) <= 1e-14 * scale) break;
    const double den = r1 - r0;
    if (den == 0.0 || !std::isfinite(den)) break;
    const double l2 = l1 - r1 * (l1 - l0) / den;
    l0 = l1;
    r0 = r1;
    l1 = l2;
    r1 = residual(l1);
    if (std::abs(l1 - l0) <= 1e-14 * (1.0 + std::abs(l1))) break;
  }
  if (st != Status::kOk) return st;
  out.loop_iterations = it;
  out.loop_residual = std::abs(r1);
  if (!std::isfinite(l1) || std::abs(r1) > 1e-8 * scale) return Status::kNoConvergence;
  lambda_warm_ = l1;
  return Status::kOk;
}

Status Simulator::advance(double h, bool control_now, bool contact_mode, const SimSample& k1,
                          VectorQ& q, VectorQ& dq) noexcept {
  const double t = k1.t;
  const double t_dist = (static_cast<double>(k_) + 0.5) * dt_;
  if (sc_.simulation.integrator == IntegratorType::kSemiImplicitEuler) {
    dq += h * k1.qdd;
    q += h * dq;
    return Status::kOk;
  }
  // classical RK4 on (q, dq); the controller runs at every stage when control is continuous
  const VectorQ q0 = q, dq0 = dq;
  VectorQ sum_v = k1.dq, sum_a = k1.qdd;
  Status st = evaluate(t + 0.5 * h, q0 + 0.5 * h * k1.dq, dq0 + 0.5 * h * k1.qdd, control_now,
                       t_dist, contact_mode, stage_);
  if (st != Status::kOk) return st;
  sum_v += 2.0 * stage_.dq;
  sum_a += 2.0 * stage_.qdd;
  const VectorQ v2 = stage_.dq, a2 = stage_.qdd;
  st = evaluate(t + 0.5 * h, q0 + 0.5 * h * v2, dq0 + 0.5 * h * a2, control_now, t_dist,
                contact_mode, stage_);
  if (st != Status::kOk) return st;
  sum_v += 2.0 * stage_.dq;
  sum_a += 2.0 * stage_.qdd;
  const VectorQ v3 = stage_.dq, a3 = stage_.qdd;
  st = evaluate(t + h, q0 + h * v3, dq0 + h * a3, control_now, t_dist, contact_mode, stage_);
  if (st != Status::kOk) return st;
  sum_v += stage_.dq;
  sum_a += stage_.qdd;
  q = q0 + (h / 6.0) * sum_v;
  dq = dq0 + (h / 6.0) * sum_a;
  return Status::kOk;
}

void Simulator::impact(VectorQ& q, VectorQ& dq) noexcept {
  // Newton impact along n: dq+ = dq- + P M^-1 J^T n with n^T J dq+ = -e n^T J dq-
  plant_->compute(q, dq, pd_);
  llt_.compute(pd_.M);
  surface_->query(pd_.x, sq_);
  const double vn = sq_.normal.dot(pd_.xdot);  // < 0 while approaching the solid
  const double e = sc_.contact.restitution;
  if (vn < 0.0) {
    const VectorQ u = llt_.solve(VectorQ(pd_.J.transpose() * sq_.normal));
    const double inv_meff = sq_.normal.dot(pd_.J * u);
    dq += (-(1.0 + e) * vn / inv_meff) * u;
  }
  contact_mode_ = e == 0.0 || std::abs(e * vn) < kStickSpeed;
}

Status Simulator::step() noexcept {
  if (k_ >= n_steps_) return Status::kOk;
  const bool continuous = control_every_ == 0;
  const double t0 = static_cast<double>(k_) * dt_;
  const double t_dist = t0 + 0.5 * dt_;
  VectorQ q = now_.q, dq = now_.dq;
  Status st = Status::kOk;

  if (sc_.contact.model != ContactModelType::kRigidUnilateral) {
    st = advance(dt_, continuous, contact_mode_, now_, q, dq);
  } else {
    // unilateral: integrate, and locate an opening (lambda -> 0) or an impact (d -> 0) inside
    // the step by bisection on the sub-step length, then continue in the new mode
    const SimSample* k1 = &now_;
    double tc = t0, remaining = dt_;
    for (int events = 0; st == Status::kOk; ++events) {
      VectorQ qa = q, dqa = dq;
      st = advance(remaining, continuous, contact_mode_, *k1, qa, dqa);
      if (st != Status::kOk) break;
      st = evaluate(tc + remaining, qa, dqa, continuous, t_dist, contact_mode_, probe_);
      if (st != Status::kOk) break;
      const bool opens = contact_mode_ && probe_.fn < 0.0;
      const bool hits = !contact_mode_ && probe_.delta > kImpactTol;
      if (!(opens || hits) || events >= kMaxEventsPerStep) {
        q = qa;
        dq = dqa;
        break;
      }
      // bisection: lo keeps the old mode's sign, hi the new one's
      double lo = 0.0, hi = remaining;
      VectorQ qh = qa, dqh = dqa;
      for (int b = 0; b < kEventBisections && st == Status::kOk; ++b) {
        const double mid = 0.5 * (lo + hi);
        VectorQ qm = q, dqm = dq;
        st = advance(mid, continuous, contact_mode_, *k1, qm, dqm);
        if (st != Status::kOk) break;
        bool crossed;
        if (opens) {
          st = evaluate(tc + mid, qm, dqm, continuous, t_dist, true, probe_);
          crossed = probe_.fn < 0.0;
        } else {
          VectorX xm;
          plant_->forward_kinematics(qm, xm);
          surface_->query(xm, sq_);
          crossed = sq_.distance > 0.0;
        }
        if (crossed) {
          hi = mid;
          qh = qm;
          dqh = dqm;
        } else {
          lo = mid;
        }
      }
      if (st != Status::kOk) break;
      q = qh;
      dq = dqh;
      tc += hi;
      remaining -= hi;
      if (opens) {
        contact_mode_ = false;
        ++openings_;
      } else {
        impact(q, dq);
        ++impacts_;
      }
      st = evaluate(tc, q, dq, continuous, t_dist, contact_mode_, stage_);
      if (st == Status::kOk && contact_mode_ && stage_.fn < 0.0) {
        contact_mode_ = false;
        st = evaluate(tc, q, dq, continuous, t_dist, contact_mode_, stage_);
      }
      probe_ = stage_;
      k1 = &probe_;
      if (remaining <= 1e-12 * dt_) break;
    }
  }
  if (st != Status::kOk) {
    set_failure(st, "integrator stage");
    return st;
  }
  if (!q.allFinite() || !dq.allFinite()) {
    set_failure(Status::kNonFinite, "state after the step");
    return Status::kNonFinite;
  }
  ++k_;
  const double t1 = static_cast<double>(k_) * dt_;
  st = evaluate(t1, q, dq, control_instant(k_), t1 + 0.5 * dt_, contact_mode_, now_);
  if (st == Status::kOk && sc_.contact.model == ContactModelType::kRigidUnilateral &&
      contact_mode_ && now_.fn < 0.0) {
    contact_mode_ = false;
    ++openings_;
    st = evaluate(t1, q, dq, control_instant(k_), t1 + 0.5 * dt_, contact_mode_, now_);
  }
  if (st != Status::kOk) {
    set_failure(st, "evaluation after the step");
    return st;
  }
  return Status::kOk;
}

}  // namespace fuzzyforce
