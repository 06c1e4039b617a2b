#include "fuzzyforce/sim/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzyforce/io/json.hpp"

namespace fuzzyforce {

namespace {

// first_contact_peak_N: the window after the ramp reached force.desired, s
constexpr double kFirstContactWindow = 0.5;

// the scenario's law is in charge (no supervisor, or its ramp and track)
bool law_phase(int phase) noexcept {
  return phase == 0 || phase == static_cast<int>(Phase::kRamp) ||
         phase == static_cast<int>(Phase::kTrack);
}

}  // namespace

MetricsAccumulator::MetricsAccumulator(double from, double f_dm, double f_max,
                                       double t_disturbance)
    : from_(from), f_dm_(f_dm), f_max_(f_max), t_dist_(t_disturbance) {}

void MetricsAccumulator::set_joint_speed_limits(const RobotModel& plant) {
  const int n = plant.dof();
  inv_speed_limit_ = VectorQ::Zero(n);
  for (int i = 0; i < n; ++i) {
    const double v = plant.joint_limits(i).velocity;
    if (std::isfinite(v) && v > 0.0) inv_speed_limit_[i] = 1.0 / v;
  }
}

void MetricsAccumulator::add(const SimSample& s, double dt) noexcept {
  any_contact_ = any_contact_ || s.fn > 0.0;
  if (s.phase != 0) add_phase(s, dt);
  // the joint speeds against their limits over the whole run
  if (inv_speed_limit_.size() == s.dq.size() && s.dq.size() > 0) {
    max_speed_ratio_ =
        std::max(max_speed_ratio_, s.dq.cwiseAbs().cwiseProduct(inv_speed_limit_).maxCoeff());
  }
  const double fn = s.fn;
  if (!any_sample_ || fn > peak_fn_) {
    peak_fn_ = fn;
    peak_t_ = s.t;
    any_sample_ = true;
  }
  if (s.t < from_ - 1e-12) return;
  const bool contact = fn > 0.0;
  const double pe = (s.ref.x - s.x).norm();
  // the position error in the surface's tangent space (one tangent in a planar task)
  const double te2 = (s.tangents.transpose() * (s.ref.x - s.x)).squaredNorm();
  const double tau = s.tau.cwiseAbs().maxCoeff();
  if (n_ == 0) {
    min_fn_ = max_fn_ = fn;
    max_pen_ = s.delta;
  }
  ++n_;
  min_fn_ = std::min(min_fn_, fn);
  max_fn_ = std::max(max_fn_, fn);
  if (!contact) lost_ += dt;
  if (fn >= f_max_) over_ += dt;
  if (s.saturated) sat_ += dt;
  if (s.ctrl.damped_inverse) damped_ += dt;
  if (have_prev_ && prev_contact_ && !contact) ++separations_;
  prev_contact_ = contact;
  have_prev_ = true;
  sum_fe2_ += (fn - f_dm_) * (fn - f_dm_);
  sum_pe2_ += pe * pe;
  sum_te2_ += te2;
  max_pe_ = std::max(max_pe_, pe);
  max_tau_ = std::max(max_tau_, tau);
  // the law's gains (the supervisor's guarded move has none)
  if (law_phase(s.phase)) {
    if (!have_gains_) {
      dm_min_ = dm_max_ = s.ctrl.d_m;
      km_min_ = km_max_ = s.ctrl.k_m;
      have_gains_ = true;
    }
    dm_min_ = std::min(dm_min_, s.ctrl.d_m);
    dm_max_ = std::max(dm_max_, s.ctrl.d_m);
    km_min_ = std::min(km_min_, s.ctrl.k_m);
    km_max_ = std::max(km_max_, s.ctrl.k_m);
  }
  max_pen_ = std::max(max_pen_, s.delta);
  max_te_ = std::max(max_te_, std::sqrt(te2));
  max_rot_ = std::max(max_rot_, s.ctrl.rot_err);
  friction_work_ += s.friction_power * dt;
  if (s.t >= t_dist_ - 1e-12) {
    min_fn_dist_ = any_dist_ ? std::min(min_fn_dist_, fn) : fn;
    any_dist_ = true;
  }
}

void MetricsAccumulator::add_phase(const SimSample& s, double dt) noexcept {
  const int ph = s.phase;
  phases_ = true;
  if (ph > 0 && ph < kPhaseCount) phase_s_[static_cast<std::size_t>(ph)] += dt;
  if (ph == static_cast<int>(Phase::kRamp) && t_contact_ < 0.0) t_contact_ = s.t;
  if (ph == static_cast<int>(Phase::kTrack) && t_tracking_ < 0.0) t_tracking_ = s.t;
  if (ph == static_cast<int>(Phase::kApproach) && prev_phase_ == static_cast<int>(Phase::kBrake)) {
    ++reapproaches_;
  }
  prev_phase_ = ph;
  if (t_contact_ >= 0.0 && (t_tracking_ < 0.0 || s.t <= t_tracking_ + kFirstContactWindow)) {
    peak_ = std::max(peak_, s.fn);
  }
}

Metrics MetricsAccumulator::finish(long steps, double wall_time_s) const {
  Metrics m;
  m.phases = phases_;
  if (t_contact_ >= 0.0) {
    m.first_contact_s = t_contact_;
    m.first_contact_peak_N = peak_;
  }
  m.reapproaches = reapproaches_;
  m.phase_s = phase_s_;
  if (!any_contact_) {
    m.warnings.push_back(
        "no contact: the normal force never rose above 0 N in the whole run (check the start, "
        "the surface and the reference)");
  }
  const double n = n_ > 0 ? static_cast<double>(n_) : 1.0;
  m.min_normal_force_N = min_fn_;
  m.max_normal_force_N = max_fn_;
  m.contact_lost_s = lost_;
  m.separations = separations_;
  m.over_max_s = over_;
  m.rms_force_error_N = std::sqrt(sum_fe2_ / n);
  m.rms_position_error_m = std::sqrt(sum_pe2_ / n);
  m.max_position_error_m = max_pe_;
  m.max_abs_torque_Nm = max_tau_;
  m.dm_min = dm_min_;
  m.dm_max = dm_max_;
  m.km_min = km_min_;
  m.km_max = km_max_;
  m.min_normal_force_after_disturbance_N = any_dist_ ? min_fn_dist_ : min_fn_;
  m.max_penetration_m = max_pen_;
  m.rms_tangential_error_m = std::sqrt(sum_te2_ / n);
  m.saturated_s = sat_;
  m.damped_inverse_s = damped_;
  m.max_tangential_error_m = max_te_;
  m.max_orientation_error_rad = max_rot_;
  m.friction_work_J = friction_work_;
  m.peak_force_N = peak_fn_;
  m.peak_force_t_s = peak_t_;
  m.metrics_from_s = from_;
  m.max_joint_speed_ratio = max_speed_ratio_;
  m.steps = steps;
  m.wall_time_s = wall_time_s;
  return m;
}

std::vector<std::pair<std::string, double>> Metrics::base_numeric() const {
  return {{"min_normal_force_N", min_normal_force_N},
          {"max_normal_force_N", max_normal_force_N},
          {"contact_lost_s", contact_lost_s},
          {"separations", static_cast<double>(separations)},
          {"over_max_s", over_max_s},
          {"rms_force_error_N", rms_force_error_N},
          {"rms_position_error_m", rms_position_error_m},
          {"max_position_error_m", max_position_error_m},
          {"max_abs_torque_Nm", max_abs_torque_Nm},
          {"dm_min", dm_min},
          {"dm_max", dm_max},
          {"km_min", km_min},
          {"km_max", km_max},
          {"min_normal_force_after_disturbance_N", min_normal_force_after_disturbance_N},
          {"max_penetration_m", max_penetration_m},
          {"rms_tangential_error_m", rms_tangential_error_m},
          {"saturated_s", saturated_s},
          {"damped_inverse_s", damped_inverse_s},
          {"max_tangential_error_m", max_tangential_error_m},
          {"max_orientation_error_rad", max_orientation_error_rad},
          {"friction_work_J", friction_work_J},
          {"peak_force_N", peak_force_N},
          {"peak_force_t_s", peak_force_t_s},
          {"metrics_from_s", metrics_from_s},
          {"max_joint_speed_ratio", max_joint_speed_ratio},
          {"steps", static_cast<double>(steps)},
          {"wall_time_s", wall_time_s}};
}

std::vector<std::pair<std::string, double>> Metrics::numeric() const {
  std::vector<std::pair<std::string, double>> out = base_numeric();
  if (!phases) return out;
  // the supervisor's, after steps and wall_time_s
  out.insert(out.end(), {{"first_contact_s", first_contact_s},
                         {"first_contact_peak_N", first_contact_peak_N},
                         {"reapproaches", static_cast<double>(reapproaches)}});
  return out;
}

namespace {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{}", v);
}

}  // namespace

