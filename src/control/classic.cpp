#include "fuzzyforce/control/classic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fuzzyforce {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require(bool ok, const char* key, const char* expected, double got) {
  if (!ok) throw std::invalid_argument(fmt::format("{}: expected {}, got {}", key, expected, got));
}

void require_non_negative(double v, const char* key) {
  require(std::isfinite(v) && v >= 0.0, key, "a finite number >= 0", v);
}

void require_positive(double v, const char* key) {
  require(std::isfinite(v) && v > 0.0, key, "a finite number > 0", v);
}

double clamp_abs(double v, double limit) noexcept { return std::clamp(v, -limit, limit); }

// the position rows of a task vector as a 3-vector (a planar task's third row is zero)
Eigen::Vector3d head3(const VectorX& v, int rows) noexcept {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out.head(rows) = v.head(rows);
  return out;
}

void check_force_gains(const ClassicSpec::ForceGains& g, const char* prefix, bool damping) {
  const std::string p(prefix);
  require_non_negative(g.kp, (p + ".kp").c_str());
  require_non_negative(g.ki, (p + ".ki").c_str());
  if (damping) require_non_negative(g.damping, (p + ".damping").c_str());
  require_positive(g.integral_limit, (p + ".integral_limit").c_str());
}

void check_pd(const ClassicSpec::Pd& g, const char* prefix) {
  const std::string p(prefix);
  require_non_negative(g.stiffness, (p + ".stiffness").c_str());
  require_non_negative(g.damping, (p + ".damping").c_str());
}

}  // namespace

// ---- shared ------------------------------------------------------------------------------------

ClassicController::ClassicController(std::shared_ptr<const RobotModel> nominal,
                                     const ForceTargets& targets, double m_m)
    : TaskSpaceController(std::move(nominal), targets, m_m) {
  f_sub_ = VectorX::Zero(e_.size());
  u_ = VectorX::Zero(e_.size());
}

double ClassicController::normal_force(const ControlInput& in) const noexcept {
  const int p = position_rows_;
  return in.normal.head(p).dot(force(in).head(p));
}

double ClassicController::normal_velocity(const ControlInput& in) const noexcept {
  const int p = position_rows_;
  return in.normal.head(p).dot(data().xdot.head(p));
}

void ClassicController::cancel_measured_moment(const ControlInput& in) noexcept {
  if (position_rows_ != f_sub_.size()) f_sub_.tail<3>() = force(in).tail<3>();
}

// ---- force_pi ----------------------------------------------------------------------------------

ForcePiController::ForcePiController(std::shared_ptr<const RobotModel> nominal,
                                     const ForceTargets& targets,
                                     const ClassicSpec::ForceGains& force,
                                     const ClassicSpec::Pd& motion)
    : ClassicController(std::move(nominal), targets, 1.0), g_(force), motion_(motion) {
  check_force_gains(force, "controller.force_gains", true);
  check_pd(motion, "controller.motion");
}

void ForcePiController::activate() noexcept { phi_ = last_ef_ = 0.0; }

void ForcePiController::advance(double dt) noexcept {
  phi_ = clamp_abs(phi_ + g_.ki * last_ef_ * dt, g_.integral_limit);
}

void ForcePiController::save(ControllerState& s) const noexcept {
  s.values[0] = phi_;
  s.values[1] = last_ef_;
}

void ForcePiController::load(const ControllerState& s) noexcept {
  phi_ = s.values[0];
  last_ef_ = s.values[1];
}

Status ForcePiController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const int p = position_rows_;
  const auto n = in.normal.head(p);
  const double e_f = targets_.f_dm - normal_force(in);
  const double f_cmd = targets_.f_dm + g_.kp * e_f + phi_;
  // the tangential PD force T (K e + D e_dot)
  u_.head(p) = motion_.stiffness * e_.head(p) + motion_.damping * e_dot_.head(p);
  u_.head(p) -= n.dot(u_.head(p)) * n;
  // f_sub = (f_cmd + b v_n) n - T (K e + D e_dot); the reference acceleration through Lambda
  f_sub_.head(p) = (f_cmd + g_.damping * normal_velocity(in)) * n - u_.head(p);
  cancel_measured_moment(in);
  w_.head(p) = in.a_d.head(p);
  last_ef_ = e_f;
  out.s = 0.0;
  out.fuzzy_fallback = false;
  return torque_from_task_acceleration(in, f_sub_, g_.damping, 0.0, out);
}

