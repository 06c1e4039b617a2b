#pragma once
/// \file metrics.hpp
/// Run metrics, accumulated at every step (not only at output samples) over t >= metrics.from,
/// the window; peak_force_N and peak_force_t_s cover the whole run from t = 0. The key names are
/// a contract (docs/outputs.md).

#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "fuzzyforce/sim/limit_cycle.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {

struct Metrics {
  double min_normal_force_N = 0.0;
  double max_normal_force_N = 0.0;
  double contact_lost_s = 0.0;    ///< time with fn <= 0
  long separations = 0;           ///< in-contact (fn > 0) to lost (fn <= 0) transitions
  double over_max_s = 0.0;        ///< time with fn >= f_max
  double rms_force_error_N = 0.0; ///< RMS of fn - f_dm
  double rms_position_error_m = 0.0;
  double max_position_error_m = 0.0;
  double max_abs_torque_Nm = 0.0;
  double dm_min = 0.0;
  double dm_max = 0.0;
  double km_min = 0.0;
  double km_max = 0.0;
  /// min fn over t >= the first disturbance's start (NaN-free: equals min_normal_force_N when
  /// there is no disturbance)
  double min_normal_force_after_disturbance_N = 0.0;
  double max_penetration_m = 0.0;  ///< largest signed distance into the solid
  double rms_tangential_error_m = 0.0;  ///< RMS of t^T (r_d - r)
  double saturated_s = 0.0;        ///< time with a torque limit active
  double damped_inverse_s = 0.0;   ///< time with the damped inverse active (near a singularity)
  double max_tangential_error_m = 0.0;    ///< largest |T^T (r_d - r)|
  double max_orientation_error_rad = 0.0; ///< largest angle of R_d R^T (a pose task; else 0)
  double friction_work_J = 0.0;  ///< work the friction force did on the tool (<= 0: it dissipates)
  double peak_force_N = 0.0;     ///< largest fn of the whole run (from t = 0, not the window)
  double peak_force_t_s = 0.0;   ///< when peak_force_N happened (the first time, on a tie)
  double metrics_from_s = 0.0;   ///< the window's start (metrics.from)
  /// largest |dq_i| / velocity_i over the joints with a velocity limit (URDF `limit velocity`)
  /// and over the whole run, not only the metrics window (a limit holds from the start); 0 for
  /// an arm without velocity limits. Above 1: the run moved a joint faster than its limit.
  double max_joint_speed_ratio = 0.0;
  /// time (over the whole run) with a link of the arm inside the workpiece: a link's capsule
  /// (MetricsAccumulator::set_links) at a positive signed distance; the contact models act on
  /// the tool only, so this is a collision nothing in the run pushes back on. 0 where nothing is
  /// checked: without set_links, for a plant without link points, and for a solid without bounds
  /// (line, plane, heightfield, cylinder, a hole or a cavity), below which a robot's base stands
  /// "inside" the model but not inside a real part.
  double link_contact_s = 0.0;
  long steps = 0;
  double wall_time_s = 0.0;
  /// chatter after the transient (sim/limit_cycle.hpp): a sustained periodic oscillation of f_n
  /// or repeated separations within a second of the window, away from disturbances; with the
  /// first such second's half peak-to-peak, period and start (0, 0, NaN without one)
  bool limit_cycle = false;
  double limit_cycle_amplitude_N = 0.0;
  double limit_cycle_period_s = 0.0;
  double limit_cycle_t_s = std::numeric_limits<double>::quiet_NaN();  ///< its second's start
  // the task supervisor's metrics (phases on: `phases` true), over the whole run, not only
  // t >= metrics.from
  bool phases = false;
  double first_contact_s = std::numeric_limits<double>::quiet_NaN();  ///< ramp's start (NaN: none)
  /// largest fn from first contact until 0.5 s after the ramp reached force.desired, N
  double first_contact_peak_N = std::numeric_limits<double>::quiet_NaN();
  long reapproaches = 0;  ///< approaches after a loss
  std::array<double, kPhaseCount> phase_s{};  ///< time in each Phase, s (index: the Phase)
  bool ok = true;
  std::string plant_engine = "fuzzyforce";  ///< plant.engine of the run: fuzzyforce | mujoco
  std::string status = "ok";  ///< ok | failed | safety_stop | no_contact (docs/outputs.md)
  std::string failure;        ///< why, when failed or no_contact
  std::string safety_stop_reason;  ///< the limit, its value, its bound and the time (safety_stop)
  /// the simulator's load-time warnings, then the run's (no contact); in the JSON when any
  std::vector<std::string> warnings;

  /// (key, value) pairs of the numeric metrics in their contract order (with phases: then
  /// first_contact_s, first_contact_peak_N, reapproaches).
  std::vector<std::pair<std::string, double>> numeric() const;
  /// numeric() without the supervisor's keys.
  std::vector<std::pair<std::string, double>> base_numeric() const;
  /// metrics.json text.
  std::string to_json() const;
};

