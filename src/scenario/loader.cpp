// the scenario schema: every section read, range-checked and cross-checked once
#include "fuzzyforce/scenario/loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "fuzzyforce/contact/registry.hpp"
#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/geometry/registry.hpp"
#include "fuzzyforce/scenario/detail/phases.hpp"
#include "fuzzyforce/scenario/detail/robot.hpp"
#include "fuzzyforce/scenario/detail/trajectory.hpp"
#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/schema/tree.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;
using schema::between;
using schema::Field;
using schema::KeySet;
using schema::non_negative;
using schema::positive;
using schema::Range;
using detail::read_plant;
using detail::read_robot;
using detail::read_trajectory;
using schema::read_variant;
using schema::Reader;
using schema::resolve_path;
using schema::show;

constexpr double kMultipleTolerance = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_multiple(double value, double step) {
  const double k = std::round(value / step);
  return k >= 1.0 && std::abs(value - k * step) <= kMultipleTolerance * value;
}

// dimension of the task space the points, directions and forces of the scenario live in
constexpr std::size_t kTaskDim = detail::kPlanarTaskDim;

// `plant`: the arm whose actuators these are (its URDF's effort limits for torque_limits: urdf)
ActuatorSpec read_actuators(const Reader& r, const Field& f, std::size_t joints,
                            const RobotSpec& plant) {
  r.require_map(f, "a map with torque_limits");
  r.check_keys(f, {"torque_limits"});
  ActuatorSpec spec;
  const Field limits = r.child(f, "torque_limits");
  if (limits.node && limits.node->kind == schema::TreeNode::Kind::kScalar) {
    detail::read_torque_limits(r, limits, detail::urdf_joints(plant), plant.file, spec);
  } else if (limits.node) {
    spec.torque_limits = r.numbers(limits, joints, positive("N m"));
  }
  return spec;
}

Solid read_solid(const Reader& r, const Field& map) {
  return r.choice(r.child(map, "solid"), {"inside", "outside"}) == 0 ? Solid::kInside
                                                                     : Solid::kOutside;
}

// ---- surface ------------------------------------------------------------------------------------

SurfaceSpec read_surface(const Reader& r, const Field& f) {
  // one key set per surface kind (geometry/registry.hpp), in the registry's order
  const std::deque<SurfaceKind>& kinds = surface_kinds();
  std::vector<KeySet> sets;  // views of the rows' texts (which live as long as the process)
  for (const SurfaceKind& k : kinds) {
    std::vector<std::string_view> keys{"type"};
    keys.insert(keys.end(), k.keys.begin(), k.keys.end());
    sets.push_back({k.name, std::move(keys)});
  }
  r.require_map(f, fmt::format("a map with type ({}) and its keys", surface_kind_list()));
  SurfaceSpec spec;
  const SurfaceKind& kind = *find_surface_kind(sets[read_variant(r, f, "type", sets)].name);
  spec.type = kind.name;
  kind.read(r, f, spec);
  spec.solid = read_solid(r, f);
  if (!spec.file.empty()) {
    // the file is read now: a CSV that does not parse or a mesh that is not watertight is this
    // key's error, "FILE:LINE: surface.file: PATH[:LINE]: expected ..., found ..."
    try {
      make_surface(spec);
    } catch (const SpecError& e) {
      if (e.subject() == "surface.file") r.fail(r.child(f, "file"), e.message());
      r.fail(f, e.what());
    } catch (const std::invalid_argument& e) {
      r.fail(f, e.what());
    }
  }
  return spec;
}

