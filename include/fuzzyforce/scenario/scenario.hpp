#pragma once
/// \file scenario.hpp
/// The scenario: plain typed structs, every quantity in SI units, filled and validated once by
/// the loader (scenario/loader.hpp). Nothing downstream re-parses or re-validates; the paper's
/// numbers live in scenarios/*.yaml, not here (the defaults below are the documented defaults of
/// optional keys, see docs/scenario.md).

#include <array>
#include <string>
#include <vector>

#include "fuzzyforce/fuzzy/rule_base.hpp"
#include "fuzzyforce/fuzzy/signals.hpp"
#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce {

/// robot: the arm. Only planar_2link exists so far; the lists have one entry per link.
struct RobotSpec {
  std::string type = "planar_2link";
  std::vector<double> link_lengths;  ///< m, > 0
  std::vector<double> masses;        ///< kg, > 0
  std::vector<double> com;           ///< distance of each link's centre of mass from its joint, m, >= 0
  std::vector<double> inertias;      ///< inertia of each link about its centre of mass, kg m^2, >= 0
  std::array<double, 2> gravity{0.0, -9.81};  ///< m/s^2, default: vertical plane
};

/// surface: the workpiece contour.
struct SurfaceSpec {
  std::string type = "circle";  ///< circle | line | ellipse
  std::array<double, 2> center{0.0, 0.0};     ///< circle, ellipse
  double radius = 0.0;                        ///< circle, m
  std::array<double, 2> semi_axes{0.0, 0.0};  ///< ellipse, m
  double angle = 0.0;                         ///< ellipse, rad
  std::array<double, 2> point{0.0, 0.0};      ///< line
  std::array<double, 2> normal{0.0, 1.0};     ///< line: outward normal for solid: inside
  Solid solid = Solid::kInside;
};

enum class ContactModelType { kKelvinVoigt, kHuntCrossley, kRigidBilateral, kRigidUnilateral };

/// contact: how the environment produces the force (the paper does not say; docs/contact.md).
struct ContactSpec {
  ContactModelType model = ContactModelType::kKelvinVoigt;
  double stiffness = 0.0;    ///< k_e: N/m (kelvin_voigt), N/m^p (hunt_crossley)
  double damping = 0.0;      ///< c_e: N s/m (kelvin_voigt); c_hc: s/m (hunt_crossley)
  double exponent = 1.5;     ///< p (hunt_crossley)
  double restitution = 0.0;  ///< e in [0, 1] (rigid_unilateral)
  /// Baumgarte stabilisation of the rigid constraint: d_ddot + 2 w d_dot + w^2 d = 0, w in rad/s
  double baumgarte_frequency = 50.0;
};

enum class TrajectoryType { kCircle, kLine, kHold };

/// trajectory: the planned end-effector path r_d(t) (paper eq. 21-22 for the circle).
struct TrajectorySpec {
  TrajectoryType type = TrajectoryType::kCircle;
  std::array<double, 2> center{0.0, 0.0};  ///< circle: x_d = c_x - R sin(w t + phase), y_d = c_y + R cos(w t + phase)
  double radius = 0.0;                      ///< circle, m
  double angular_velocity = 0.0;            ///< circle, rad/s
  double phase = 0.0;                       ///< circle, rad
  std::array<double, 2> start{0.0, 0.0};    ///< line: x_d = start + velocity t
  std::array<double, 2> velocity{0.0, 0.0}; ///< line, m/s
  std::array<double, 2> point{0.0, 0.0};    ///< hold
};

/// force: the unidirectional force targets, N (paper eq. 10, Section 4).
struct ForceSpec {
  double desired = 0.0;  ///< f_dm
  double max = 0.0;      ///< f_max > f_min
  double min = 0.0;      ///< f_min >= 0
};

/// kNormalAngle: at `angle` degrees from the outward normal, turning towards the tangent
/// (0: outward normal, 90: tangent, 180: inward normal).
enum class DisturbanceDirection { kOutwardNormal, kInwardNormal, kTangent, kFixed, kNormalAngle };

