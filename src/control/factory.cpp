#include "fuzzyforce/control/factory.hpp"

#include <stdexcept>
#include <string>

#include "fuzzyforce/control/classic.hpp"
#include "fuzzyforce/control/fuzzy.hpp"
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
      break;
  }
  throw std::invalid_argument(
      "controller.type: expected fuzzy_unidirectional, fuzzy_rule_set_1 or fuzzy_rule_base (a "
      "controller with a rule base), found " +
      std::string(to_string(spec.type)));
}

namespace {

std::unique_ptr<TaskSpaceController> make_task_space_controller(
    const ControllerSpec& spec, std::shared_ptr<const RobotModel> nominal,
    const ForceTargets& targets) {
  switch (spec.type) {
    case ControllerType::kImpedance:
      return std::make_unique<ImpedanceController>(std::move(nominal), targets, spec.inertia,
                                                   spec.damping, spec.stiffness);
    case ControllerType::kFuzzyUnidirectional:
      return std::make_unique<FuzzyUnidirectionalController>(
          std::move(nominal), targets, spec.inertia, make_rule_set_params(spec.fuzzy));
    case ControllerType::kFuzzyRuleSet1:
      return std::make_unique<FuzzyRuleSet1Controller>(std::move(nominal), targets, spec.inertia,
                                                       make_rule_set_params(spec.fuzzy));
    case ControllerType::kFuzzyRuleBase:
      return std::make_unique<FuzzyRuleBaseController>(
          std::move(nominal), targets, spec.inertia, make_rule_base(spec), spec.rule_base.signals,
          spec.rule_base.lambda);
    case ControllerType::kForcePi:
      return std::make_unique<ForcePiController>(std::move(nominal), targets, spec.classic.force_pi,
                                                 spec.classic.force_pi_motion);
    case ControllerType::kImpedanceForceTracking:
      return std::make_unique<ImpedanceForceTrackingController>(
          std::move(nominal), targets, spec.inertia, spec.damping, spec.stiffness,
          spec.classic.adaptation_rate, spec.classic.adaptation_max_offset);
    case ControllerType::kAdmittance:
      return std::make_unique<AdmittanceController>(
          std::move(nominal), targets, spec.classic.admittance_normal,
          spec.classic.admittance_tangent, spec.classic.admittance_max_offset,
          spec.classic.inner_bandwidth, spec.classic.inner_damping_ratio);
    case ControllerType::kHybrid:
      return std::make_unique<HybridController>(std::move(nominal), targets, spec.classic.hybrid,
                                                spec.classic.hybrid_position);
    case ControllerType::kParallel:
      return std::make_unique<ParallelController>(std::move(nominal), targets,
                                                  spec.classic.parallel,
                                                  spec.classic.parallel_position);
    case ControllerType::kUnidirectional:
      return std::make_unique<UnidirectionalController>(std::move(nominal), targets,
                                                        spec.unidirectional);
  }
  throw std::invalid_argument("controller.type: expected one of impedance, fuzzy_unidirectional, "
                              "fuzzy_rule_set_1, fuzzy_rule_base, force_pi, impedance_force_tracking, "
                              "admittance, hybrid, parallel, unidirectional");
}

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            std::shared_ptr<const RobotModel> nominal,
                                            const ForceTargets& targets,
                                            const std::vector<double>& q_rest,
                                            const std::optional<NominalPayload>& payload,
                                            const std::vector<double>& torque_limits) {
  auto c = make_task_space_controller(spec, std::move(nominal), targets);
  if (auto* u = dynamic_cast<UnidirectionalController*>(c.get())) {
    u->set_torque_limits(torque_limits);
  }
  c->set_singularity_handling(spec.singular_threshold, spec.singular_damping);
  c->set_null_space(spec.null_space.stiffness, spec.null_space.damping, q_rest);
  c->set_orientation(spec.orientation.stiffness, spec.orientation.damping);
  if (spec.payload_compensation && payload) {
    c->set_payload_compensation(payload->mass, payload->com, payload->gravity);
  }
  return c;
}

}  // namespace fuzzyforce