std::string Metrics::to_json() const {
  std::string out = "{\n";
  for (const auto& [k, v] : numeric()) {
    if (k == "separations" || k == "steps" || k == "reapproaches") {
      out += fmt::format("  \"{}\": {},\n", k, static_cast<long long>(v));
    } else {
      out += fmt::format("  \"{}\": {},\n", k, json_number(v));
    }
  }
  if (phases) {
    out += "  \"phase_s\": {";
    for (int i = 1; i < kPhaseCount; ++i) {
      out += fmt::format("{}\"{}\": {}", i > 1 ? ", " : "", kPhaseNames[static_cast<std::size_t>(i)],
                         json_number(phase_s[static_cast<std::size_t>(i)]));
    }
    out += "},\n";
  }
  if (!warnings.empty()) {
    out += "  \"warnings\": [";
    for (std::size_t i = 0; i < warnings.size(); ++i) {
      out += fmt::format("{}{}", i ? ", " : "", json_literal(warnings[i]));
    }
    out += "],\n";
  }
  if (!safety_stop_reason.empty()) {
    out += fmt::format("  \"safety_stop_reason\": {},\n", json_literal(safety_stop_reason));
  }
  out += fmt::format("  \"plant_engine\": {},\n", json_literal(plant_engine));
  out += fmt::format("  \"status\": {},\n", json_literal(status));
  out += fmt::format("  \"failure\": {}\n}}\n", json_literal(failure));
  return out;
}

}  // namespace fuzzyforce