/// disturbances[i]: a rectangular force pulse on the end effector, active for
/// start <= t < start + duration.
struct DisturbanceSpec {
  double start = 0.0;     ///< s
  double duration = 0.0;  ///< s, > 0
  double magnitude = 0.0; ///< N, >= 0
  DisturbanceDirection direction = DisturbanceDirection::kOutwardNormal;
  std::array<double, 2> vector{0.0, 0.0};  ///< kFixed: direction [fx, fy] (normalised at load)
  double angle = 0.0;  ///< kNormalAngle: degrees from the outward normal towards the tangent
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

/// Where the controller takes the contact normal n from (paper Remark 2).
enum class NormalSource {
  kGeometry,       ///< the known surface, at the end effector's closest point
  kMeasuredForce,  ///< the direction of the measured force; the last estimate (at first the
                   ///< geometric normal) is kept while |f| < normal_min_force
};

/// controller: paper eq. 7 with fixed (impedance) or fuzzy-tuned (eq. 18-20) d_m, k_m.
struct ControllerSpec {
  /// impedance | fuzzy_unidirectional | fuzzy_rule_set_1 | fuzzy_rule_base
  std::string type = "impedance";
  double inertia = 0.0;    ///< m_m, kg, > 0
  double damping = 0.0;    ///< d_m, N s/m (impedance)
  double stiffness = 0.0;  ///< k_m, N/m (impedance)
  FuzzySpec fuzzy;         ///< fuzzy_unidirectional, fuzzy_rule_set_1
  RuleBaseSpec rule_base;  ///< fuzzy_rule_base
  NormalSource normal = NormalSource::kGeometry;
  double normal_min_force = 0.5;  ///< N, below this the measured-force normal is not updated
  /// Below this manipulability |det J| (m^2 for a planar arm) J^-1 is replaced by the damped
  /// inverse J^T (J J^T + mu^2 I)^-1 with mu^2 = (1 - (w / w_min)^2) singular_damping^2.
  double singular_threshold = 1e-3;
  double singular_damping = 0.02;  ///< mu_max, m
};

/// sensor: what the controller measures (paper Remarks 2-3). All zero: ideal sensors.
/// The noise is white and Gaussian, drawn once per integration step from a generator seeded
/// with `seed`, so a run stays reproducible.
struct SensorSpec {
  double force_noise = 0.0;                    ///< N, standard deviation per force component
  std::array<double, 2> force_bias{0.0, 0.0};  ///< N, constant offset of the measured force
  double force_cutoff = 0.0;                   ///< Hz, first-order low-pass (0: none)
  double force_delay = 0.0;                    ///< s, transport delay (rounded to steps)
  double position_noise = 0.0;                 ///< rad, per measured joint position
  double velocity_noise = 0.0;                 ///< rad/s, per measured joint velocity
  unsigned long long seed = 1;
  /// True when any imperfection is set.
  bool active() const noexcept {
    return force_noise > 0.0 || force_bias[0] != 0.0 || force_bias[1] != 0.0 ||
           force_cutoff > 0.0 || force_delay > 0.0 || position_noise > 0.0 ||
           velocity_noise > 0.0;
  }
};

/// actuators: torque saturation, N m per joint (empty: unlimited).
struct ActuatorSpec {
  std::vector<double> torque_limits;
};

/// initial: the start state.
struct InitialSpec {
  bool at_reference = true;  ///< at rest at x_d(0) by inverse kinematics
  bool elbow_positive = true;///< sign of q2 for the inverse kinematics
  std::vector<double> q;     ///< explicit start (when !at_reference), rad
  std::vector<double> dq;    ///< explicit start, rad/s (default zeros)
};

enum class IntegratorType { kRk4, kSemiImplicitEuler };

/// simulation: fixed-step integration.
struct SimulationSpec {
  double duration = 0.0;  ///< s, > 0
  double dt = 0.0;        ///< s, > 0
  IntegratorType integrator = IntegratorType::kRk4;
  /// 0: continuous control (evaluated at every integrator stage); > 0: sampled with zero-order
  /// hold, a multiple of dt.
  double control_period = 0.0;
  /// Fault detection: the run stops with a message past these bounds.
  double max_penetration = 0.05;        ///< m
  double max_kinetic_energy = 1.0e3;    ///< J
};

struct OutputSpec {
  double sample_period = 1.0e-3;  ///< s, >= dt; rows of timeseries.csv
};

struct MetricsSpec {
  double from = 0.0;  ///< s; metrics over t >= from
};

/// A whole validated scenario.
struct Scenario {
  std::string name;
  std::string source;  ///< file it came from (for messages)
  RobotSpec robot;  ///< the controller's nominal model (and the plant unless `plant` is given)
  /// plant: the true arm (paper Remark 3); the loader fills every field, taking robot's values
  /// for the keys plant does not set. plant_given is false when the scenario has no plant key.
  RobotSpec plant;
  bool plant_given = false;
  SurfaceSpec surface;
  ContactSpec contact;
  TrajectorySpec trajectory;
  ForceSpec force;
  std::vector<DisturbanceSpec> disturbances;
  ControllerSpec controller;
  SensorSpec sensor;
  ActuatorSpec actuators;
  InitialSpec initial;
  SimulationSpec simulation;
  OutputSpec output;
  MetricsSpec metrics;
};

}  // namespace fuzzyforce