ContactSpec read_contact(const Reader& r, const Field& f) {
  // one key set per contact kind (contact/registry.hpp), in the registry's order
  const std::deque<ContactKind>& kinds = contact_kinds();
  std::vector<KeySet> sets;  // views of the rows' texts (which live as long as the process)
  for (const ContactKind& k : kinds) {
    std::vector<std::string_view> keys{"model"};
    keys.insert(keys.end(), k.keys.begin(), k.keys.end());
    keys.push_back("friction");
    sets.push_back({k.name, std::move(keys)});
  }
  r.require_map(f, "a map with model and its parameters");
  ContactSpec spec;
  const Field friction = r.child(f, "friction");
  if (friction.node) {
    r.require_map(friction, "a map with coefficient, model (regularized or stick_slip) and "
                            "velocity_threshold");
    r.check_keys(friction, {"coefficient", "model", "velocity_threshold"});
    spec.friction.coefficient = r.number(r.child(friction, "coefficient"), non_negative(""));
    const Field model = r.child(friction, "model");
    if (model.node) {
      spec.friction.model = r.choice(model, {"regularized", "stick_slip"}) == 0
                                ? FrictionModel::kRegularized
                                : FrictionModel::kStickSlip;
    }
    spec.friction.velocity_threshold = r.number_or(r.child(friction, "velocity_threshold"),
                                                   positive("m/s"), spec.friction.velocity_threshold);
  }
  const ContactKind& kind = *find_contact_kind(sets[read_variant(r, f, "model", sets)].name);
  spec.model = kind.type;
  if (kind.type == ContactModelType::kRegistered) spec.registered = kind.name;
  kind.read(r, f, spec);
  return spec;
}

// the dimension of the space a surface lives in (its row's: the planar curves 2, the rest 3)
std::size_t surface_space(const SurfaceSpec& s) {
  return static_cast<std::size_t>(find_surface_kind(s.type)->space);
}

ForceSpec read_force(const Reader& r, const Field& f) {
  r.require_map(f, "a map with desired, max and min");
  r.check_keys(f, {"desired", "max", "min"});
  ForceSpec spec;
  spec.min = r.number(r.child(f, "min"), non_negative("N"));
  spec.max = r.number(r.child(f, "max"), between(spec.min, true, kInf, false, "N",
                                                 fmt::format("> force.min = {}", show(spec.min))));
  spec.desired = r.number(
      r.child(f, "desired"),
      between(spec.min, true, spec.max, true, "N",
              fmt::format("in (force.min, force.max) = ({}, {})", show(spec.min), show(spec.max))));
  return spec;
}

std::vector<DisturbanceSpec> read_disturbances(const Reader& r, const Field& f) {
  constexpr std::string_view kItem = "a map with start, duration, magnitude and direction";
  std::vector<DisturbanceSpec> out;
  for (const Field& item : r.items(f,
                                   "a list of disturbances (maps with start, duration, "
                                   "magnitude, direction)")) {
    r.require_map(item, kItem);
    r.check_keys(item, {"start", "duration", "magnitude", "direction", "angle"});
    DisturbanceSpec spec;
    spec.start = r.number(r.child(item, "start"), non_negative("s"));
    spec.duration = r.number(r.child(item, "duration"), positive("s"));
    spec.magnitude = r.number(r.child(item, "magnitude"), non_negative("N"));
    const Field direction = r.child(item, "direction");
    if (direction.node && direction.node->kind == schema::TreeNode::Kind::kList) {
      std::vector<double> v = r.nonzero_vector(direction, kTaskDim, "");
      // hypot folded over the components: no overflow for large finite values
      double norm = 0.0;
      for (double c : v) norm = std::hypot(norm, c);
      if (!std::isfinite(norm) || norm == 0.0) {
        r.expected(direction, "a nonzero vector [fx, fy] of moderate size");
      }
      spec.direction = DisturbanceDirection::kFixed;
      for (double& c : v) c /= norm;
      spec.vector = std::move(v);
    } else {
      static const DisturbanceDirection kDirections[] = {
          DisturbanceDirection::kOutwardNormal, DisturbanceDirection::kInwardNormal,
          DisturbanceDirection::kTangent, DisturbanceDirection::kNormalAngle};
      spec.direction = kDirections[r.choice(
          direction, {"outward_normal", "inward_normal", "tangent", "normal_angle"},
          " or a vector [fx, fy]")];
    }
    // degrees from the outward normal towards the tangent; only for normal_angle, so that
    // setting an angle alone (e.g. by --set) cannot be silently ignored
    const Field angle = r.child(item, "angle");
    if (spec.direction == DisturbanceDirection::kNormalAngle) {
      spec.angle = r.number(angle, schema::any_number("degrees"));
    } else if (angle.node) {
      r.expected(angle,
                 fmt::format("angle only with direction normal_angle (set {}=normal_angle too)",
                             direction.path),
                 spec.direction == DisturbanceDirection::kFixed
                     ? std::string("it with a vector direction")
                     : fmt::format("it with direction {}", direction.node->text));
    }
    out.push_back(spec);
  }
  return out;
}

