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
    // the simulation integrates the true arm; the controller uses the nominal one (Remark 3)
    plant_ = make_robot(sc.plant_given ? sc.plant : sc.robot);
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
  size_sample(st_.now, n, m);
  size_sample(stage_, n, m);
  size_sample(probe_, n, m);
  pd_ = make_data(*plant_);
  sq_.closest = VectorX::Zero(m);
  sq_.normal = VectorX::Zero(m);
  sq_.tangent = VectorX::Zero(m);
  sq_.hessian = MatrixX::Zero(m, m);
  cin_ = make_control_input(*plant_);
  // compute() rather than the size constructor: the latter leaves m_info uninitialised (UBSan)
  llt_.compute(MatrixQ::Identity(n, n));
  st_.held_tau = VectorQ::Zero(n);
  st_.q_noise = VectorQ::Zero(n);
  st_.dq_noise = VectorQ::Zero(n);
  probe_q_ = VectorQ::Zero(n);
  probe_dq_ = VectorQ::Zero(n);
  if (!sc.actuators.torque_limits.empty()) {
    if (static_cast<int>(sc.actuators.torque_limits.size()) != n) {
      throw ScenarioError(fmt::format("{}: actuators.torque_limits: expected {} values, found {}",
                                      src, n, sc.actuators.torque_limits.size()));
    }
    tau_limits_ = VectorQ::Zero(n);
    for (int i = 0; i < n; ++i) tau_limits_[i] = sc.actuators.torque_limits[static_cast<size_t>(i)];
  }
  sensing_ = sc.sensor.active() || sc.controller.normal == NormalSource::kMeasuredForce;
  st_.rng.seed(sc.sensor.seed);
  delay_line_.assign(static_cast<std::size_t>(std::lround(sc.sensor.force_delay / dt_)) + 1,
                     Eigen::Vector2d::Zero());
  if (sc.sensor.force_cutoff > 0.0) {
    const double tau_f = 1.0 / (2.0 * M_PI * sc.sensor.force_cutoff);
    filter_alpha_ = dt_ / (tau_f + dt_);
  }
  controller_->activate();

  // the whole reference must stay inside the arm's workspace: checked every millisecond (and at
  // the end) by inverse kinematics, before anything runs
  {
    Reference r = make_reference();
    VectorQ qt(n);
    const double T = sc.simulation.duration;
    const long samples = std::max(1L, std::lround(T / 1e-3));
    for (long i = 0; i <= samples; ++i) {
      const double t = T * static_cast<double>(i) / static_cast<double>(samples);
      trajectory_.evaluate(t, r);
      if (!plant_->inverse_kinematics(r.x, sc.initial.elbow_positive, qt)) {
        throw ScenarioError(fmt::format(
            "{}: trajectory: the reference leaves the arm's workspace at t = {:.4g} s, point "
            "({:.6g}, {:.6g}) m",
            src, t, r.x[0], r.x[1]));
      }
    }
  }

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
    st_.contact_mode = std::abs(sq_.distance) <= kOnSurfaceTol;
  }
  st_.n_estimate = Eigen::Vector2d(sq_.normal[0], sq_.normal[1]);
  Status st = evaluate(0.0, q, dq, true, 0.5 * dt_, st_.contact_mode, st_.now);
  if (st == Status::kOk && cm == ContactModelType::kRigidUnilateral && st_.contact_mode &&
      st_.now.fn < 0.0) {
    st_.contact_mode = false;
    st = evaluate(0.0, q, dq, true, 0.5 * dt_, st_.contact_mode, st_.now);
  }
  if (st != Status::kOk) {
    throw ScenarioError(
        fmt::format("{}: initial: the start state cannot be simulated ({})", src, to_string(st)));
  }
  make_warnings();
}

double Simulator::apparent_mass() const noexcept {
  // the mass the contact sees: the controller imposes m_m (eq. 6); the bare arm has
  // m_eff = 1 / (n^T J M^-1 J^T n); the lighter one sets the contact frequency
  RobotData d = pd_;
  plant_->compute(st_.now.q, st_.now.dq, d);
  const Eigen::LLT<MatrixQ> llt(d.M);
  const VectorQ u = llt.solve(VectorQ(d.J.transpose() * st_.now.normal));
  const double m_eff = 1.0 / st_.now.normal.dot(d.J * u);
  return std::min(m_eff, sc_.controller.inertia);
}

