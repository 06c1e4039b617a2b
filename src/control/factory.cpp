#include <stdexcept>

#include "fuzzyforce/control/fuzzy.hpp"
#include "fuzzyforce/sim/build.hpp"

namespace fuzzyforce {

namespace {

std::unique_ptr<TaskSpaceController> make_task_space_controller(const ControllerSpec& spec,
                                                                const RobotModel& nominal,
                                                                const ForceTargets& targets);

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const RobotModel& nominal,
                                            const ForceTargets& targets) {
  auto c = make_task_space_controller(spec, nominal, targets);
  c->set_singularity_handling(spec.singular_threshold, spec.singular_damping);
  return c;
}

namespace {

std::unique_ptr<TaskSpaceController> make_task_space_controller(const ControllerSpec& spec,
                                                                const RobotModel& nominal,
                                                                const ForceTargets& targets) {
  if (spec.type == "impedance") {
    return std::make_unique<ImpedanceController>(nominal, targets, spec.inertia, spec.damping,
                                                 spec.stiffness);
  }
  fuzzy::RuleSetParams p;
  p.d_small = spec.fuzzy.d_small;
  p.d_medium = spec.fuzzy.d_medium;
  p.d_big = spec.fuzzy.d_big;
  p.lambda = spec.fuzzy.lambda;
  p.k_p = spec.fuzzy.k_p;
  p.k_n = spec.fuzzy.k_n;
  p.k_small = spec.fuzzy.k_small;
  p.k_medium = spec.fuzzy.k_medium;
  p.k_big = spec.fuzzy.k_big;
  // a negative centre in the spec means "lambda x the d centre" (the default)
  if (spec.fuzzy.km_small > 0.0) p.km_small = spec.fuzzy.km_small;
  if (spec.fuzzy.km_medium > 0.0) p.km_medium = spec.fuzzy.km_medium;
  if (spec.fuzzy.km_big > 0.0) p.km_big = spec.fuzzy.km_big;
  if (spec.type == "fuzzy_unidirectional") {
    return std::make_unique<FuzzyUnidirectionalController>(nominal, targets, spec.inertia, p);
  }
  if (spec.type == "fuzzy_rule_set_1") {
    return std::make_unique<FuzzyRuleSet1Controller>(nominal, targets, spec.inertia, p);
  }
  throw std::invalid_argument(
      "controller.type: expected impedance, fuzzy_unidirectional or fuzzy_rule_set_1, got " +
      spec.type);
}

}  // namespace

}  // namespace fuzzyforce