/// Accumulates Metrics from the samples of a run. add() is noexcept and allocation-free.
class MetricsAccumulator {
 public:
  MetricsAccumulator(double from, double f_dm, double f_max, double t_disturbance);
  /// Take the joints' velocity limits of `plant` for max_joint_speed_ratio (without this call
  /// it stays 0). Configure-time.
  void set_joint_speed_limits(const RobotModel& plant);
  /// Check the arm's links against the workpiece every kLinkCheckPeriod (link_contact_s and a
  /// warning):
  /// link k a capsule from link_points()[k] to [k + 1] of radius radii[k] (empty or NaN entries:
  /// plant.link_radius(k), else kDefaultLinkRadiusPerReach times the arm's reach at q = 0),
  /// tested against surface.query's signed distance; the last link, which carries the tool
  /// point, by its axis only and without the kToolZone next to the tool point (where the tool
  /// touches by design). Both must outlive the accumulator. No check (link_contact_s 0) for a
  /// plant without link points or an unbounded solid (Metrics::link_contact_s). Configure-time
  /// (allocates).
  void set_links(const RobotModel& plant, const Surface& surface, std::vector<double> radii = {});
  /// The largest d + r of the link capsules at joint positions q (d the surface's signed
  /// distance along the link's axis, r its radius): > 0 how deep the deepest link is inside the
  /// part, m, <= 0 all out; `link` gets its index (-1: no links set). noexcept, no heap.
  double link_penetration(const VectorQ& q, int& link) const noexcept;
  /// the default link radius per metre of reach (sum of the links' lengths at q = 0): 2 cm for
  /// the paper's 1.2 m arm, as the 4 cm links of robots/planar_2link.urdf
  static constexpr double kDefaultLinkRadiusPerReach = 1.0 / 60.0;
  /// the stretch of the last link next to the tool point that is not checked, m
  static constexpr double kToolZone = 0.01;
  /// the links are checked at most this often (simulated time, s; every step when dt is longer)
  static constexpr double kLinkCheckPeriod = 1e-3;
  /// \param[in] s the state at the end of a step. \param[in] dt the step.
  void add(const SimSample& s, double dt) noexcept;
  Metrics finish(long steps, double wall_time_s) const;
  long separations() const noexcept { return separations_; }

 private:
  void add_phase(const SimSample& s, double dt) noexcept;
  void add_links(const SimSample& s, double dt) noexcept;
  // the deepest link at q, refined only where a link could be deeper than `need`
  double deepest_link(const VectorQ& q, double need, int& link) const noexcept;
  double from_, f_dm_, f_max_, t_dist_;
  long n_ = 0;
  bool prev_contact_ = true;
  bool have_prev_ = false;
  double min_fn_ = 0.0, max_fn_ = 0.0, lost_ = 0.0, over_ = 0.0, sum_fe2_ = 0.0, sum_pe2_ = 0.0;
  double max_pe_ = 0.0, max_tau_ = 0.0, dm_min_ = 0.0, dm_max_ = 0.0, km_min_ = 0.0, km_max_ = 0.0;
  double min_fn_dist_ = 0.0, max_pen_ = 0.0, sum_te2_ = 0.0, sat_ = 0.0, damped_ = 0.0;
  double max_te_ = 0.0, max_rot_ = 0.0, friction_work_ = 0.0;
  long separations_ = 0;
  bool any_dist_ = false;
  bool any_sample_ = false;  ///< of the whole run (n_ counts the window's)
  double peak_fn_ = 0.0, peak_t_ = 0.0;
  LimitCycleDetector limit_cycle_;
  // the phases (the whole run) and whether the contact ever closed
  bool phases_ = false, any_contact_ = false, have_gains_ = false;
  int prev_phase_ = 0;
  double t_contact_ = -1.0, t_tracking_ = -1.0, peak_ = 0.0;
  long reapproaches_ = 0;
  std::array<double, kPhaseCount> phase_s_{};
  // the links against the surface (set_links); the query is mutable scratch, sized once
  const RobotModel* link_plant_ = nullptr;
  const Surface* link_surface_ = nullptr;
  std::array<double, kMaxDof + 1> link_radius_{};
  mutable SurfaceQuery link_query_;
  double link_contact_ = 0.0, link_depth_ = 0.0, link_first_t_ = -1.0;
  int link_deepest_ = -1;
  bool link_checked_ = true;  ///< false: set_links found nothing to check (link_contact_s 0)
  bool link_checked_once_ = false;
  double link_pending_ = 0.0;  ///< simulated time since the last check, s
  VectorQ inv_speed_limit_;  ///< 1 / velocity limit per joint (0: none); empty: not set
  double max_speed_ratio_ = 0.0;
};

}  // namespace fuzzyforce
