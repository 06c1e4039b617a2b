#include "fuzzyforce/sim/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "fuzzyforce/io/json.hpp"
#include "link_geometry.hpp"

namespace fuzzyforce {

using link_geometry::bounded_solid;
using link_geometry::capsule_depth;
using link_geometry::capsule_inside;

namespace {

// first_contact_peak_N: the window after the ramp reached force.desired, s
constexpr double kFirstContactWindow = 0.5;

// the scenario's law is in charge (no supervisor, or its ramp and track)
bool law_phase(int phase) noexcept {
  return phase == 0 || phase == static_cast<int>(Phase::kRamp) ||
         phase == static_cast<int>(Phase::kTrack);
}

}  // namespace

void MetricsAccumulator::set_links(const RobotModel& plant, const Surface& surface,
                                   std::vector<double> radii) {
  LinkPoints p;
  const int n = plant.link_points(VectorQ::Zero(plant.dof()), p);
  link_checked_ = false;
  if (n < 2) return;
  double reach = 0.0;
  for (int k = 0; k + 1 < n; ++k) reach += (p[std::size_t(k + 1)] - p[std::size_t(k)]).norm();
  for (int k = 0; k + 1 < n; ++k) {
    const auto u = static_cast<std::size_t>(k);
    double r = u < radii.size() ? radii[u] : std::numeric_limits<double>::quiet_NaN();
    if (std::isnan(r)) r = plant.link_radius(k);
    if (std::isnan(r)) r = kDefaultLinkRadiusPerReach * reach;
    link_radius_[u] = r;
  }
  link_query_ = make_surface_query(surface.dim());
  link_plant_ = &plant;
  link_surface_ = &surface;
  link_checked_ = bounded_solid(surface, link_query_);
}

namespace {

// link k of the n link points p as checked: its ends and radius; false: nothing to check (the
// tool's link is its axis without the kToolZone where the tool touches by design)
bool checked_link(const LinkPoints& p, int n, int k, const std::array<double, kMaxDof + 1>& radius,
                  Eigen::Vector3d& a, Eigen::Vector3d& b, double& r) noexcept {
  const auto u = static_cast<std::size_t>(k);
  a = p[u];
  b = p[u + 1];
  r = radius[u];
  if (k + 2 < n) return true;
  const double len = (b - a).norm();
  if (len <= MetricsAccumulator::kToolZone) return false;
  b = a + (1.0 - MetricsAccumulator::kToolZone / len) * (b - a);
  r = 0.0;
  return true;
}

}  // namespace

double MetricsAccumulator::deepest_link(const VectorQ& q, double need, int& link) const noexcept {
  LinkPoints p;
  const int n = link_plant_->link_points(q, p);
  double deepest = -HUGE_VAL;
  link = -1;
  Eigen::Vector3d a, b;
  double r = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    if (!checked_link(p, n, k, link_radius_, a, b, r)) continue;
    const double d = capsule_depth(*link_surface_, a, b, r, need, link_query_);
    if (d > deepest) deepest = d, link = k;
  }
  return deepest;
}

double MetricsAccumulator::link_penetration(const VectorQ& q, int& link) const noexcept {
  link = -1;
  if (link_plant_ == nullptr) return -HUGE_VAL;
  return deepest_link(q, -HUGE_VAL, link);  // refined everywhere
}

// at every step only whether a link is inside (the link found inside last time first, the search
// ending at the first point inside): link_depth_ keeps the deepest point seen, link_deepest_ the
// last link found inside
void MetricsAccumulator::add_links(const SimSample& s, double dt) noexcept {
  // at most one check per kLinkCheckPeriod of simulated time (the first sample always), which
  // credits the time since the last check: a link entering the part is not a sub-millisecond
  // event, and the check costs several surface queries
  link_pending_ += dt;
  if (link_checked_once_ && link_pending_ < kLinkCheckPeriod - 1e-12) return;
  link_checked_once_ = true;
  const double credit = link_pending_;
  link_pending_ = 0.0;
  LinkPoints p;
  const int n = link_plant_->link_points(s.q, p);
  Eigen::Vector3d a, b;
  double r = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const int k = i == 0 ? std::max(0, link_deepest_) : (i <= link_deepest_ ? i - 1 : i);
    if (!checked_link(p, n, k, link_radius_, a, b, r)) continue;
    double seen = -HUGE_VAL;
    if (!capsule_inside(*link_surface_, a, b, r, link_query_, seen)) continue;
    link_contact_ += credit;
    if (link_first_t_ < 0.0) link_first_t_ = s.t;
    link_depth_ = std::max(link_depth_, seen);
    link_deepest_ = k;
    return;
  }
}

MetricsAccumulator::MetricsAccumulator(double from, double f_dm, double f_max,
                                       double t_disturbance)
    : from_(from), f_dm_(f_dm), f_max_(f_max), t_dist_(t_disturbance), limit_cycle_(f_dm) {}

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
  if (link_checked_ && link_plant_ != nullptr) add_links(s, dt);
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
  const bool separation = have_prev_ && prev_contact_ && !contact;
  if (separation) ++separations_;
  limit_cycle_.add(s.t, fn, separation, s.fdist.size() > 0 && s.fdist.squaredNorm() > 0.0);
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
  if (link_first_t_ >= 0.0) {
    LinkPoints p;
    const int ends = link_plant_->link_points(VectorQ::Zero(link_plant_->dof()), p);
    const auto end = [&](int k) {
      return k == 0 ? std::string("the base") : k + 1 == ends ? std::string("the tool")
                                                              : fmt::format("joint {}", k);
    };
    m.warnings.push_back(fmt::format(
        "link contact: the arm passed through the workpiece for {:.4g} s of the run (first at "
        "t = {:.4g} s; the link from {} to {} last, at least {:.3g} mm inside); the contact "
        "acts on the tool only, so nothing pushed the link out: check the arm's pose against the "
        "part",
        link_contact_, link_first_t_, end(link_deepest_), end(link_deepest_ + 1),
        1e3 * link_depth_));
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
  m.link_contact_s = link_contact_;  // 0 where nothing is checked (set_links)
  m.steps = steps;
  m.wall_time_s = wall_time_s;
  const LimitCycle lc = limit_cycle_.finish();
  m.limit_cycle = lc.limit_cycle;
  if (lc.limit_cycle) {
    m.limit_cycle_amplitude_N = lc.amplitude_N;
    m.limit_cycle_period_s = lc.period_s;
    m.limit_cycle_t_s = lc.t_s;
  }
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
          {"link_contact_s", link_contact_s},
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
  out += fmt::format("  \"limit_cycle\": {},\n", limit_cycle ? "true" : "false");
  out += fmt::format("  \"limit_cycle_amplitude_N\": {},\n", json_number(limit_cycle_amplitude_N));
  out += fmt::format("  \"limit_cycle_period_s\": {},\n", json_number(limit_cycle_period_s));
  out += fmt::format("  \"limit_cycle_t_s\": {},\n", json_number(limit_cycle_t_s));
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
