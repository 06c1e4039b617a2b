// the controller registry: the built-in rows (one per kind) and the registration of others
#include "fuzzyforce/control/registry.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "fuzzyforce/control/classic.hpp"
#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/control/fuzzy.hpp"
#include "fuzzyforce/control/unidirectional.hpp"
#include "fuzzyforce/core/registry.hpp"
#include "keys.hpp"

namespace fuzzyforce {

namespace {

using Nominal = std::shared_ptr<const RobotModel>;
using Law = std::unique_ptr<TaskSpaceController>;

// a gain whose box is [start / 4, 4 start] on a log scale
TunableGain around(const std::string& key, double start) {
  return {key, {key}, {1.0}, start / 4.0, start * 4.0, start, true};
}
TunableGain linear(const std::string& key, double lo, double hi, double start) {
  return {key, {key}, {1.0}, lo, hi, start, false};
}
// the fuzzy rule sets' three d_m levels scaled together (keeps d_s < d_med < d_b)
TunableGain fuzzy_scale() {
  return {"fuzzy.d_scale",
          {"fuzzy.d_small", "fuzzy.d_medium", "fuzzy.d_big"},
          {5.0, 15.0, 25.0},
          0.25,
          4.0,
          1.0,
          true};
}

// The tuning boxes start from the paper's m_m = 1.2, d_m = 15, k_m = 60, Rule Set 2's d levels
// 5/15/25 and lambda = 5, and every other kind's documented defaults (docs/controllers.md).
constexpr const char* kPaperImpedance = "{{type: {}, inertia: 1.2, damping: 15, stiffness: 60}}";
constexpr const char* kPaperFuzzy =
    "{{type: {}, inertia: 1.2, fuzzy: {{d_small: 5, d_medium: 15, d_big: 25, lambda: 5, "
    "k_p: 1, k_n: 1}}}}";

std::deque<ControllerKind> builtin_kinds() {
  using T = ControllerType;
  const auto start = [](const char* pattern, T t) {
    return fmt::format(fmt::runtime(pattern), to_string(t));
  };
  std::deque<ControllerKind> k;
  k.push_back({"impedance", "eq. 7 with fixed d_m and k_m (the paper's baseline)",
               T::kImpedance, {"damping", "stiffness"}, true, detail::read_impedance_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<ImpedanceController>(std::move(n), t, s.inertia,
                                                              s.damping, s.stiffness);
               },
               {around("inertia", 1.2), around("damping", 15.0), around("stiffness", 60.0)},
               start(kPaperImpedance, T::kImpedance), ""});
  k.push_back({"fuzzy_unidirectional",
               "eq. 7 with d_m from Rule Set 2 and k_m = lambda d_m (the paper's law, eq. 20)",
               T::kFuzzyUnidirectional, {"fuzzy"}, true, detail::read_rule_set_2_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<FuzzyUnidirectionalController>(
                     std::move(n), t, s.inertia, make_rule_set_params(s.fuzzy));
               },
               {around("inertia", 1.2), fuzzy_scale(), around("fuzzy.lambda", 5.0)},
               start(kPaperFuzzy, T::kFuzzyUnidirectional), ""});
  k.push_back({"fuzzy_rule_set_1", "eq. 7 with both d_m and k_m from Rule Set 1",
               T::kFuzzyRuleSet1, {"fuzzy"}, true, detail::read_rule_set_1_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<FuzzyRuleSet1Controller>(std::move(n), t, s.inertia,
                                                                  make_rule_set_params(s.fuzzy));
               },
               {around("inertia", 1.2), fuzzy_scale(), around("fuzzy.lambda", 5.0)},
               start(kPaperFuzzy, T::kFuzzyRuleSet1), ""});
  k.push_back({"fuzzy_rule_base", "eq. 7 with d_m (and k_m) from a rule base the scenario declares",
               T::kFuzzyRuleBase, {"rule_base"}, true, detail::read_rule_base_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<FuzzyRuleBaseController>(
                     std::move(n), t, s.inertia, make_rule_base(s), s.rule_base.signals,
                     s.rule_base.lambda);
               },
               {}, "", "its rules are the scenario's own: nothing fixed to tune"});
  k.push_back({"force_pi",
               "explicit force PI along n with active damping, motion PD on the tangents (Volpe "
               "and Khosla 1993)",
               T::kForcePi, {"force_gains", "motion"}, false, detail::read_force_pi_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<ForcePiController>(std::move(n), t, s.classic.force_pi,
                                                            s.classic.force_pi_motion);
               },
               {linear("force_gains.kp", 0.0, 1.0, 0.0), around("force_gains.ki", 10.0),
                around("force_gains.damping", 100.0)},
               "", ""});
  k.push_back({"impedance_force_tracking",
               "eq. 7 with a reference offset along n adapted to the force error (Seraji and "
               "Colbaugh 1997)",
               T::kImpedanceForceTracking, {"inertia", "damping", "stiffness", "adaptation"}, false,
               detail::read_impedance_force_tracking_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<ImpedanceForceTrackingController>(
                     std::move(n), t, s.inertia, s.damping, s.stiffness, s.classic.adaptation_rate,
                     s.classic.adaptation_max_offset);
               },
               {around("inertia", 1.2), around("damping", 15.0), around("stiffness", 60.0),
                around("adaptation.rate", 0.03)},
               start(kPaperImpedance, T::kImpedanceForceTracking), ""});
  k.push_back({"admittance",
               "an outer admittance on the measured force around an inner position loop of stated "
               "bandwidth",
               T::kAdmittance, {"admittance", "inner_loop"}, false, detail::read_admittance_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<AdmittanceController>(
                     std::move(n), t, s.classic.admittance_normal, s.classic.admittance_tangent,
                     s.classic.admittance_max_offset, s.classic.inner_bandwidth,
                     s.classic.inner_damping_ratio);
               },
               {around("admittance.normal.mass", 1.0), around("admittance.normal.damping", 300.0),
                around("inner_loop.bandwidth", 20.0)},
               "", ""});
  k.push_back({"hybrid",
               "Raibert-Craig force/position selection in Khatib's unified operational-space form",
               T::kHybrid, {"force_gains", "position"}, false, detail::read_hybrid_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<HybridController>(std::move(n), t, s.classic.hybrid,
                                                           s.classic.hybrid_position);
               },
               {linear("force_gains.kp", 0.0, 1.0, 0.0), around("force_gains.ki", 20.0),
                around("force_gains.damping", 100.0)},
               "", ""});
  k.push_back({"parallel",
               "Chiaverini-Sciavicco parallel force/position control (the force loop dominates)",
               T::kParallel, {"force_gains", "position"}, false, detail::read_parallel_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<ParallelController>(std::move(n), t, s.classic.parallel,
                                                             s.classic.parallel_position);
               },
               {around("force_gains.kp", 0.001), around("force_gains.ki", 0.01),
                around("position.damping", 40.0)},
               "", ""});
  // ours: gains per unit apparent mass, so no inertia key
  k.push_back({"unidirectional",
               "ours: an explicit normal force command that can only push, with a force floor "
               "(control/unidirectional.hpp)",
               T::kUnidirectional,
               {"force_gain", "integral_rate", "integral_limit", "normal_damping",
                "approach_damping", "push_min", "push_max", "floor_force", "floor_gain",
                "tangent_stiffness", "tangent_damping"},
               false, detail::read_unidirectional_keys,
               [](const ControllerSpec& s, Nominal n, const ForceTargets& t) -> Law {
                 return std::make_unique<UnidirectionalController>(std::move(n), t,
                                                                   s.unidirectional);
               },
               {linear("force_gain", 0.0, 0.9, 0.0), around("integral_rate", 20.0),
                around("normal_damping", 1200.0), linear("floor_gain", 0.0, 8.0, 2.0)},
               "", ""});
  return k;
}