ControllerSpec read_controller(const Reader& r, const Field& f) {
  // one key set per registered controller kind (control/registry.hpp), in the registry's order:
  // `type`, inertia when the kind reads it, the kind's own keys, then the keys of every kind
  // (the normal source, singularity handling, the null space of a redundant arm, the
  // orientation of a pose task, payload compensation)
  const std::deque<ControllerKind>& kinds = controller_kinds();
  std::vector<KeySet> sets;  // views of the rows' texts (which live as long as the process)
  for (const ControllerKind& k : kinds) {
    std::vector<std::string_view> keys{"type"};
    if (k.inertia) keys.push_back("inertia");
    keys.insert(keys.end(), k.keys.begin(), k.keys.end());
    for (std::string_view c : {"normal", "normal_min_force", "singular_threshold",
                               "singular_damping", "null_space", "orientation",
                               "payload_compensation"}) {
      keys.push_back(c);
    }
    sets.push_back({k.name, std::move(keys)});
  }
  r.require_map(f, fmt::format("a map with type ({}) and its parameters", controller_kind_list()));
  const std::string_view chosen = sets[read_variant(r, f, "type", sets)].name;
  const ControllerKind& kind = *find_controller_kind(chosen);
  ControllerSpec spec;
  spec.type = kind.type;
  if (kind.type == ControllerType::kRegistered) spec.registered = kind.name;
  if (kind.inertia) spec.inertia = r.number(r.child(f, "inertia"), positive("kg"));
  if (kind.read) kind.read(r, f, spec);
  const Field normal = r.child(f, "normal");
  if (normal.node) {
    spec.normal = r.choice(normal, {"geometry", "measured_force"}) == 0
                      ? NormalSource::kGeometry
                      : NormalSource::kMeasuredForce;
  }
  spec.normal_min_force =
      r.number_or(r.child(f, "normal_min_force"), positive("N"), spec.normal_min_force);
  spec.singular_threshold =
      r.number_or(r.child(f, "singular_threshold"), non_negative("m^2"), spec.singular_threshold);
  spec.singular_damping =
      r.number_or(r.child(f, "singular_damping"), non_negative("m"), spec.singular_damping);
  const auto gains = [&](std::string_view key, const char* k_unit, const char* d_unit,
                         ControllerSpec::Gains& g) {
    const Field gf = r.child(f, key);
    if (!gf.node) return;
    r.require_map(gf, "a map with stiffness and damping");
    r.check_keys(gf, {"stiffness", "damping"});
    g.stiffness = r.number_or(r.child(gf, "stiffness"), non_negative(k_unit), g.stiffness);
    g.damping = r.number_or(r.child(gf, "damping"), non_negative(d_unit), g.damping);
  };
  gains("null_space", "N m/rad", "N m s/rad", spec.null_space);
  gains("orientation", "1/s^2", "1/s", spec.orientation);
  const Field payload = r.child(f, "payload_compensation");
  if (payload.node) spec.payload_compensation = r.choice(payload, {"false", "true"}) == 1;
  return spec;
}

// initial.standoff: required with at: standoff (m, > 0), refused otherwise
void read_standoff(const Reader& r, const Field& f, bool at_standoff, InitialSpec& spec) {
  const Field d = r.child(f, "standoff");
  if (at_standoff) {
    spec.standoff = r.number(d, positive("m"));
  } else if (d.node) {
    r.expected(d, "standoff only with at: standoff (set initial.at=standoff too)",
               "standoff with at: reference");
  }
}