GainRange ForcePiController::gain_range() const noexcept {
  // the normal damping and the tangential PD act on the arm's own apparent mass
  return {std::max(g_.damping, motion_.damping), motion_.stiffness, kInf, kInf};
}

// ---- impedance_force_tracking ------------------------------------------------------------------

ImpedanceForceTrackingController::ImpedanceForceTrackingController(
    std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets, double m_m,
    double d_m, double k_m, double rate, double max_offset)
    : ClassicController(std::move(nominal), targets, m_m),
      d_m_(d_m),
      k_m_(k_m),
      rate_(rate),
      max_offset_(max_offset) {
  require_non_negative(d_m, "controller.damping (d_m)");
  // the adapted offset acts through k_m: with k_m = 0 it could not move the force
  require_positive(k_m, "controller.stiffness (k_m)");
  require_non_negative(rate, "controller.adaptation.rate");
  require_positive(max_offset, "controller.adaptation.max_offset");
}

void ImpedanceForceTrackingController::activate() noexcept { delta_ = last_ef_ = 0.0; }

void ImpedanceForceTrackingController::advance(double dt) noexcept {
  delta_ = clamp_abs(delta_ + rate_ * last_ef_ * dt, max_offset_);
}

void ImpedanceForceTrackingController::save(ControllerState& s) const noexcept {
  s.values[0] = delta_;
  s.values[1] = last_ef_;
}

void ImpedanceForceTrackingController::load(const ControllerState& s) noexcept {
  delta_ = s.values[0];
  last_ef_ = s.values[1];
}

Status ImpedanceForceTrackingController::update(const ControlInput& in,
                                                ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  // eq. 7 toward the adapted reference r_d - delta n (the normal's angular rows are zero)
  last_ef_ = targets_.f_dm - normal_force(in);
  e_.noalias() -= delta_ * in.normal;
  out.s = 0.0;
  out.fuzzy_fallback = false;
  return torque(in, d_m_, k_m_, out);
}

// ---- admittance --------------------------------------------------------------------------------

double AdmittanceController::natural_frequency(double bandwidth_hz,
                                               double damping_ratio) noexcept {
  // |H(j w)|^2 = 1/2 for H = (2 z w0 s + w0^2) / (s^2 + 2 z w0 s + w0^2) at
  // (w / w0)^2 = 1 + 2 z^2 + sqrt((1 + 2 z^2)^2 + 1)
  const double a = 1.0 + 2.0 * damping_ratio * damping_ratio;
  return 2.0 * std::numbers::pi * bandwidth_hz / std::sqrt(a + std::sqrt(a * a + 1.0));
}

AdmittanceController::AdmittanceController(std::shared_ptr<const RobotModel> nominal,
                                           const ForceTargets& targets,
                                           const ClassicSpec::Admittance& normal,
                                           const ClassicSpec::Admittance& tangent,
                                           double max_offset, double bandwidth_hz,
                                           double damping_ratio)
    : ClassicController(std::move(nominal), targets, 1.0),
      normal_(normal),
      tangent_(tangent),
      max_offset_(max_offset) {
  require_positive(normal.mass, "controller.admittance.normal.mass");
  require_non_negative(normal.damping, "controller.admittance.normal.damping");
  require_non_negative(normal.stiffness, "controller.admittance.normal.stiffness");
  require_positive(tangent.mass, "controller.admittance.tangent.mass");
  require_non_negative(tangent.damping, "controller.admittance.tangent.damping");
  require_non_negative(tangent.stiffness, "controller.admittance.tangent.stiffness");
  require_positive(max_offset, "controller.admittance.max_offset");
  require_positive(bandwidth_hz, "controller.inner_loop.bandwidth");
  require_positive(damping_ratio, "controller.inner_loop.damping_ratio");
  const double w0 = natural_frequency(bandwidth_hz, damping_ratio);
  kp_ = w0 * w0;
  kd_ = 2.0 * damping_ratio * w0;
}

