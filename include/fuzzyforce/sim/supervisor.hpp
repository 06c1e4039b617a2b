#pragma once
/// \file supervisor.hpp
/// The task supervisor (scenario keys `phases` and `safety`, docs/scenario.md): the whole contact
/// task around any control law, as a state machine over the measured normal force.
///
///   approach --(f_n >= detect_force)--> ramp --(f_d reached)--> track
///   track/ramp --(f_n < detect_below for on_loss.hold)--> brake --(|v_n| <= approach.speed)-->
///       approach (a re-approach) ...
///   any but stop --(t >= retract.at)--> retract --(distance covered)--> hold
///   approach --(longer than approach.timeout)--> hold, the run ends no_contact
///   any --(a safety limit exceeded)--> stop, the run ends safety_stop
///
/// In approach, brake, retract, hold and stop the supervisor's own guarded move (GuardedMove)
/// drives the arm along the reference offset by rho along the outward normal n; the scenario's
/// law runs only in ramp and track, where f_d follows the ramp (Controller::set_force_target)
/// and the reference offset the approach left decays to zero with it, so that the law starts
/// from e_n = 0 (no bump). The law's internal state (integrators) moves only in ramp and track;
/// on a loss it is put back to what it was when the force first fell below detect_below.
///
/// The supervisor is plain data and arithmetic: no allocation, no exception, no Eigen; the
/// simulator feeds it one SupervisorObservation per control instant and asks it for the SupervisorCommand at each
/// stage.

#include <array>
#include <string>
#include <string_view>

#include "fuzzyforce/sim/spec.hpp"

namespace fuzzyforce {

/// The phases; the numbers are the `phase` column of timeseries.csv (0: no supervisor).
enum class Phase : int { kNone = 0, kApproach, kRamp, kTrack, kBrake, kRetract, kHold, kStop };
inline constexpr int kPhaseCount = 8;
inline constexpr std::array<std::string_view, kPhaseCount> kPhaseNames = {
    "none", "approach", "ramp", "track", "brake", "retract", "hold", "stop"};

/// How a supervised run ended.
enum class TaskOutcome { kOk, kSafetyStop, kNoContact };
enum class SafetyLimit { kNone, kMaxForce, kMaxToolSpeed, kMaxForceRate };

/// What the supervisor reads at a control instant.
struct SupervisorObservation {
  double t = 0.0;       ///< s
  double fn = 0.0;      ///< measured normal force (the sensor's, payload removed when the law removes it), N
  double offset = 0.0;  ///< n^T (x - r_d): the tool's height over the reference along n, m
  double gap = 0.0;     ///< distance to the surface, m (> 0 in free space)
  double vn = 0.0;      ///< n^T x_dot, m/s (> 0 leaving the surface)
  double speed = 0.0;   ///< |x_dot| of the tool point, m/s
};

/// What the supervisor commands at one instant.
struct SupervisorCommand {
  bool law = true;       ///< the scenario's law runs (else the guarded move)
  bool frozen = false;   ///< the guarded move holds the captured pose (v_d = a_d = 0)
  double f_d = 0.0;      ///< N, the law's desired normal force
  double offset = 0.0;   ///< rho, m: the reference moved by rho n
  double offset_rate = 0.0;  ///< d rho / dt, m/s
};

/// Events of one observation (a bit set).
enum SupervisorEvent : unsigned {
  kPhaseChanged = 1u,  ///< the phase changed: the command changed
  kSaveLaw = 2u,       ///< save the law's internal state (the force just fell below detect_below)
  kRestoreLaw = 4u,    ///< put the saved state back (a loss was declared)
};

class Supervisor {
 public:
  /// Everything that evolves (a Simulator snapshot copies it).
  struct State {
    Phase phase = Phase::kTrack;
    double t_phase = 0.0;     ///< start of the phase, s
    double rho0 = 0.0;        ///< offset at the last observation (approach) or the phase start
    double t0 = 0.0;          ///< time of rho0, s
    double rate = 0.0;        ///< d rho / dt from t0, m/s
    double f0 = 0.0;          ///< ramp: the detected force, N
    double t_ramp_end = 0.0;  ///< ramp: when f_d reaches force.desired, s
    double t_below = -1.0;    ///< track: since when f_n < detect_below (-1: not below)
    double fn_prev = 0.0, t_prev = -1.0;  ///< the last observation, for the force rate
    long reapproaches = 0;
    bool retracted = false;
    TaskOutcome outcome = TaskOutcome::kOk;
    SafetyLimit limit = SafetyLimit::kNone;
    double limit_value = 0.0, limit_bound = 0.0, limit_t = 0.0;
    double timeout_t = 0.0;   ///< no_contact: when the approach timed out, s
  };

  /// \param f_desired force.desired, N. Starts in approach when phases are enabled, else in
  /// track (safety alone).
  Supervisor(const PhasesSpec& phases, const SafetySpec& safety, double f_desired) noexcept;
  /// The start: the offset of the start pose (the first approach starts there).
  void begin(const SupervisorObservation& o) noexcept;
  /// One control instant's observation at the end of a step; returns SupervisorEvent bits.
  unsigned observe(const SupervisorObservation& o) noexcept;
  /// The command at time t >= the last observation's.
  SupervisorCommand command(double t) const noexcept;
  /// The law's internal state moves forward (ramp and track only).
  bool law_active() const noexcept {
    return st_.phase == Phase::kRamp || st_.phase == Phase::kTrack;
  }
  Phase phase() const noexcept { return st_.phase; }
  const State& state() const noexcept { return st_; }
  void set_state(const State& s) noexcept { st_ = s; }
  /// "safety_stop", "no_contact" or "ok".
  std::string_view status() const noexcept;
  /// For safety_stop: "max_force: 11.03 N > 11 N at t = 2.134 s"; for no_contact: the timeout;
  /// empty for ok. Allocates (after the run).
  std::string reason() const;

 private:
  void enter(Phase p, double t, double rho, double rate) noexcept;
  bool check_safety(const SupervisorObservation& o) noexcept;
  void start_ramp(const SupervisorObservation& o) noexcept;
  PhasesSpec ph_;
  SafetySpec safety_;
  double f_desired_;
  State st_;
};

}  // namespace fuzzyforce