InitialSpec read_initial(const Reader& r, const Field& f, std::size_t dof) {
  r.require_map(f, "a map with at, standoff, elbow, velocity, q_rest (or q, dq)");
  r.check_keys(f, {"at", "standoff", "elbow", "velocity", "q_rest", "q", "dq"});
  InitialSpec spec;
  const Field q = r.child(f, "q");
  const Field dq = r.child(f, "dq");
  if (q.node) {
    for (std::string_view key : {"at", "standoff", "elbow", "velocity", "q_rest"}) {
      const Field other = r.child(f, key);
      if (other.node) {
        r.expected(other,
                   "either at: reference (with elbow, velocity) or an explicit q (with dq)",
                   fmt::format("{} together with q", key));
      }
    }
    spec.at_reference = false;
    spec.q = r.numbers(q, dof, schema::any_number("rad"));
    spec.dq =
        dq.node ? r.numbers(dq, dof, schema::any_number("rad/s")) : std::vector<double>(dof, 0.0);
    return spec;
  }
  if (dq.node) r.expected(dq, "dq only together with an explicit q", "dq without q");
  const Field at = r.child(f, "at");
  read_standoff(r, f, at.node && r.choice(at, {"reference", "standoff"}) == 1, spec);
  const Field elbow = r.child(f, "elbow");
  if (elbow.node) spec.elbow_positive = r.choice(elbow, {"positive", "negative"}) == 0;
  const Field velocity = r.child(f, "velocity");
  if (velocity.node) r.choice(velocity, {"zero"});
  const Field q_rest = r.child(f, "q_rest");
  if (q_rest.node) spec.q_rest = r.numbers(q_rest, dof, schema::any_number("rad"));
  return spec;
}

// a time that is held as whole steps (a control period, a delay line): 0 or a multiple of dt
double read_steps(const Reader& r, const Field& field, double dt, double fallback) {
  const double v = r.number_or(field, non_negative("s"), fallback);
  if (v > 0.0 && !is_multiple(v, dt)) {
    r.expected(field,
               fmt::format("0 or a positive integer multiple of simulation.dt = {} (s)", show(dt)));
  }
  return v;
}

// a first-order low-pass discretised with dt: 0 (off) or below the Nyquist frequency
double read_cutoff(const Reader& r, const Field& field, double dt, double fallback) {
  const double nyquist = 1.0 / (2.0 * dt);
  return r.number_or(field,
                     between(0.0, false, nyquist, true, "Hz",
                             fmt::format("in [0, 1/(2 simulation.dt)) = [0, {})", show(nyquist))),
                     fallback);
}

SimulationSpec read_simulation(const Reader& r, const Field& f) {
  r.require_map(f,
                "a map with duration, dt and optionally integrator, control_period, "
                "max_penetration, max_kinetic_energy");
  r.check_keys(f, {"duration", "dt", "integrator", "control_period", "max_penetration",
                   "max_kinetic_energy"});
  SimulationSpec spec;
  spec.duration = r.number(r.child(f, "duration"), positive("s"));
  spec.dt =
      r.number(r.child(f, "dt"),
               between(0.0, true, spec.duration, false, "s",
                       fmt::format("> 0 and <= simulation.duration = {}", show(spec.duration))));
  const Field integrator = r.child(f, "integrator");
  if (integrator.node) {
    spec.integrator = r.choice(integrator, {"rk4", "semi_implicit_euler"}) == 0
                          ? IntegratorType::kRk4
                          : IntegratorType::kSemiImplicitEuler;
  }
  spec.control_period = read_steps(r, r.child(f, "control_period"), spec.dt, spec.control_period);
  spec.max_penetration =
      r.number_or(r.child(f, "max_penetration"), positive("m"), spec.max_penetration);
  spec.max_kinetic_energy =
      r.number_or(r.child(f, "max_kinetic_energy"), positive("J"), spec.max_kinetic_energy);
  return spec;
}