Registry<ControllerKind>& kinds() {
  static Registry<ControllerKind> rows = [] {
    std::deque<ControllerKind> k = builtin_kinds();
    // the rows are the built-in types' one list: in enum order, named by the one name table
    for (std::size_t i = 0; i < k.size(); ++i) {
      if (k[i].type != static_cast<ControllerType>(i) || k[i].name != to_string(k[i].type)) {
        throw std::logic_error("controller registry: built-in row " + k[i].name +
                               " out of the order of ControllerType");
      }
    }
    return Registry<ControllerKind>(std::move(k));
  }();
  return rows;
}

}  // namespace

const std::deque<ControllerKind>& controller_kinds() { return kinds().rows(); }

const ControllerKind* find_controller_kind(std::string_view name) { return kinds().find(name); }

const ControllerKind* controller_kind_of(const ControllerSpec& spec) {
  return find_controller_kind(controller_name(spec));
}

void register_controller_kind(ControllerKind kind) {
  const auto bad = [&](std::string_view what) {
    kinds().refuse("register_controller_kind", what, kind.name);
  };
  kinds().check_name("register_controller_kind", "controller", kind.name);
  if (kind.type != ControllerType::kRegistered) bad("type ControllerType::kRegistered");
  if (!kind.build) bad("a row with a builder");
  for (const TunableGain& g : kind.tunables) {
    if (g.keys.size() != g.factors.size() || !(g.lo < g.hi) || (g.log && !(g.lo > 0.0)) ||
        !(g.start >= g.lo && g.start <= g.hi)) {
      bad("tunable gains with one factor per key and lo <= start <= hi, lo < hi (lo > 0 on a "
          "log scale)");
    }
  }
  kinds().add(std::move(kind));
}

std::string controller_kind_list(std::string_view last_separator) {
  return kinds().names(last_separator);
}

}  // namespace fuzzyforce
