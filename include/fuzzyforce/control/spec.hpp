#pragma once
/// \file spec.hpp
/// controller and force: the control law of a scenario and its force targets, as plain SI
/// values (turned into a Controller by make_controller in control/factory.hpp).

#include <any>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/fuzzy/rule_base.hpp"
#include "fuzzyforce/fuzzy/signals.hpp"

namespace fuzzyforce {

/// force: the unidirectional force targets, N (paper eq. 10, Section 4).
struct ForceSpec {
  double desired = 0.0;  ///< f_dm
  double max = 0.0;      ///< f_max > f_min
  double min = 0.0;      ///< f_min >= 0
};

/// controller.fuzzy: membership and consequent parameters of Rule Sets 1 and 2 (eq. 13-20).
struct FuzzySpec {
  double d_small = 5.0;    ///< d_s, N s/m
  double d_medium = 15.0;  ///< d_med, N s/m
  double d_big = 25.0;     ///< d_b, N s/m
  double lambda = 5.0;     ///< eq. 18, 1/s, > 0
  double k_p = 1.0;        ///< slope of `positive` (eq. 13)
  double k_n = 1.0;        ///< slope of `negative` (eq. 14)
  double k_small = 1.0;    ///< gaussian widths (eq. 15-17); no effect on a centre average
  double k_medium = 1.0;
  double k_big = 1.0;
  /// Rule Set 1 stiffness centres, N/m; negative means "lambda x the d centre" (the default).
  double km_small = -1.0;
  double km_medium = -1.0;
  double km_big = -1.0;
};

/// controller.rule_base (type fuzzy_rule_base): a rule base declared in the scenario file, run
/// by the engine of fuzzy/rule_base.hpp. Input i reads signals[i] (fuzzy/signals.hpp) and is
/// named after it; outputs[0] is d_m, outputs[1] (optional) is k_m, else k_m = lambda d_m
/// (eq. 19). Validated by the loader and again by the RuleBase constructor.
struct RuleBaseSpec {
  double lambda = 5.0;                     ///< eq. 18 (signal s) and eq. 19 (k_m), 1/s, > 0
  std::vector<fuzzy::Signal> signals;      ///< one per input
  std::vector<fuzzy::InputSpec> inputs;    ///< names = signal names, slopes k_p, k_n
  std::vector<fuzzy::OutputSpec> outputs;  ///< "d_m", then optionally "k_m"
  std::vector<fuzzy::RuleSpec> rules;
};

/// The parameters of the classic controllers (control/classic.hpp, docs/controllers.md), all
/// with defaults, so `controller: {type: force_pi}` alone is a valid controller (except
/// impedance_force_tracking, which needs eq. 7's inertia, damping and stiffness as impedance
/// does). n is the
/// outward normal, f_n = n^T f the measured normal force, e_f = f_dm - f_n the force error.
struct ClassicSpec {
  /// A PI on the normal force error with active damping: f_cmd = f_dm + kp e_f + ki int e_f,
  /// the integral term clamped to [-integral_limit, integral_limit] (anti-windup).
  struct ForceGains {
    double kp = 0.0;               ///< force_pi, hybrid: 1; parallel: m/N
    double ki = 10.0;              ///< force_pi, hybrid: 1/s; parallel: m/(N s)
    double damping = 100.0;        ///< force_pi: N s/m; hybrid: 1/s (through Lambda); parallel: -
    double integral_limit = 50.0;  ///< force_pi, hybrid: N; parallel: m
  };
  /// A PD: stiffness and damping (force_pi: N/m, N s/m; hybrid, parallel: 1/s^2, 1/s).
  struct Pd {
    double stiffness = 0.0;
    double damping = 0.0;
  };
  /// One direction of the admittance M xdd + D xd + K x = force: kg, N s/m, N/m.
  struct Admittance {
    double mass = 1.0;
    double damping = 0.0;
    double stiffness = 0.0;
  };

  /// controller.force_gains and controller.motion of force_pi (Volpe and Khosla 1993)
  ForceGains force_pi{0.0, 10.0, 100.0, 50.0};
  Pd force_pi_motion{1000.0, 60.0};

  /// controller.adaptation of impedance_force_tracking: the reference offset delta along -n
  /// moves at rate (f_dm - f_n), m/(N s), clamped to |delta| <= max_offset, m
  double adaptation_rate = 0.03;
  double adaptation_max_offset = 0.05;