// sensor: the controller's measurements (paper Remarks 2-3); needs simulation.dt
SensorSpec read_sensor(const Reader& r, const Field& f, const SimulationSpec& sim) {
  r.require_map(f,
                "a map with any of force_noise, force_bias, force_cutoff, force_delay, "
                "position_noise, velocity_noise, seed, force_bias_drift, force_range, "
                "velocity_delay, velocity_cutoff, encoder_counts");
  r.check_keys(f, {"force_noise", "force_bias", "force_cutoff", "force_delay", "position_noise",
                   "velocity_noise", "seed", "force_bias_drift", "force_range", "velocity_delay",
                   "velocity_cutoff", "encoder_counts"});
  SensorSpec spec;
  spec.force_noise = r.number_or(r.child(f, "force_noise"), non_negative("N"), spec.force_noise);
  const Field bias = r.child(f, "force_bias");
  if (bias.node) spec.force_bias = r.numbers(bias, kTaskDim, schema::any_number("N"));
  spec.force_cutoff = read_cutoff(r, r.child(f, "force_cutoff"), sim.dt, spec.force_cutoff);
  // the delay line holds whole steps
  spec.force_delay = read_steps(r, r.child(f, "force_delay"), sim.dt, spec.force_delay);
  spec.position_noise =
      r.number_or(r.child(f, "position_noise"), non_negative("rad"), spec.position_noise);
  spec.velocity_noise =
      r.number_or(r.child(f, "velocity_noise"), non_negative("rad/s"), spec.velocity_noise);
  const Field seed = r.child(f, "seed");
  if (seed.node) spec.seed = r.unsigned_integer(seed, "an integer in [0, 2^64)");
  // realism II
  const Field drift = r.child(f, "force_bias_drift");
  if (drift.node) spec.force_bias_drift = r.numbers(drift, kTaskDim, schema::any_number("N/s"));
  spec.force_range = r.number_or(r.child(f, "force_range"), positive("N"), spec.force_range);
  spec.velocity_delay = read_steps(r, r.child(f, "velocity_delay"), sim.dt, spec.velocity_delay);
  spec.velocity_cutoff =
      read_cutoff(r, r.child(f, "velocity_cutoff"), sim.dt, spec.velocity_cutoff);
  const Field counts = r.child(f, "encoder_counts");
  if (counts.node) {
    spec.encoder_counts = r.unsigned_integer(counts, "a whole number of counts per revolution >= 4");
    if (spec.encoder_counts < 4) {
      r.expected(counts, "a whole number of counts per revolution >= 4");
    }
  }
  return spec;
}

OutputSpec read_output(const Reader& r, const Field& f, const SimulationSpec& sim) {
  OutputSpec spec;
  Field period = r.child(f, "sample_period");
  if (f.node) {
    r.require_map(f, "a map with sample_period");
    r.check_keys(f, {"sample_period"});
  }
  const std::string what =
      fmt::format("an integer multiple of simulation.dt = {} (s)", show(sim.dt));
  if (period.node) {
    spec.sample_period =
        r.number(period, between(sim.dt, false, kInf, false, "s",
                                 fmt::format(">= simulation.dt = {}", show(sim.dt))));
    if (!is_multiple(spec.sample_period, sim.dt)) r.expected(period, what);
  } else if (spec.sample_period < sim.dt || !is_multiple(spec.sample_period, sim.dt)) {
    r.expected(period, what + ", set explicitly",
               fmt::format("the default {} (key not given)", show(spec.sample_period)));
  }
  return spec;
}

MetricsSpec read_metrics(const Reader& r, const Field& f, const SimulationSpec& sim) {
  MetricsSpec spec;
  if (!f.node) return spec;
  r.require_map(f, "a map with from");
  r.check_keys(f, {"from"});
  Range window = between(0.0, false, sim.duration, true, "s",
                         fmt::format("in [0, simulation.duration) = [0, {})", show(sim.duration)));
  // a run shortened below the window (the duration from --set, from in the file) needs both keys
  window.above_hint = fmt::format(
      "the two keys go together: set both, e.g. simulation.duration={} and metrics.from=0",
      show(sim.duration));
  spec.from = r.number_or(r.child(f, "from"), window, spec.from);
  return spec;
}

