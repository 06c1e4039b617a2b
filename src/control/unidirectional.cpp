#include "fuzzyforce/control/unidirectional.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fuzzyforce {

namespace {

// the law's gains are per unit mass; the base class wants an m_m, which it does not use here
constexpr double kUnitInertia = 1.0;

// a velocity damping held over a control period T is a discrete feedback v -> (1 - beta T) v:
// beyond beta T = 2 it diverges, and near 2 it rings; the damping is capped at beta T = 1.5
constexpr double kMaxDampingPerPeriod = 1.5;

void require(bool ok, const char* key, const char* expected, double got) {
  if (!ok) {
    throw std::invalid_argument(
        fmt::format("controller.{}: expected {}, got {}", key, expected, got));
  }
}

}  // namespace

UnidirectionalController::UnidirectionalController(std::shared_ptr<const RobotModel> nominal,
                                                   const ForceTargets& targets,
                                                   const UnidirectionalSpec& params)
    : TaskSpaceController(std::move(nominal), targets, kUnitInertia), p_(params) {
  tau_u_ = VectorQ::Zero(dof());
  tau_d_ = VectorQ::Zero(dof());
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  require(non_negative(p_.force_gain), "force_gain", "a finite number >= 0", p_.force_gain);
  require(non_negative(p_.integral_rate), "integral_rate", "a finite number >= 0 (1/s)",
          p_.integral_rate);
  require(non_negative(p_.integral_limit), "integral_limit", "a finite number >= 0 (N)",
          p_.integral_limit);
  require(non_negative(p_.normal_damping), "normal_damping", "a finite number >= 0 (1/s)",
          p_.normal_damping);
  require(non_negative(p_.approach_damping), "approach_damping", "a finite number >= 0 (1/s)",
          p_.approach_damping);
  require(std::isfinite(p_.push_min), "push_min", "a finite number (N)", p_.push_min);
  require(std::isfinite(p_.push_max) && p_.push_max > p_.push_min, "push_max",
          "a finite number > push_min (N)", p_.push_max);
  require(non_negative(p_.floor_force), "floor_force", "a finite number >= 0 (N)",
          p_.floor_force);
  require(non_negative(p_.floor_gain), "floor_gain", "a finite number >= 0", p_.floor_gain);
  require(non_negative(p_.tangent_stiffness), "tangent_stiffness",
          "a finite number >= 0 (1/s^2)", p_.tangent_stiffness);
  require(non_negative(p_.tangent_damping), "tangent_damping", "a finite number >= 0 (1/s)",
          p_.tangent_damping);
}

void UnidirectionalController::activate() noexcept {
  integral_ = 0.0;
  last_error_ = 0.0;
  last_clamp_ = 0;
  last_below_min_ = false;
  period_ = 0.0;
}

void UnidirectionalController::advance(double dt) noexcept {
  if (dt > 0.0 && std::isfinite(dt)) period_ = dt;
  // forward Euler on dI/dt = K_i (f_dm - f_m), held while the push is clamped against the error
  // (conditional integration: no wind-up at u_min or u_max), and bounded by I_max
  const double e = last_error_;
  if (last_clamp_ == 2 || (last_clamp_ > 0 && e > 0.0) || (last_clamp_ < 0 && e < 0.0)) return;
  double next = integral_ + dt * p_.integral_rate * e;
  // below f_min the contact is (nearly) lost: the integral may climb back to 0 but no higher
  // (no wind-up in flight)
  if (last_below_min_ && e > 0.0) next = std::min(next, std::max(integral_, 0.0));
  if (std::isfinite(next)) integral_ = std::clamp(next, -p_.integral_limit, p_.integral_limit);
}

void UnidirectionalController::save(ControllerState& s) const noexcept {
  s.values[0] = integral_;
  s.values[1] = last_error_;
  s.values[2] = static_cast<double>(last_clamp_);
  s.values[3] = last_below_min_ ? 1.0 : 0.0;
  s.values[4] = period_;
}

void UnidirectionalController::load(const ControllerState& s) noexcept {
  integral_ = s.values[0];
  last_error_ = s.values[1];
  last_clamp_ = static_cast<int>(s.values[2]);
  last_below_min_ = s.values[3] != 0.0;
  period_ = s.values[4];
}

void UnidirectionalController::set_torque_limits(const std::vector<double>& limits) {
  if (!limits.empty() && static_cast<int>(limits.size()) != dof()) {
    throw std::invalid_argument(fmt::format("actuators.torque_limits: expected {} values, got {}",
                                            dof(), limits.size()));
  }
  limits_ = VectorQ::Zero(static_cast<Eigen::Index>(limits.size()));
  for (std::size_t i = 0; i < limits.size(); ++i) {
    require(std::isfinite(limits[i]) && limits[i] > 0.0, "torque_limits",
            "finite numbers > 0 (N m)", limits[i]);
    limits_[static_cast<Eigen::Index>(i)] = limits[i];
  }
}