void AdmittanceController::activate() noexcept {
  delta_.setZero();
  delta_dot_.setZero();
  acc_.setZero();
  n_last_.setZero();
}

void AdmittanceController::advance(double dt) noexcept {
  // semi-implicit Euler with the last update's acceleration
  delta_dot_ += acc_ * dt;
  delta_ += delta_dot_ * dt;
  // anti-windup: each direction's offset at most max_offset, its outward rate removed there
  const Eigen::Vector3d& n = n_last_;
  const double dn = n.dot(delta_);
  if (std::abs(dn) > max_offset_) {
    delta_ -= (dn - clamp_abs(dn, max_offset_)) * n;
    const double vn = n.dot(delta_dot_);
    if (vn * dn > 0.0) delta_dot_ -= vn * n;
  }
  const Eigen::Vector3d dt_part = delta_ - n.dot(delta_) * n;
  const double norm_t = dt_part.norm();
  if (norm_t > max_offset_) {
    delta_ -= (1.0 - max_offset_ / norm_t) * dt_part;
    const Eigen::Vector3d u = dt_part / norm_t;
    const double vt = u.dot(delta_dot_);
    if (vt > 0.0) delta_dot_ -= vt * u;
  }
}

void AdmittanceController::save(ControllerState& s) const noexcept {
  for (int i = 0; i < 3; ++i) {
    s.values[static_cast<std::size_t>(i)] = delta_[i];
    s.values[static_cast<std::size_t>(3 + i)] = delta_dot_[i];
    s.values[static_cast<std::size_t>(6 + i)] = acc_[i];
    s.values[static_cast<std::size_t>(9 + i)] = n_last_[i];
  }
}

void AdmittanceController::load(const ControllerState& s) noexcept {
  for (int i = 0; i < 3; ++i) {
    delta_[i] = s.values[static_cast<std::size_t>(i)];
    delta_dot_[i] = s.values[static_cast<std::size_t>(3 + i)];
    acc_[i] = s.values[static_cast<std::size_t>(6 + i)];
    n_last_[i] = s.values[static_cast<std::size_t>(9 + i)];
  }
}

Status AdmittanceController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const int p = position_rows_;
  const Eigen::Vector3d n = head3(in.normal, p);
  // the admittance's acceleration from the force on the robot less the target, split along n
  const Eigen::Vector3d f = head3(force(in), p) - targets_.f_dm * n;
  const double fn = n.dot(f), dn = n.dot(delta_), vn = n.dot(delta_dot_);
  const Eigen::Vector3d ft = f - fn * n;
  const Eigen::Vector3d dt_part = delta_ - dn * n, vt = delta_dot_ - vn * n;
  acc_ = ((fn - normal_.damping * vn - normal_.stiffness * dn) / normal_.mass) * n +
         (ft - tangent_.damping * vt - tangent_.stiffness * dt_part) / tangent_.mass;
  n_last_ = n;
  // the inner loop: PD toward x_r = r_d + Delta, x_r' = v_d + Delta', no force feedforward
  w_.head(p) = kp_ * (e_.head(p) + delta_.head(p)) + kd_ * (e_dot_.head(p) + delta_dot_.head(p));
  f_sub_.setZero();
  out.s = 0.0;
  out.fuzzy_fallback = false;
  return torque_from_task_acceleration(in, f_sub_, normal_.damping, normal_.stiffness, out);
}

GainRange AdmittanceController::gain_range() const noexcept {
  // rates per unit mass: the inner loop's and the admittance's own
  const double d = std::max({kd_, normal_.damping / normal_.mass, tangent_.damping / tangent_.mass});
  const double k =
      std::max({kp_, normal_.stiffness / normal_.mass, tangent_.stiffness / tangent_.mass});
  return {d, k, 1.0, kInf};
}

// ---- hybrid ------------------------------------------------------------------------------------