double Simulator::stiffness_ratio() const noexcept {
  const auto& c = sc_.contact;
  double k = 0.0;
  if (c.model == ContactModelType::kKelvinVoigt) {
    k = c.stiffness;
  } else if (c.model == ContactModelType::kHuntCrossley) {
    // local stiffness p k_e delta^(p-1) at the larger of the current and the nominal penetration
    const double d0 = std::pow(std::max(sc_.force.desired, 1e-3) / c.stiffness, 1.0 / c.exponent);
    k = c.exponent * c.stiffness * std::pow(std::max(st_.now.delta, d0), c.exponent - 1.0);
  } else {
    return 0.0;
  }
  return dt_ * std::sqrt(k / apparent_mass());
}

void Simulator::make_warnings() {
  // 0.5 keeps RK4's amplitude error per step near 1e-4 on an oscillator of that frequency
  constexpr double kSafe = 0.5;
  const double r = stiffness_ratio();
  if (r > kSafe) {
    warnings_.push_back(fmt::format(
        "{}: simulation.dt: {} s is too coarse for the contact stiffness: dt * sqrt(k / m) = "
        "{:.3g} with m = {:.3g} kg; largest safe dt {:.3g} s",
        sc_.source, dt_, r, apparent_mass(), kSafe * dt_ / r));
  }
  const auto& c = sc_.controller;
  double d_max = c.damping, k_max = c.stiffness;
  if (c.type != "impedance") {
    d_max = std::max({c.fuzzy.d_small, c.fuzzy.d_medium, c.fuzzy.d_big});
    k_max = std::max({c.fuzzy.lambda * d_max, c.fuzzy.km_small, c.fuzzy.km_medium, c.fuzzy.km_big});
  }
  const double rate = std::max(std::sqrt(k_max / c.inertia), d_max / c.inertia);
  if (dt_ * rate > kSafe) {
    warnings_.push_back(fmt::format(
        "{}: simulation.dt: {} s is too coarse for the impedance: dt * max(sqrt(k_m / m_m), d_m / "
        "m_m) = {:.3g}; largest safe dt {:.3g} s",
        sc_.source, dt_, dt_ * rate, kSafe / rate));
  }
}

Simulator::Snapshot Simulator::snapshot() const { return Snapshot{st_, delay_line_}; }

void Simulator::restore(const Snapshot& s) noexcept {
  st_ = s.state;  // fixed-size members only: no allocation
  // same size by construction: copy element-wise, no allocation
  std::copy(s.delay_line.begin(), s.delay_line.end(), delay_line_.begin());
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
    std::string cause = "unknown: check the gains, the limits and the surface";
    const double r = stiffness_ratio();
    if (r > 1.0) {
      cause = fmt::format(
          "dt too large for contact stiffness: dt * sqrt(k_e / m_eff) = {:.3g} "
          "(largest safe dt {:.3g} s)",
          r, 0.5 * dt_ / r);
    } else if (st_.now.ctrl.damped_inverse) {
      cause = "near a kinematic singularity (damped inverse active)";
    } else if (st == Status::kSingular) {
      cause = "kinematic singularity: the Jacobian cannot be inverted";
    }
    failure_ = fmt::format(
        "{} at t = {:.6f} s ({}); q = ({:.6g}, {:.6g}), dq = ({:.6g}, {:.6g}), penetration {:.3g} "
        "m; probable cause: {}",
        to_string(st), st_.now.t, where, st_.now.q[0], st_.now.q[1], st_.now.dq[0], st_.now.dq[1],
        st_.now.delta, cause);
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
  if (sensing_) {
    // what the sensors reported at the last step boundary (sense())
    cin_.q += st_.q_noise;
    cin_.dq += st_.dq_noise;
    cin_.force[0] = st_.f_measured[0];
    cin_.force[1] = st_.f_measured[1];
    if (sc_.controller.normal == NormalSource::kMeasuredForce) {
      cin_.normal[0] = st_.n_estimate[0];
      cin_.normal[1] = st_.n_estimate[1];
    }
  }
  const Status st = controller_->update(cin_, s.ctrl);
  s.tau = s.ctrl.tau;
  s.saturated = false;
  if (tau_limits_.size() > 0) {
    for (int i = 0; i < s.tau.size(); ++i) {
      const double lim = tau_limits_[i];
      if (s.tau[i] > lim || s.tau[i] < -lim) {
        s.tau[i] = std::clamp(s.tau[i], -lim, lim);
        s.saturated = true;
      }
    }
  }
  st_.held_tau = s.tau;
  st_.held_saturated = s.saturated;
  return st;
}

