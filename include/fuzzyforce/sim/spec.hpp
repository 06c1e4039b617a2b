#pragma once
/// \file spec.hpp
/// The scenario: plain typed structs, every quantity in SI units, filled and validated once by
/// the loader (scenario/loader.hpp). Nothing downstream re-parses or re-validates; the paper's
/// numbers live in scenarios/*.yaml, not here (the defaults below are the documented defaults of
/// optional keys, see docs/scenario.md). Each layer owns the spec of what it builds (model/,
/// geometry/, contact/, trajectory/, control/ spec.hpp); the simulator's own sections and the
/// whole Scenario are here.

#include <string>
#include <vector>

#include "fuzzyforce/contact/spec.hpp"
#include "fuzzyforce/control/spec.hpp"
#include "fuzzyforce/geometry/spec.hpp"
#include "fuzzyforce/model/spec.hpp"
#include "fuzzyforce/trajectory/spec.hpp"

namespace fuzzyforce {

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
  std::vector<double> vector{0.0, 0.0};  ///< kFixed: unit direction, one value per task axis
  double angle = 0.0;  ///< kNormalAngle: degrees from the outward normal towards the tangent
};

/// sensor: what the controller measures (paper Remarks 2-3). All zero: ideal sensors.
/// The noise is white and Gaussian, drawn once per integration step from a generator seeded
/// with `seed`, so a run stays reproducible.
struct SensorSpec {
  double force_noise = 0.0;  ///< N, standard deviation per force component
  std::vector<double> force_bias{0.0, 0.0};  ///< N, constant offset, one value per component
  double force_cutoff = 0.0;                 ///< Hz, first-order low-pass (0: none)
  double force_delay = 0.0;                  ///< s, transport delay (rounded to steps)
  double position_noise = 0.0;               ///< rad, per measured joint position
  double velocity_noise = 0.0;               ///< rad/s, per measured joint velocity
  unsigned long long seed = 1;
  /// Realism II (docs/robustness.md). N/s per component: the bias grows by this every second.
  std::vector<double> force_bias_drift{0.0, 0.0};
  double force_range = 0.0;      ///< N, the measured force saturates at +-force_range (0: none)
  double velocity_delay = 0.0;   ///< s, transport delay of the measured joint velocities
  double velocity_cutoff = 0.0;  ///< Hz, first-order low-pass of the measured velocities (0: none)
  /// Encoder counts per revolution (0: exact positions): positions quantised to 2 pi / counts
  /// (rad; the same step in m for a prismatic joint), velocities then the difference of the
  /// quantised positions over one control period.
  unsigned long long encoder_counts = 0;
  /// True when the joint signals are sampled at the step boundary and held (an encoder, a
  /// velocity delay or a velocity filter); otherwise the controller reads the plant's state at
  /// each evaluation, with the noise of the last boundary added.
  bool joints_sampled() const noexcept {
    return encoder_counts > 0 || velocity_delay > 0.0 || velocity_cutoff > 0.0;
  }
  /// True when any imperfection is set.
  bool active() const noexcept {
    bool biased = false;
    for (double b : force_bias) biased = biased || b != 0.0;
    for (double b : force_bias_drift) biased = biased || b != 0.0;
    return force_noise > 0.0 || biased || force_cutoff > 0.0 || force_delay > 0.0 ||
           position_noise > 0.0 || velocity_noise > 0.0 || force_range > 0.0 ||
           joints_sampled();
  }
};

/// actuators: torque saturation, N m per joint (empty: unlimited).
struct ActuatorSpec {
  /// N m (N for a prismatic joint), one per joint; `torque_limits: urdf` fills it with the
  /// URDF's `effort` limits of the plant's chain (from_urdf is then set)
  std::vector<double> torque_limits;
  bool from_urdf = false;
};