  /// controller.admittance of admittance: the normal and tangent directions, the largest
  /// offset of the admittance's reference from r_d per direction (m, anti-windup)
  Admittance admittance_normal{1.0, 300.0, 0.0};
  Admittance admittance_tangent{1.0, 63.0, 1000.0};
  double admittance_max_offset = 0.05;
  /// controller.inner_loop of admittance: the -3 dB bandwidth of the position loop, Hz, and
  /// its damping ratio
  double inner_bandwidth = 20.0;
  double inner_damping_ratio = 1.0;

  /// controller.force_gains and controller.position of hybrid (Raibert and Craig 1981, Khatib)
  ForceGains hybrid{0.0, 20.0, 100.0, 50.0};
  Pd hybrid_position{400.0, 40.0};

  /// controller.force_gains and controller.position of parallel (Chiaverini and Sciavicco 1993)
  ForceGains parallel{1e-3, 1e-2, 0.0, 0.05};
  Pd parallel_position{400.0, 40.0};
};

/// Where the controller takes the contact normal n from (paper Remark 2).
enum class NormalSource {
  kGeometry,       ///< the known surface, at the end effector's closest point
  kMeasuredForce,  ///< the direction of the measured force; the last estimate (at first the
                   ///< geometric normal) is kept while |f| < normal_min_force
};

/// controller.type: every control law of the scenario schema.
enum class ControllerType {
  kImpedance,            ///< eq. 7 with fixed d_m, k_m
  kFuzzyUnidirectional,  ///< Rule Set 2, closed form eq. 20
  kFuzzyRuleSet1,        ///< Rule Set 1 (d_m and k_m)
  kFuzzyRuleBase,        ///< a rule base declared in the scenario file
  kForcePi,                ///< explicit force PI along n, motion PD on the tangents (classic)
  kImpedanceForceTracking, ///< eq. 7 with an adaptive reference along n (classic)
  kAdmittance,             ///< outer admittance, inner position loop of stated bandwidth (classic)
  kHybrid,                 ///< Raibert-Craig selection in Khatib's unified form (classic)
  kParallel,               ///< Chiaverini-Sciavicco parallel force/position (classic)
  kUnidirectional,         ///< ours: explicit normal force command (control/unidirectional.hpp)
  /// a kind registered from outside the library (control/registry.hpp); ControllerSpec::
  /// registered names it. Not a scenario name.
  kRegistered,
};

/// The scenario names of the built-in ControllerType values, in enum order (kRegistered has
/// none: its spec names its kind). The rows of control/registry.hpp use it.
inline constexpr auto kControllerTypeNames = std::to_array<std::string_view>({
    "impedance", "fuzzy_unidirectional", "fuzzy_rule_set_1", "fuzzy_rule_base",
    "force_pi",
    "impedance_force_tracking",
    "admittance",
    "hybrid",
    "parallel",
    "unidirectional",
});

/// Scenario name of a built-in controller type ("registered" for kRegistered).
constexpr std::string_view to_string(ControllerType t) noexcept {
  return t == ControllerType::kRegistered ? std::string_view("registered")
                                          : kControllerTypeNames[static_cast<std::size_t>(t)];
}

/// The built-in controller type of a scenario name; nullopt for any other name.
constexpr std::optional<ControllerType> controller_type_from_name(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kControllerTypeNames.size(); ++i) {
    if (kControllerTypeNames[i] == name) return static_cast<ControllerType>(i);
  }
  return std::nullopt;
}

/// True for the types whose d_m (and k_m) a fuzzy rule base chooses.
constexpr bool has_rule_base(ControllerType t) noexcept {
  return t == ControllerType::kFuzzyUnidirectional || t == ControllerType::kFuzzyRuleSet1 ||
         t == ControllerType::kFuzzyRuleBase;
}

