#include "fuzzyforce/control/factory.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/control/unidirectional.hpp"

namespace fuzzyforce {

ForceTargets make_force_targets(const ForceSpec& spec) {
  return ForceTargets{spec.desired, spec.max, spec.min};
}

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
  switch (spec.type) {
    case ControllerType::kFuzzyUnidirectional:
      return fuzzy::make_rule_set_2(make_rule_set_params(spec.fuzzy));
    case ControllerType::kFuzzyRuleSet1:
      return fuzzy::make_rule_set_1(make_rule_set_params(spec.fuzzy));
    case ControllerType::kFuzzyRuleBase: {
      const RuleBaseSpec& rb = spec.rule_base;
      return fuzzy::RuleBase(rb.inputs, rb.outputs, rb.rules);
    }
    case ControllerType::kImpedance:
    case ControllerType::kForcePi:
    case ControllerType::kImpedanceForceTracking:
    case ControllerType::kAdmittance:
    case ControllerType::kHybrid:
    case ControllerType::kParallel:
    case ControllerType::kUnidirectional:
    case ControllerType::kRegistered:
      break;
  }
  throw std::invalid_argument(
      "controller.type: expected fuzzy_unidirectional, fuzzy_rule_set_1 or fuzzy_rule_base (a "
      "controller with a rule base), found " +
      std::string(controller_name(spec)));
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            std::shared_ptr<const RobotModel> nominal,
                                            const ForceTargets& targets,
                                            const std::vector<double>& q_rest,
                                            const std::optional<NominalPayload>& payload,
                                            const std::vector<double>& torque_limits) {
  const ControllerKind* kind = controller_kind_of(spec);
  if (kind == nullptr) {
    throw std::invalid_argument(fmt::format("controller.type: expected one of {}, found '{}'",
                                            controller_kind_list(", "), controller_name(spec)));
  }
  auto c = kind->build(spec, std::move(nominal), targets);
  if (!c) {
    throw std::invalid_argument(fmt::format(
        "controller.type: the builder of {} returned no controller", kind->name));
  }
  if (auto* u = dynamic_cast<UnidirectionalController*>(c.get())) {
    u->set_torque_limits(torque_limits);
  }
  configure_task_space(*c, spec, q_rest, payload);
  return c;
}

void configure_task_space(TaskSpaceController& c, const ControllerSpec& spec,
                          const std::vector<double>& q_rest,
                          const std::optional<NominalPayload>& payload) {
  c.set_singularity_handling(spec.singular_threshold, spec.singular_damping);
  c.set_null_space(spec.null_space.stiffness, spec.null_space.damping, q_rest);
  c.set_orientation(spec.orientation.stiffness, spec.orientation.damping);
  if (spec.payload_compensation && payload) {
    c.set_payload_compensation(payload->mass, payload->com, payload->gravity);
  }
}

}  // namespace fuzzyforce