Scenario build(const Reader& r, const schema::TreeNode& root_node) {
  const Field root{&root_node, "", root_node.where};
  r.check_keys(
      root, {"name", "robot", "plant", "surface", "contact", "trajectory", "force", "disturbances",
             "controller", "sensor", "actuators", "initial", "phases", "safety", "simulation",
             "output", "metrics"});
  Scenario s;
  s.source = r.source();
  s.name = r.text(r.child(root, "name"), "a scenario name (a non-empty string)");
  std::size_t dof = 0;  // the arm's joints: the length of every per-joint list
  s.robot = read_robot(r, r.child(root, "robot"), dof);
  const Field plant = r.child(root, "plant");
  // plant.engine alone (--set plant.engine=mujoco on a scenario without a plant) changes the
  // physics, not the arm: the plant is then robot's, as without the section
  const Field engine = plant.node ? r.child(plant, "engine") : Field{};
  if (engine.node) {
    s.plant_engine = r.choice(engine, {"fuzzyforce", "mujoco"}) == 1 ? PlantEngine::kMujoco
                                                                     : PlantEngine::kFuzzyforce;
  }
  const bool engine_only = plant.node && plant.node->kind == schema::TreeNode::Kind::kMap &&
                           engine.node && plant.node->entries.size() == 1;
  s.plant_given = plant.node != nullptr && !engine_only;
  s.plant = s.plant_given ? read_plant(r, plant, s.robot, dof) : s.robot;
  s.surface = read_surface(r, r.child(root, "surface"));
  s.contact = read_contact(r, r.child(root, "contact"));
  s.trajectory = read_trajectory(r, r.child(root, "trajectory"), surface_space(s.surface), s.robot);
  s.force = read_force(r, r.child(root, "force"));
  const Field disturbances = r.child(root, "disturbances");
  if (disturbances.node) s.disturbances = read_disturbances(r, disturbances);
  s.controller = read_controller(r, r.child(root, "controller"));
  const Field initial = r.child(root, "initial");
  if (initial.node) s.initial = read_initial(r, initial, dof);
  // a start or rest posture outside the plant's joint limits is refused before anything runs
  if (initial.node && s.plant.type == "urdf") {
    const std::vector<ChainJoint> joints = detail::urdf_joints(s.plant);
    detail::check_joint_ranges(r, r.child(initial, "q_rest"), s.initial.q_rest, joints, s.plant.file);
    detail::check_joint_ranges(r, r.child(initial, "q"), s.initial.q, joints, s.plant.file);
  }
  const Field actuators = r.child(root, "actuators");
  if (actuators.node) s.actuators = read_actuators(r, actuators, dof, s.plant);
  s.simulation = read_simulation(r, r.child(root, "simulation"));
  const Field sensor = r.child(root, "sensor");
  if (sensor.node) s.sensor = read_sensor(r, sensor, s.simulation);
  const Field phases = r.child(root, "phases");
  if (phases.node) s.phases = detail::read_phases(r, phases, s.simulation);
  const Field safety = r.child(root, "safety");
  if (safety.node) s.safety = detail::read_safety(r, safety);
  s.output = read_output(r, r.child(root, "output"), s.simulation);
  s.metrics = read_metrics(r, r.child(root, "metrics"), s.simulation);
  return s;
}

[[noreturn]] void internal_error(const std::string& source, std::string_view what) {
  schema::fail(source, {}, "", fmt::format("could not load the scenario (internal error: {})", what));
}

}  // namespace

Scenario load_scenario_from_string(const std::string& text, const std::string& source,
                                   const std::vector<Override>& overrides) {
  try {
    if (text.size() > schema::kMaxFileBytes) {
      schema::fail_expected(source, {}, "",
                            fmt::format("a scenario of at most {} bytes", schema::kMaxFileBytes),
                            fmt::format("{} bytes", text.size()));
    }
    schema::TreeNode root = schema::parse_document(text, source);
    for (const Override& o : overrides) schema::apply_override(root, o, source);
    return build(Reader(source), root);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    internal_error(source, e.what());
  } catch (...) {
    internal_error(source, "unknown exception");
  }
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  std::string text;
  try {
    text = schema::read_scenario_file(path);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    internal_error(path, e.what());
  }
  return load_scenario_from_string(text, path, overrides);
}

}  // namespace fuzzyforce