HybridController::HybridController(std::shared_ptr<const RobotModel> nominal,
                                   const ForceTargets& targets,
                                   const ClassicSpec::ForceGains& force,
                                   const ClassicSpec::Pd& position)
    : ClassicController(std::move(nominal), targets, 1.0), g_(force), position_(position) {
  check_force_gains(force, "controller.force_gains", true);
  check_pd(position, "controller.position");
}

void HybridController::activate() noexcept { phi_ = last_ef_ = 0.0; }

void HybridController::advance(double dt) noexcept {
  phi_ = clamp_abs(phi_ + g_.ki * last_ef_ * dt, g_.integral_limit);
}

void HybridController::save(ControllerState& s) const noexcept {
  s.values[0] = phi_;
  s.values[1] = last_ef_;
}

void HybridController::load(const ControllerState& s) noexcept {
  phi_ = s.values[0];
  last_ef_ = s.values[1];
}

Status HybridController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const int p = position_rows_;
  const auto n = in.normal.head(p);
  const double e_f = targets_.f_dm - normal_force(in);
  // the position PD on I - S and the active damping on S, through Lambda; the reference
  // acceleration on both (along n it is the path's centripetal acceleration on a curved
  // surface, which the force loop would otherwise have to supply)
  u_.head(p) = position_.stiffness * e_.head(p) + position_.damping * e_dot_.head(p);
  w_.head(p) = in.a_d.head(p) + u_.head(p) -
               (n.dot(u_.head(p)) + g_.damping * normal_velocity(in)) * n;
  // the force command on S, directly
  f_sub_.head(p) = (targets_.f_dm + g_.kp * e_f + phi_) * n;
  cancel_measured_moment(in);
  last_ef_ = e_f;
  out.s = 0.0;
  out.fuzzy_fallback = false;
  // reported along n in N s/m: b n^T Lambda n
  const double m_n = n.dot(ts_.Mr.topLeftCorner(p, p) * n);
  return torque_from_task_acceleration(in, f_sub_, g_.damping * m_n, 0.0, out);
}

GainRange HybridController::gain_range() const noexcept {
  return {std::max(position_.damping, g_.damping), position_.stiffness, 1.0, kInf};
}

// ---- parallel ----------------------------------------------------------------------------------

ParallelController::ParallelController(std::shared_ptr<const RobotModel> nominal,
                                       const ForceTargets& targets,
                                       const ClassicSpec::ForceGains& force,
                                       const ClassicSpec::Pd& position)
    : ClassicController(std::move(nominal), targets, 1.0), g_(force), position_(position) {
  check_force_gains(force, "controller.force_gains", false);
  check_pd(position, "controller.position");
}

void ParallelController::activate() noexcept { psi_ = last_ef_ = 0.0; }

void ParallelController::advance(double dt) noexcept {
  psi_ = clamp_abs(psi_ + g_.ki * last_ef_ * dt, g_.integral_limit);
}

void ParallelController::save(ControllerState& s) const noexcept {
  s.values[0] = psi_;
  s.values[1] = last_ef_;
}

void ParallelController::load(const ControllerState& s) noexcept {
  psi_ = s.values[0];
  last_ef_ = s.values[1];
}

Status ParallelController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const int p = position_rows_;
  const auto n = in.normal.head(p);
  const double e_f = targets_.f_dm - normal_force(in);
  // the force PI's reference offset along -n, then the PD on every position row
  const double x_f = g_.kp * e_f + psi_;
  w_.head(p) = in.a_d.head(p) + position_.stiffness * (e_.head(p) - x_f * n) +
               position_.damping * e_dot_.head(p);
  // inverse dynamics with the measured force compensated (every row)
  f_sub_ = force(in);
  last_ef_ = e_f;
  out.s = 0.0;
  out.fuzzy_fallback = false;
  const double m_n = n.dot(ts_.Mr.topLeftCorner(p, p) * n);
  return torque_from_task_acceleration(in, f_sub_, position_.damping * m_n,
                                       position_.stiffness * m_n, out);
}

GainRange ParallelController::gain_range() const noexcept {
  return {position_.damping, position_.stiffness, 1.0, kInf};
}

}  // namespace fuzzyforce
