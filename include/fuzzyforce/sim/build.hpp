#pragma once
/// \file build.hpp
/// Scenario specs to objects. Each function validates what the loader cannot know and throws
/// std::invalid_argument with an expected/got message.

#include <memory>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"
#include "fuzzyforce/geometry/surface.hpp"
#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce {

std::unique_ptr<RobotModel> make_robot(const RobotSpec& spec);
std::unique_ptr<Surface> make_surface(const SurfaceSpec& spec);
ForceTargets make_force_targets(const ForceSpec& spec);
/// The rule-set parameters of controller.fuzzy (km_* <= 0 means lambda x the d centre).
fuzzy::RuleSetParams make_rule_set_params(const FuzzySpec& spec);
/// The rule base a fuzzy controller type uses; throws std::invalid_argument for impedance.
fuzzy::RuleBase make_rule_base(const ControllerSpec& spec);
/// Every controller type of the scenario schema; `nominal` must outlive the controller.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const RobotModel& nominal,
                                            const ForceTargets& targets);

}  // namespace fuzzyforce