/// True for the classic force controllers of control/classic.hpp (docs/controllers.md), whose
/// parameters live in ControllerSpec::classic and all have defaults.
constexpr bool is_classic(ControllerType t) noexcept {
  return t == ControllerType::kForcePi || t == ControllerType::kImpedanceForceTracking ||
         t == ControllerType::kAdmittance || t == ControllerType::kHybrid ||
         t == ControllerType::kParallel;
}
/// controller (type unidirectional): the parameters of our unidirectional force controller
/// (control/unidirectional.hpp, docs/controllers.md). Every key is optional; these defaults are
/// the configuration its claims are made for.
struct UnidirectionalSpec {
  double force_gain = 0.0;           ///< K_p, on f_dm - f_m, -; keep < 1 under latency
  double integral_rate = 20.0;       ///< K_i, 1/s: dI/dt = K_i (f_dm - f_m)
  double integral_limit = 100.0;     ///< I_max, N: |I| <= I_max
  double normal_damping = 1200.0;    ///< beta_out, 1/s: damping of motion off the surface, per
                                     ///< unit apparent mass (capped at 1.5 / control period)
  double approach_damping = 100.0;   ///< beta_in, 1/s: damping of motion into the surface
  double push_min = -100.0;          ///< u_min, N: the least push the command gives
  double push_max = 100.0;           ///< u_max, N: the most push the command gives, > u_min
  double floor_force = 5.0;          ///< f_floor, N: below it the push rises by K_floor per N
  double floor_gain = 2.0;           ///< K_floor, -: the force floor's gain
  double tangent_stiffness = 400.0;  ///< k_t, 1/s^2: the path's impedance per unit mass
  double tangent_damping = 40.0;     ///< d_t, 1/s (with k_t: 20 rad/s, critically damped)
};

/// controller: paper eq. 7 with fixed (impedance) or fuzzy-tuned (eq. 18-20) d_m, k_m.
struct ControllerSpec {
  ControllerType type = ControllerType::kImpedance;
  double inertia = 0.0;    ///< m_m, kg, > 0 (0 for unidirectional: per-unit-mass gains, no m_m)
  double damping = 0.0;    ///< d_m, N s/m (impedance)
  double stiffness = 0.0;  ///< k_m, N/m (impedance)
  FuzzySpec fuzzy;         ///< fuzzy_unidirectional, fuzzy_rule_set_1
  RuleBaseSpec rule_base;  ///< fuzzy_rule_base
  UnidirectionalSpec unidirectional;  ///< unidirectional (ours)
  NormalSource normal = NormalSource::kGeometry;
  double normal_min_force = 0.5;  ///< N, below this the measured-force normal is not updated
  /// Below this manipulability |det J| (m^2 for a planar arm) J^-1 is replaced by the damped
  /// inverse J^T (J J^T + mu^2 I)^-1 with mu^2 = (1 - (w / w_min)^2) singular_damping^2.
  double singular_threshold = 1e-3;
  double singular_damping = 0.02;  ///< mu_max, m
  /// controller.null_space (redundant arms: fewer task rows than joints): the joint torque
  /// tau_0 = C dq + G - stiffness (q - q_rest) - damping dq through the dynamically consistent
  /// projector N^T, q_rest = initial.q_rest.
  struct Gains {
    double stiffness = 0.0;
    double damping = 0.0;
  };
  Gains null_space{20.0, 5.0};  ///< N m/rad, N m s/rad
  /// controller.orientation (task: pose): the angular rows' target acceleration
  /// stiffness e_o + damping (omega_d - omega), e_o the rotation vector of R_d R^T.
  Gains orientation{400.0, 40.0};  ///< 1/s^2, 1/s (a unit-inertia impedance: 20 rad/s, critical)
  /// controller.payload_compensation: remove the nominal payload's weight (robot.payload) from
  /// the measured wrench before the law uses it, as a real robot's force control does.
  bool payload_compensation = false;
  /// force_pi, impedance_force_tracking, admittance, hybrid, parallel (impedance_force_tracking
  /// also reads inertia, damping and stiffness: eq. 7's m_m, d_m, k_m)
  ClassicSpec classic;
  /// A kind registered from outside the library (type kRegistered, control/registry.hpp): its
  /// name, and its parameters as its own type (what its row's reader stored, its builder reads).
  std::string registered;
  std::any params;
};

/// The scenario name of the spec's kind (the built-in type's, or the registered kind's).
inline std::string_view controller_name(const ControllerSpec& spec) noexcept {
  return spec.type == ControllerType::kRegistered ? std::string_view(spec.registered)
                                                  : to_string(spec.type);
}

}  // namespace fuzzyforce
