// the step: evaluation of one stage, the integrator, the located contact events
#include "fuzzyforce/sim/simulator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "fuzzyforce/core/fixed_size.hpp"
#include "fuzzyforce/sim/disturbance.hpp"
#include "fuzzyforce/sim/integrator.hpp"
#include "step_math.hpp"

namespace fuzzyforce {

namespace {

// free flight: a penetration beyond this ends the flight with an impact, m
constexpr double kImpactTol = 1e-12;
// contact transitions located inside one step before the step gives up locating more
constexpr int kMaxEventsPerStep = 8;
// bisection steps locating a transition: 2^-50 of dt
constexpr int kEventBisections = 50;

}  // namespace

// The stage in N joints and M task rows (kAnySize: the run-time sizes; a fixed size is the
// planar 2-link arm, whose position rows are all of its task rows). The functions below are
// one code for both: a fixed size only turns the copies and products into fixed-size ones.

template <int N, int M>
Status Simulator::control_sized(SimSample& s) noexcept {
  cin_.t = s.t;
  assign<N>(cin_.q, s.q);
  assign<N>(cin_.dq, s.dq);
  // the force/torque sensor at the tool, with the plant at s's state (evaluate computed it)
  assign<M>(cin_.force, tool_sensor_.measure(s.force, pd_.R));
  assign<M>(cin_.normal, s.normal);
  // the mesh: the controller is given its smooth normal, from the query of this stage (the
  // evaluation that calls control_sized has just made it at s.x); a planar task (the 2x2 path)
  // has a curve, never a mesh
  if constexpr (M != 2) {
    if (smooth_normal_) cin_.normal.head(space_) = sq_.smooth_normal;
  }
  // the reference is a position: a pose's angular rows of x_d, v_d, a_d stay zero
  cin_.x_d.template head<M>(space_) = sized<M>(s.ref.x);
  cin_.v_d.template head<M>(space_) = sized<M>(s.ref.v);
  cin_.a_d.template head<M>(space_) = sized<M>(s.ref.a);
  if (sensing_) {
    // what the sensors reported at the last step boundary (Sensors::sample): the joint signals
    // themselves when they are sampled (an encoder, a velocity delay or filter), else the
    // state of this evaluation with the noise of that sample
    if (joints_sampled_) {
      assign<N>(cin_.q, sensors_.q_measured());
      assign<N>(cin_.dq, sensors_.dq_measured());
    } else {
      cin_.q += sensors_.q_noise();
      cin_.dq += sensors_.dq_noise();
    }
    cin_.force = sensors_.force().head(cin_.force.size());
    if (sc_.controller.normal == NormalSource::kMeasuredForce) {
      cin_.normal.head(space_) = sensors_.normal_estimate();
    }
  }
  if (pose_) cin_.R_d = desired_rotation(cin_.normal);
  // the plant's evaluation at s (evaluate) is the controller's own model at its input when the
  // nominal model is the plant and the controller reads the true state: shared, not recomputed
  const bool same_state =
      !sensing_ || (detail::same_bits(cin_.q, s.q) && detail::same_bits(cin_.dq, s.dq));
  cin_.model_data = nominal_ == plant_ && same_state ? &pd_ : nullptr;
  const Status st = law_->update(cin_, s.ctrl);
  assign<N>(s.tau, s.ctrl.tau);
  s.saturated = saturate(tau_limits_, s.tau);
  assign<N>(st_.held_tau, s.tau);
  st_.held_saturated = s.saturated;
  return st;
}

template <int N, int M>
void Simulator::accelerations_sized(SimSample& s) noexcept {
  // eq. 1 with the disturbance of Section 4: M qdd = tau + J^T (f + f_dist) - C dq - G
  const auto J = sized<M, N>(pd_.J);
  SizedVector<N, kMaxDof> rhs = sized<N>(s.tau) - sized<N>(pd_.c) - sized<N>(pd_.g);
  rhs.noalias() += J.transpose() * (sized<M>(s.force) + sized<M>(s.fdist));
  if constexpr (N == 2) {
    s.qdd.resize(2);
    detail::cramer_2x2(pd_.M, rhs[0], rhs[1], s.qdd);  // inline: the 2-link step's hot path
  } else {
    s.qdd = rhs;
    solve_mass(s.qdd);
  }
  sized<M>(s.xddot) = sized<M>(pd_.Jdot_dq);
  sized<M>(s.xddot).noalias() += J * sized<N>(s.qdd);
}

template <int N, int M>
Status Simulator::respond_sized(double fn, bool control_now, SimSample& out) noexcept {
  // the normal force fn on the tool and the contact's friction, the torque (the controller's at a
  // control instant, else the held one), then eq. 1; a stick band's friction needs the
  // accelerations without it: a second pass
  out.fn = fn;
  sized<M>(out.force) = fn * sized<M>(out.normal);
  const bool sticking = friction_ && contact_->tangential_force(fn, out.tangents, out.xdot, fr_,
                                                                out.force, out.friction_power);
  Status st = Status::kOk;
  if (control_now) {
    st = control_sized<N, M>(out);
  } else {
    assign<N>(out.tau, st_.held_tau);
    out.saturated = st_.held_saturated;
  }
  accelerations_sized<N, M>(out);
  if (sticking) {
    stick_friction(fn, out);
    if (control_now && st == Status::kOk) st = control_sized<N, M>(out);
    accelerations_sized<N, M>(out);
  }
  return st;
}

Status Simulator::respond(double fn, bool control_now, SimSample& out) noexcept {
  return planar_2x2_ ? respond_sized<2, 2>(fn, control_now, out)
                     : respond_sized<kAnySize, kAnySize>(fn, control_now, out);
}

void Simulator::stick_friction(double fn, SimSample& out) noexcept {
  // the arm's tangential inverse apparent mass W = T^T J M^-1 J^T T at the torque of the first
  // pass (the controller's reaction to the force it is about to measure is left out)
  const MatrixXT& T = out.tangents;
  const auto Jp = pd_.J.topRows(space_);
  const Eigen::Index nt = T.cols();
  MatrixTT W(nt, nt);
  for (Eigen::Index c = 0; c < nt; ++c) {
    VectorQ u = Jp.transpose() * T.col(c);
    solve_mass(u);
    W.col(c) = T.transpose() * (Jp * u);
  }
  contact_->stick_force(fn, T, W, out.xddot, dt_, fr_, out.force, out.friction_power);
}

Status Simulator::constraint_force(bool control_now, SimSample& out) noexcept {
  // the algebraic loop: the torque depends on the force, the acceleration on both
  // d_ddot = -n^T x_ddot + x_dot^T H x_dot over the position rows
  const auto v = out.xdot.head(space_);
  const ConstraintKinematics k{out.delta, -out.normal.dot(out.xdot), v.dot(sq_.hessian * v)};
  auto accel = [&](double lambda, double& n_xddot) noexcept {
    const Status st = respond(lambda, control_now, out);
    n_xddot = out.normal.dot(out.xddot);
    return st;
  };
  ConstraintSolution sol;
  const Status st = contact_->solve(k, accel, st_.lambda_warm, sol);
  out.loop_iterations = sol.iterations;
  out.loop_residual = sol.residual;
  if (st == Status::kOk) st_.lambda_warm = sol.lambda;
  return st;
}

template <int N, int M>
Status Simulator::evaluate_sized(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                                 double t_dist, bool contact_mode, SimSample& out) noexcept {
  out.t = t;
  assign<N>(out.q, q);
  assign<N>(out.dq, dq);
  plant_->compute(q, dq, pd_);
  if (pd_.M.rows() == 2) {
    const double det = pd_.M(0, 0) * pd_.M(1, 1) - pd_.M(0, 1) * pd_.M(1, 0);
    if (!(pd_.M(0, 0) > 0.0 && det > 0.0)) return Status::kSingular;
  } else {
    mass_factor_ = pd_.M;
    if (!cholesky_in_place(mass_factor_)) return Status::kSingular;
  }
  assign<M>(out.x, pd_.x);
  assign<M>(out.xdot, pd_.xdot);
  surface_->query(pd_.x, sq_);
  out.normal.template head<M>(space_) = sized<M>(sq_.normal);  // a pose's angular rows stay zero
  out.tangents = sq_.tangents;
  out.delta = sq_.distance;
  // the reference is a function of t alone, and RK4's two midpoint stages (and often the last
  // stage and the step's end) share their t: evaluated once per distinct t
  if (!(t == ref_t_)) {
    trajectory_.evaluate(t, ref_);
    ref_t_ = t;
  }
  assign<M>(out.ref.x, ref_.x);
  assign<M>(out.ref.v, ref_.v);
  assign<M>(out.ref.a, ref_.a);
  // pulses switched on and off by the step's midpoint (exact impulse when the pulse edges fall
  // on step boundaries)
  disturbance_force(sc_.disturbances, t_dist, out.normal, out.tangents, out.fdist);

  out.contact_mode = contact_mode;
  out.loop_iterations = 0;
  out.loop_residual = 0.0;
  Status st = Status::kOk;
  if (special_contact_ && (contact_mode || mujoco_)) {
    // a closed rigid constraint, or MuJoCo's contact at this state (its force, penetration and
    // normal)
    st = mujoco_ ? respond(mujoco_contact(out), control_now, out)
                 : constraint_force(control_now, out);
  } else {
    const double vn = -sized<M>(out.normal).dot(sized<M>(out.xdot));
    st = respond_sized<N, M>(contact_->normal_force(out.delta, vn), control_now, out);
  }
  if (st != Status::kOk) return st;
  if (!sized<N>(out.qdd).allFinite()) return Status::kNonFinite;
  return Status::kOk;
}

Status Simulator::evaluate(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                           double t_dist, bool contact_mode, SimSample& out) noexcept {
  return planar_2x2_
             ? evaluate_sized<2, 2>(t, q, dq, control_now, t_dist, contact_mode, out)
             : evaluate_sized<kAnySize, kAnySize>(t, q, dq, control_now, t_dist, contact_mode, out);
}

Status Simulator::evaluate_mode(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                                double t_dist, SimSample& out, bool count_opening) noexcept {
  // a closed constraint whose multiplier comes out negative opens: evaluate again in flight
  Status st = evaluate(t, q, dq, control_now, t_dist, st_.contact_mode, out);
  if (st == Status::kOk && st_.contact_mode && contact_->opens(out.fn)) {
    st_.contact_mode = false;
    if (count_opening) ++st_.openings;
    st = evaluate(t, q, dq, control_now, t_dist, st_.contact_mode, out);
  }
  return st;
}

Status Simulator::advance(double h, bool control_now, const SimSample& k1, VectorQ& q,
                          VectorQ& dq) noexcept {
  const double t_dist = (static_cast<double>(st_.k) + 0.5) * dt_;
  const bool mode = st_.contact_mode;
  auto stage = [&](double t, const VectorQ& qs, const VectorQ& dqs) noexcept {
    return evaluate(t, qs, dqs, control_now, t_dist, mode, stage_);
  };
  const IntegratorType type = sc_.simulation.integrator;
  return planar_2x2_ ? integrate<2>(type, k1.t, h, k1.qdd, stage, stage_.qdd, q, dq)
                     : integrate(type, k1.t, h, k1.qdd, stage, stage_.qdd, q, dq);
}

void Simulator::impact(VectorQ& q, VectorQ& dq) noexcept {
  // Newton impact along n: dq+ = dq- + p M^-1 J^T n, p from the contact's law
  plant_->compute(q, dq, pd_);
  const Eigen::LLT<MatrixQ> llt(pd_.M);
  surface_->query(pd_.x, sq_);
  const auto Jp = pd_.J.topRows(space_);                    // the position rows
  const double vn = sq_.normal.dot(pd_.xdot.head(space_));  // < 0 while approaching the solid
  const VectorQ u = llt.solve(VectorQ(Jp.transpose() * sq_.normal));
  const double inv_meff = sq_.normal.dot(Jp * u);
  const ImpactOutcome out = contact_->impact(vn, inv_meff);
  if (vn < 0.0) dq += out.impulse * u;
  st_.contact_mode = out.sticks;
}

void Simulator::solve_mass(VectorQ& b) const noexcept {
  detail::solve_mass(pd_.M, mass_factor_, b);
}

Status Simulator::step_with_events(bool control_now, VectorQ& q, VectorQ& dq) noexcept {
  // integrate, and locate an opening (lambda -> 0) or an impact (d -> 0) inside the step by
  // bisection on the sub-step length, then continue in the new mode
  const double t0 = static_cast<double>(st_.k) * dt_;
  const double t_dist = t0 + 0.5 * dt_;
  const SimSample* k1 = &st_.now;
  double tc = t0, remaining = dt_;
  Status st = Status::kOk;
  for (int events = 0; st == Status::kOk; ++events) {
    VectorQ qa = q, dqa = dq;
    st = advance(remaining, control_now, *k1, qa, dqa);
    if (st != Status::kOk) break;
    st = evaluate(tc + remaining, qa, dqa, control_now, t_dist, st_.contact_mode, probe_);
    if (st != Status::kOk) break;
    const bool opens = st_.contact_mode && contact_->opens(probe_.fn);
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
      st = advance(mid, control_now, *k1, qm, dqm);
      if (st != Status::kOk) break;
      bool crossed;
      if (opens) {
        st = evaluate(tc + mid, qm, dqm, control_now, t_dist, true, probe_);
        crossed = contact_->opens(probe_.fn);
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
    st = evaluate_mode(tc, q, dq, control_now, t_dist, stage_, false);
    probe_ = stage_;
    k1 = &probe_;
    if (remaining <= 1e-12 * dt_) break;
  }
  return st;
}

Status Simulator::step() noexcept {
  if (st_.k >= n_steps_) return Status::kOk;
  const bool continuous = control_every_ == 0;
  VectorQ q = st_.now.q, dq = st_.now.dq;
  const Status st = mujoco_                ? mujoco_step(q, dq)
                    : contact_->can_open() ? step_with_events(continuous, q, dq)
                                           : advance(dt_, continuous, st_.now, q, dq);
  if (st != Status::kOk) {
    set_failure(st, "integrator stage");
    return st;
  }
  if (!q.allFinite() || !dq.allFinite()) {
    set_failure(Status::kNonFinite, "state after the step");
    return Status::kNonFinite;
  }
  end_q_ = q;
  end_dq_ = dq;
  ++st_.k;
  return finish_step(static_cast<double>(st_.k) * dt_);
}

Status Simulator::finish_step(double t1) noexcept {
  const double t_dist = t1 + 0.5 * dt_;
  Status st = Status::kOk;
  if (control_instant(st_.k)) {
    // a controller's internal state moves forward to this control instant (under the task
    // supervisor only while its law is in charge: held, never wound up, in free space)
    law_->advance(t1 - st_.last_control_t);
    st_.last_control_t = t1;
  }
  if (sensing_) {
    // the sensors sample the true state at the step boundary (torque held), then the controller
    // runs on what they report
    st = evaluate_mode(t1, end_q_, end_dq_, false, t_dist, st_.now, true);
    if (st == Status::kOk) {
      sensors_.sample(tool_sensor_.measure(st_.now.force, pd_.R), st_.now.q, st_.now.dq);
      if (control_instant(st_.k))
        st = evaluate_mode(t1, end_q_, end_dq_, true, t_dist, st_.now, true);
    }
  } else {
    st = evaluate_mode(t1, end_q_, end_dq_, control_instant(st_.k), t_dist, st_.now, true);
  }
  if (st == Status::kOk && sup_ && control_instant(st_.k)) st = supervise_step(t1, t_dist);
  if (st != Status::kOk) {
    set_failure(st, "evaluation after the step");
    return st;
  }
  if (st_.now.delta > sc_.simulation.max_penetration) {
    set_failure(Status::kPenetration, "simulation.max_penetration");
    return Status::kPenetration;
  }
  // 1/2 dq^T M dq with the M the evaluation above computed at this state (the plant's own
  // kinetic_energy would run its forward pass again)
  const VectorQ& dq = st_.now.dq;
  if (0.5 * dq.dot(pd_.M * dq) > sc_.simulation.max_kinetic_energy) {
    set_failure(Status::kEnergyBlowUp, "simulation.max_kinetic_energy");
    return Status::kEnergyBlowUp;
  }
  return Status::kOk;
}

bool Simulator::control_instant(long k) const noexcept {
  return control_every_ == 0 || k % control_every_ == 0;
}

}  // namespace fuzzyforce
