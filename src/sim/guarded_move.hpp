#pragma once
// The task supervisor's own law (sim/supervisor.hpp): a guarded move in operational space,
//   w = a_d + k_p (x_d - x) + k_d (v_d - x_dot)  on the position rows (per unit mass),
//   tau = J^T (Lambda w + mu + p) (+ the orientation impedance and the null space),
// with the measured contact force NOT cancelled, so that the contact meets the arm's own
// apparent mass along n (the landing estimate v sqrt(k_e m_app), docs/controllers.md). It has
// no internal state: the supervisor switches to and from it without a transient of its own.
#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/sim/supervisor.hpp"

namespace fuzzyforce {

/// 20 rad/s, critically damped (the tangential and orientation defaults of the laws)
inline constexpr double kGuardedStiffness = 400.0;  // 1/s^2
inline constexpr double kGuardedDamping = 40.0;     // 1/s

class GuardedMove final : public TaskSpaceController {
 public:
  GuardedMove(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets);
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "guarded_move"; }
  GainRange gain_range() const noexcept override {
    return {kGuardedDamping, kGuardedStiffness, 1.0, std::numeric_limits<double>::infinity()};
  }

 private:
  VectorX zero_;
};

/// The law the simulator calls under the task supervisor: the scenario's law in ramp and track
/// (with the supervisor's f_d and reference offset), the guarded move otherwise; the law's
/// internal state moves only in ramp and track. Without a supervisor the simulator calls the
/// scenario's law directly: a step without the keys does no work for them.
class SupervisedLaw final : public Controller {
 public:
  /// Every reference outlives this (the simulator's members); `hold_x` is the pose a frozen
  /// phase holds, `space` the position rows.
  SupervisedLaw(Controller& law, GuardedMove& guard, const Supervisor& sup, const VectorX& hold_x,
                int space, const ControlInput& prototype);
  void advance(double dt) noexcept override {
    if (sup_.law_active()) law_.advance(dt);
  }
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return law_.type_name(); }
  GainRange gain_range() const noexcept override { return law_.gain_range(); }

 private:
  Controller& law_;
  GuardedMove& guard_;
  const Supervisor& sup_;
  const VectorX& hold_x_;
  int space_;
  ControlInput in_;  // the input with the supervisor's reference
};

}  // namespace fuzzyforce