void Simulator::accelerations(SimSample& s) noexcept {
  // eq. 1 with the disturbance of Section 4: M qdd = tau + J^T (f + f_dist) - C dq - G
  VectorQ rhs = s.tau - pd_.c - pd_.g;
  rhs.noalias() += pd_.J.transpose() * (s.force + s.fdist);
  if (rhs.size() == 2) {
    // 2x2 symmetric positive definite: Cramer's rule (checked in evaluate)
    const double m00 = pd_.M(0, 0), m01 = pd_.M(0, 1), m11 = pd_.M(1, 1);
    const double det = m00 * m11 - m01 * m01;
    s.qdd.resize(2);
    s.qdd[0] = (m11 * rhs[0] - m01 * rhs[1]) / det;
    s.qdd[1] = (m00 * rhs[1] - m01 * rhs[0]) / det;
  } else {
    s.qdd = llt_.solve(rhs);
  }
  s.xddot = pd_.Jdot_dq;
  s.xddot.noalias() += pd_.J * s.qdd;
}

Status Simulator::evaluate(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                           double t_dist, bool contact_mode, SimSample& out) noexcept {
  out.t = t;
  out.q = q;
  out.dq = dq;
  plant_->compute(q, dq, pd_);
  if (pd_.M.rows() == 2) {
    const double det = pd_.M(0, 0) * pd_.M(1, 1) - pd_.M(0, 1) * pd_.M(1, 0);
    if (!(pd_.M(0, 0) > 0.0 && det > 0.0)) return Status::kSingular;
  } else {
    llt_.compute(pd_.M);
    if (llt_.info() != Eigen::Success) return Status::kSingular;
  }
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
      case DisturbanceDirection::kOutwardNormal:
        out.fdist += d.magnitude * out.normal;
        break;
      case DisturbanceDirection::kInwardNormal:
        out.fdist -= d.magnitude * out.normal;
        break;
      case DisturbanceDirection::kTangent:
        out.fdist += d.magnitude * out.tangent;
        break;
      case DisturbanceDirection::kNormalAngle: {
        const double a = d.angle * M_PI / 180.0;
        out.fdist += d.magnitude * (std::cos(a) * out.normal + std::sin(a) * out.tangent);
        break;
      }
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
      out.tau = st_.held_tau;
      out.saturated = st_.held_saturated;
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
      out.tau = st_.held_tau;
      out.saturated = st_.held_saturated;
    }
    accelerations(out);
    return -out.normal.dot(out.xddot) + bias;
  };
  // secant from the last solution; exact after one step when r is affine in lambda
  double l0 = st_.lambda_warm;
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
  st_.lambda_warm = l1;
  return Status::kOk;
}

Status Simulator::advance(double h, bool control_now, bool contact_mode, const SimSample& k1,
                          VectorQ& q, VectorQ& dq) noexcept {
  const double t = k1.t;
  const double t_dist = (static_cast<double>(st_.k) + 0.5) * dt_;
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
  st_.contact_mode = e == 0.0 || std::abs(e * vn) < kStickSpeed;
}