double UnidirectionalController::fit(const VectorQ& tau, const VectorQ& add) const noexcept {
  // the largest s in [0, 1] with |tau_i + s add_i| <= limit_i for every joint (1 without limits;
  // 0 when tau is already outside on a joint that add would push further out)
  double s = 1.0;
  for (int i = 0; i < limits_.size(); ++i) {
    if (add[i] > 0.0) s = std::min(s, (limits_[i] - tau[i]) / add[i]);
    if (add[i] < 0.0) s = std::min(s, (-limits_[i] - tau[i]) / add[i]);
  }
  return std::clamp(s, 0.0, 1.0);
}

GainRange UnidirectionalController::gain_range() const noexcept {
  // gains per unit mass: they act on, and the law imposes along the normal, the unit inertia
  return {p_.normal_damping * kUnitInertia, p_.tangent_stiffness * kUnitInertia, kUnitInertia,
          kUnitInertia};
}

Status UnidirectionalController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const int rows = position_rows_;
  const VectorX& f = force(in);
  const auto n = in.normal.head(rows);
  // the force error and the push u (a force floor u_min: the arm never stops pushing)
  const double f_m = n.dot(f.head(rows));
  const double e_f = targets_.f_dm - f_m;
  const double boost = p_.floor_gain * std::max(0.0, p_.floor_force - f_m);
  const double u_raw = targets_.f_dm + p_.force_gain * e_f + boost + integral_;
  const double u = std::clamp(u_raw, p_.push_min, p_.push_max);
  last_error_ = e_f;
  last_below_min_ = f_m < targets_.f_min;
  last_clamp_ = u_raw > p_.push_max ? 1 : (u_raw < p_.push_min ? -1 : 0);

  // the rest of the task: a = a_d + P (k_t e + d_t e_dot) on the position rows (the reference's
  // own normal acceleration stays: it follows the surface's curvature), the orientation
  // impedance on a pose's angular rows
  w_ = in.a_d;
  auto w = w_.head(rows);
  w.noalias() += p_.tangent_stiffness * e_.head(rows) + p_.tangent_damping * e_dot_.head(rows);
  w -= n.dot(w - in.a_d.head(rows)) * n;
  if (rows != w_.size()) {
    w_.tail<3>() = in.a_d.tail<3>() + ko_ * e_.tail<3>() + do_ * e_dot_.tail<3>();
  }
  // tau_rest = J^T [Lambda a + mu + p] (+ the null-space torque of a redundant arm)
  VectorX task = ts_.Mr * w_;
  task += ts_.Cr_rdot + ts_.Gr;
  out.tau.noalias() = data().J.transpose() * task;
  if (ts_.operational) {
    tau0_ = data().c + data().g - kn_ * (in.q - q_rest_) - dn_ * in.dq;
    null_space_torque(data(), ts_, tau0_, tau_null_);
    out.tau += tau_null_;
  }
  // the normal damping acts on the tool's own normal velocity (the penetration rate of a resting surface), not on n^T e_dot (a tangential
  // lag tilts v_d against n, and m_app would multiply it), and it is one-sided: motion off the
  // surface (n^T r_dot > 0) meets beta, motion into it beta_in
  const double n_rdot = n.dot(data().xdot.head(rows));
  double beta = n_rdot > 0.0 ? p_.normal_damping : p_.approach_damping;
  if (period_ > 0.0) beta = std::min(beta, kMaxDampingPerPeriod / period_);
  // the push's torque J^T (-u n) and the damping's J^T Lambda (-beta v_n n)
  task.setZero();
  task.head(rows) = -u * n;
  tau_u_.noalias() = data().J.transpose() * task;
  w_.setZero();
  w_.head(rows) = (-beta * n_rdot) * n;
  task.noalias() = ts_.Mr * w_;
  tau_d_.noalias() = data().J.transpose() * task;
  // with known torque limits the push and then the damping are scaled (s_u, s_d in [0, 1]) so
  // that no joint clips: the arm pushes as hard as it can along n and keeps following the path,
  // where a per-joint clip would turn the task force off both; the push comes first, so a large
  // damping demand never takes the push away
  const double s_u = fit(out.tau, tau_u_);
  out.tau.noalias() += s_u * tau_u_;
  const double s_d = fit(out.tau, tau_d_);
  out.tau.noalias() += s_d * tau_d_;
  if (s_u < 1.0 || s_d < 1.0) last_clamp_ = 2;  // a torque is at its limit: the integral holds
  // reported: the normal damping in N s/m (beta m_app), no normal stiffness
  out.d_m = p_.normal_damping * apparent_mass(data(), in.normal);
  out.k_m = 0.0;
  out.s = 0.0;
  out.f_m = f_m;
  out.fuzzy_fallback = false;
  out.damped_inverse = ts_.damped;
  out.rot_err = rot_err_;
  out.strengths[0] = u;
  out.strengths[1] = integral_;
  out.strengths[2] = s_u;
  out.strengths[3] = s_d;
  if (!out.tau.allFinite()) {
    out.tau.setZero();
    return Status::kNonFinite;
  }
  return Status::kOk;
}

}  // namespace fuzzyforce
