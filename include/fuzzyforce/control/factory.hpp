#pragma once
/// \file factory.hpp
/// controller and force specs to a Controller. Each function validates what the loader cannot
/// know and throws std::invalid_argument with an expected/got message.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/spec.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"

namespace fuzzyforce {

ForceTargets make_force_targets(const ForceSpec& spec);
/// The rule-set parameters of controller.fuzzy (km_* <= 0 means lambda x the d centre).
fuzzy::RuleSetParams make_rule_set_params(const FuzzySpec& spec);
/// The rule base a fuzzy controller type uses; throws std::invalid_argument for impedance.
fuzzy::RuleBase make_rule_base(const ControllerSpec& spec);
/// The payload the controller believes the tool holds (robot.payload of the nominal model).
struct NominalPayload {
  double mass = 0.0;                                ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    ///< m, tool frame
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();///< m/s^2, base frame
};

/// Every controller type of the scenario schema; the controller shares ownership of `nominal`.
/// `q_rest` (initial.q_rest; empty: zeros) is the null-space rest posture of a redundant arm;
/// `payload` what controller.payload_compensation removes from the measured wrench;
/// `torque_limits` (actuators.torque_limits; empty: none) the joints' limits, which a law that
/// knows them (unidirectional) stays inside.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            std::shared_ptr<const RobotModel> nominal,
                                            const ForceTargets& targets,
                                            const std::vector<double>& q_rest = {},
                                            const std::optional<NominalPayload>& payload = {},
                                            const std::vector<double>& torque_limits = {});

/// The keys every kind shares (singularity handling, null space, orientation, payload
/// compensation) applied to `c`, as make_controller does; also for a law of the simulator's own
/// (the task supervisor's guarded move). Configure-time.
void configure_task_space(TaskSpaceController& c, const ControllerSpec& spec,
                          const std::vector<double>& q_rest,
                          const std::optional<NominalPayload>& payload);

}  // namespace fuzzyforce