/// initial: the start state.
struct InitialSpec {
  bool at_reference = true;  ///< at rest at x_d(0) by inverse kinematics
  bool elbow_positive = true;///< sign of q2 for the inverse kinematics
  std::vector<double> q;     ///< explicit start (when !at_reference), rad
  std::vector<double> dq;    ///< explicit start, rad/s (default zeros)
  /// where the inverse kinematics of `at_reference` starts, rad, one per joint (empty: zeros);
  /// an iterative solver (urdf arms) ends near it, a closed form (planar_2link) ignores it
  std::vector<double> q_rest;
  /// at: standoff: the distance (m, > 0) off the surface along its outward normal over the
  /// reference's start point, the posture found as for at: reference; 0: on the reference
  double standoff = 0.0;
};

/// phases (sim/supervisor.hpp, docs/scenario.md): the task supervisor's phases. Without the key
/// (enabled false) a run is exactly as without a supervisor.
struct PhasesSpec {
  bool enabled = false;
  struct Approach {
    double speed = 0.01;          ///< m/s along -n
    double detect_force = 1.0;    ///< N, measured normal force that counts as contact
    double timeout = 4.0;         ///< s, per approach; past it the run ends no_contact
    double slow_distance = 0.0;   ///< m, distance to the surface below which slow_speed holds (0: none)
    double slow_speed = 0.0;      ///< m/s, > 0 with slow_distance
  } approach;
  struct Ramp {
    double rate = 40.0;  ///< N/s, from the detected force to force.desired
  } ramp;
  struct OnLoss {
    double detect_below = 0.5;  ///< N
    double hold = 0.005;        ///< s below detect_below while tracking that is a loss
    bool reapproach = true;     ///< false: the law stays in charge (the loss is only counted)
  } on_loss;
  struct Retract {
    bool enabled = false;
    double at = 0.0;         ///< s
    double speed = 0.05;     ///< m/s along +n
    double distance = 0.02;  ///< m
  } retract;
};

/// safety: limits checked at every control instant; past any, the arm brakes to rest and holds
/// and the run ends safety_stop. 0: that limit is off.
struct SafetySpec {
  double max_force = 0.0;       ///< N, measured normal force
  double max_tool_speed = 0.0;  ///< m/s, |velocity of the tool point|
  double max_force_rate = 0.0;  ///< N/s, |d f_n / dt| of the measured normal force
  bool enabled() const noexcept {
    return max_force > 0.0 || max_tool_speed > 0.0 || max_force_rate > 0.0;
  }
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

/// plant.engine: which physics integrates the arm, the workpiece and the contact (docs/plants.md).
/// kMujoco: MuJoCo's (src/sim/mujoco_plant.hpp); the controller, sensors, zero-order hold,
/// disturbances, torque limits and the task supervisor stay this library's.
enum class PlantEngine { kFuzzyforce, kMujoco };

/// Scenario name of an engine ("fuzzyforce", "mujoco").
constexpr const char* to_string(PlantEngine e) noexcept {
  return e == PlantEngine::kMujoco ? "mujoco" : "fuzzyforce";
}

/// A whole validated scenario.
struct Scenario {
  std::string name;
  std::string source;  ///< file it came from (for messages)
  RobotSpec robot;  ///< the controller's nominal model (and the plant unless `plant` is given)
  /// plant: the true arm (paper Remark 3); the loader fills every field, taking robot's values
  /// for the keys plant does not set. plant_given is false when the scenario has no plant key
  /// or a plant section with no key but `engine` (the plant is then robot's arm).
  RobotSpec plant;
  bool plant_given = false;
  PlantEngine plant_engine = PlantEngine::kFuzzyforce;  ///< plant.engine
  SurfaceSpec surface;
  ContactSpec contact;
  TrajectorySpec trajectory;
  ForceSpec force;
  std::vector<DisturbanceSpec> disturbances;
  ControllerSpec controller;
  SensorSpec sensor;
  ActuatorSpec actuators;
  InitialSpec initial;
  PhasesSpec phases;
  SafetySpec safety;
  SimulationSpec simulation;
  OutputSpec output;
  MetricsSpec metrics;
};

}  // namespace fuzzyforce