Status Simulator::step() noexcept {
  if (st_.k >= n_steps_) return Status::kOk;
  const bool continuous = control_every_ == 0;
  const double t0 = static_cast<double>(st_.k) * dt_;
  const double t_dist = t0 + 0.5 * dt_;
  VectorQ q = st_.now.q, dq = st_.now.dq;
  Status st = Status::kOk;

  if (sc_.contact.model != ContactModelType::kRigidUnilateral) {
    st = advance(dt_, continuous, st_.contact_mode, st_.now, q, dq);
  } else {
    // unilateral: integrate, and locate an opening (lambda -> 0) or an impact (d -> 0) inside
    // the step by bisection on the sub-step length, then continue in the new mode
    const SimSample* k1 = &st_.now;
    double tc = t0, remaining = dt_;
    for (int events = 0; st == Status::kOk; ++events) {
      VectorQ qa = q, dqa = dq;
      st = advance(remaining, continuous, st_.contact_mode, *k1, qa, dqa);
      if (st != Status::kOk) break;
      st = evaluate(tc + remaining, qa, dqa, continuous, t_dist, st_.contact_mode, probe_);
      if (st != Status::kOk) break;
      const bool opens = st_.contact_mode && probe_.fn < 0.0;
      const bool hits = !st_.contact_mode && probe_.delta > kImpactTol;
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
        st = advance(mid, continuous, st_.contact_mode, *k1, qm, dqm);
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
        st_.contact_mode = false;
        ++st_.openings;
      } else {
        impact(q, dq);
        ++st_.impacts;
      }
      st = evaluate(tc, q, dq, continuous, t_dist, st_.contact_mode, stage_);
      if (st == Status::kOk && st_.contact_mode && stage_.fn < 0.0) {
        st_.contact_mode = false;
        st = evaluate(tc, q, dq, continuous, t_dist, st_.contact_mode, stage_);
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
  probe_q_ = q;
  probe_dq_ = dq;
  ++st_.k;
  return finish_step(static_cast<double>(st_.k) * dt_);
}

Status Simulator::finish_step(double t1) noexcept {
  const VectorQ& q = probe_q_;
  const VectorQ& dq = probe_dq_;
  auto eval_end = [&](bool control_now) noexcept {
    Status st = evaluate(t1, q, dq, control_now, t1 + 0.5 * dt_, st_.contact_mode, st_.now);
    if (st == Status::kOk && sc_.contact.model == ContactModelType::kRigidUnilateral &&
        st_.contact_mode && st_.now.fn < 0.0) {
      st_.contact_mode = false;
      ++st_.openings;
      st = evaluate(t1, q, dq, control_now, t1 + 0.5 * dt_, st_.contact_mode, st_.now);
    }
    return st;
  };
  Status st = Status::kOk;
  if (sensing_) {
    // the sensors sample the true state at the step boundary (torque held), then the controller
    // runs on what they report
    st = eval_end(false);
    if (st == Status::kOk) {
      sense();
      if (control_instant(st_.k)) st = eval_end(true);
    }
  } else {
    st = eval_end(control_instant(st_.k));
  }
  if (st != Status::kOk) {
    set_failure(st, "evaluation after the step");
    return st;
  }
  if (st_.now.delta > sc_.simulation.max_penetration) {
    set_failure(Status::kPenetration, "simulation.max_penetration");
    return Status::kPenetration;
  }
  if (plant_->kinetic_energy(st_.now.q, st_.now.dq) > sc_.simulation.max_kinetic_energy) {
    set_failure(Status::kEnergyBlowUp, "simulation.max_kinetic_energy");
    return Status::kEnergyBlowUp;
  }
  return Status::kOk;
}

void Simulator::sense() noexcept {
  const auto& sn = sc_.sensor;
  // transport delay: a ring of past true forces, one per step
  const Eigen::Vector2d f_true(st_.now.force[0], st_.now.force[1]);
  delay_line_[st_.delay_head] = f_true;
  st_.delay_head = (st_.delay_head + 1) % delay_line_.size();
  const Eigen::Vector2d delayed = delay_line_[st_.delay_head];
  Eigen::Vector2d f = delayed + Eigen::Vector2d(sn.force_bias[0], sn.force_bias[1]);
  const double g0 = gauss_(st_.rng);
  const double g1 = gauss_(st_.rng);
  f += sn.force_noise * Eigen::Vector2d(g0, g1);
  // first-order low-pass, discretised with the step
  st_.f_filtered += filter_alpha_ * (f - st_.f_filtered);
  st_.f_measured = sn.force_cutoff > 0.0 ? st_.f_filtered : f;
  if (sc_.controller.normal == NormalSource::kMeasuredForce &&
      st_.f_measured.norm() >= sc_.controller.normal_min_force) {
    st_.n_estimate = st_.f_measured.normalized();
  }
  for (int i = 0; i < st_.q_noise.size(); ++i) st_.q_noise[i] = sn.position_noise * gauss_(st_.rng);
  for (int i = 0; i < st_.dq_noise.size(); ++i)
    st_.dq_noise[i] = sn.velocity_noise * gauss_(st_.rng);
}

}  // namespace fuzzyforce
