#include <stdexcept>

#include "fuzzyforce/control/fuzzy.hpp"
#include "fuzzyforce/sim/build.hpp"

namespace fuzzyforce {

namespace {

std::unique_ptr<TaskSpaceController> make_task_space_controller(const ControllerSpec& spec,
                                                                const RobotModel& nominal,
                                                                const ForceTargets& targets);

}  // namespace

fuzzy::RuleSetParams make_rule_set_params(const FuzzySpec& f) {
  fuzzy::RuleSetParams p;
  p.d_small = f.d_small;
  p.d_medium = f.d_medium;
  p.d_big = f.d_big;
  p.lambda = f.lambda;
  p.k_p = f.k_p;
  p.k_n = f.k_n;
  p.k_small = f.k_small;
  p.k_medium = f.k_medium;
  p.k_big = f.k_big;
  if (f.km_small > 0.0) p.km_small = f.km_small;
  if (f.km_medium > 0.0) p.km_medium = f.km_medium;
  if (f.km_big > 0.0) p.km_big = f.km_big;
  return p;
}

fuzzy::RuleBase make_rule_base(const ControllerSpec& spec) {
  if (spec.type == "fuzzy_unidirectional") {
    return fuzzy::make_rule_set_2(make_rule_set_params(spec.fuzzy));
  }
  if (spec.type == "fuzzy_rule_set_1") {
    return fuzzy::make_rule_set_1(make_rule_set_params(spec.fuzzy));
  }
  if (spec.type == "fuzzy_rule_base") {
    const RuleBaseSpec& rb = spec.rule_base;
    return fuzzy::RuleBase(rb.inputs, rb.outputs, rb.rules);
  }
  throw std::invalid_argument(
      "controller.type: expected fuzzy_unidirectional, fuzzy_rule_set_1 or fuzzy_rule_base (a "
      "controller with a rule base), found " +
      spec.type);
}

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
  const fuzzy::RuleSetParams p = make_rule_set_params(spec.fuzzy);
  if (spec.type == "fuzzy_unidirectional") {
    return std::make_unique<FuzzyUnidirectionalController>(nominal, targets, spec.inertia, p);
  }
  if (spec.type == "fuzzy_rule_set_1") {
    return std::make_unique<FuzzyRuleSet1Controller>(nominal, targets, spec.inertia, p);
  }
  if (spec.type == "fuzzy_rule_base") {
    return std::make_unique<FuzzyRuleBaseController>(nominal, targets, spec.inertia,
                                                     make_rule_base(spec), spec.rule_base.signals,
                                                     spec.rule_base.lambda);
  }
  throw std::invalid_argument(
      "controller.type: expected impedance, fuzzy_unidirectional, fuzzy_rule_set_1 or "
      "fuzzy_rule_base, got " +
      spec.type);
}

}  // namespace

}  // namespace fuzzyforce
