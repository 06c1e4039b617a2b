// the scenario schema: every section read, range-checked and cross-checked once
#include "fuzzyforce/scenario/loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "fuzzyforce/scenario/detail/reader.hpp"
#include "fuzzyforce/scenario/detail/tree.hpp"

namespace fuzzyforce {

namespace {

using detail::Field;
using detail::KeySet;
using detail::non_negative;
using detail::positive;
using detail::Range;
using detail::Reader;
using detail::show;

constexpr double kMultipleTolerance = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

// the variants of a section, keyed by its selector (`type` or `model`)
std::size_t read_variant(const Reader& r, const Field& map, std::string_view selector,
                         const std::vector<KeySet>& sets) {
  std::vector<std::string_view> names;
  std::vector<std::string_view> all_keys;
  for (const KeySet& set : sets) {
    names.push_back(set.name);
    for (std::string_view key : set.keys) {
      if (std::find(all_keys.begin(), all_keys.end(), key) == all_keys.end()) {
        all_keys.push_back(key);
      }
    }
  }
  const Field chosen = r.child(map, selector);
  if (chosen.node == nullptr) {
    r.check_keys(map, all_keys);
    r.expected(chosen, "one of " + detail::join(names));
  }
  const std::size_t index = r.choice(chosen, names);
  r.check_keys(map, sets[index].keys, selector, sets[index].name, sets);
  return index;
}

Range between(double lo, bool lo_open, double hi, bool hi_open, std::string unit,
              std::string bounds) {
  Range out;
  out.lo = lo;
  out.lo_open = lo_open;
  out.hi = hi;
  out.hi_open = hi_open;
  out.unit = std::move(unit);
  out.bounds = std::move(bounds);
  return out;
}

bool is_multiple(double value, double step) {
  const double k = std::round(value / step);
  return k >= 1.0 && std::abs(value - k * step) <= kMultipleTolerance * value;
}

RobotSpec read_robot(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{
      {"planar_2link", {"type", "link_lengths", "masses", "com", "inertias", "gravity"}}};
  r.require_map(f, "a map with type, link_lengths, masses, com, inertias and optionally gravity");
  RobotSpec spec;
  read_variant(r, f, "type", kSets);
  spec.type = "planar_2link";
  constexpr std::size_t kLinks = 2;
  spec.link_lengths = r.numbers(r.child(f, "link_lengths"), kLinks, positive("m"));
  spec.masses = r.numbers(r.child(f, "masses"), kLinks, positive("kg"));
  const Field com = r.child(f, "com");
  spec.com = r.numbers(com, kLinks, non_negative("m"));
  const std::vector<Field> com_items = r.items(com, "a list");
  for (std::size_t i = 0; i < kLinks; ++i) {
    const double length = spec.link_lengths[i];
    r.number(com_items[i],
             between(0.0, false, length, false, "m",
                     fmt::format("in [0, robot.link_lengths[{}]] = [0, {}]", i, show(length))));
  }
  spec.inertias = r.numbers(r.child(f, "inertias"), kLinks, non_negative("kg m^2"));
  const Field gravity = r.child(f, "gravity");
  if (gravity.node) spec.gravity = r.vec2(gravity, detail::any_number("m/s^2"));
  return spec;
}

Solid read_solid(const Reader& r, const Field& map) {
  return r.choice(r.child(map, "solid"), {"inside", "outside"}) == 0 ? Solid::kInside
                                                                     : Solid::kOutside;
}

SurfaceSpec read_surface(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{
      {"circle", {"type", "center", "radius", "solid"}},
      {"line", {"type", "point", "normal", "solid"}},
      {"ellipse", {"type", "center", "semi_axes", "angle", "solid"}}};
  r.require_map(f, "a map with type (circle, line or ellipse) and its keys");
  SurfaceSpec spec;
  switch (read_variant(r, f, "type", kSets)) {
    case 0:
      spec.type = "circle";
      spec.center = r.vec2(r.child(f, "center"), detail::any_number("m"));
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      break;
    case 1:
      spec.type = "line";
      spec.point = r.vec2(r.child(f, "point"), detail::any_number("m"));
      spec.normal = r.nonzero_vec2(r.child(f, "normal"), "");
      break;
    default:
      spec.type = "ellipse";
      spec.center = r.vec2(r.child(f, "center"), detail::any_number("m"));
      spec.semi_axes = r.vec2(r.child(f, "semi_axes"), positive("m"));
      spec.angle = r.number(r.child(f, "angle"), detail::any_number("rad"));
      break;
  }
  spec.solid = read_solid(r, f);
  return spec;
}

ContactSpec read_contact(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{
      {"kelvin_voigt", {"model", "stiffness", "damping"}},
      {"hunt_crossley", {"model", "stiffness", "exponent", "damping"}},
      {"rigid_bilateral", {"model", "baumgarte_frequency"}},
      {"rigid_unilateral", {"model", "restitution", "baumgarte_frequency"}}};
  r.require_map(f, "a map with model and its parameters");
  ContactSpec spec;
  const Field baumgarte = r.child(f, "baumgarte_frequency");
  switch (read_variant(r, f, "model", kSets)) {
    case 0:
      spec.model = ContactModelType::kKelvinVoigt;
      spec.stiffness = r.number(r.child(f, "stiffness"), positive("N/m"));
      spec.damping = r.number_or(r.child(f, "damping"), non_negative("N s/m"), spec.damping);
      break;
    case 1:
      spec.model = ContactModelType::kHuntCrossley;
      spec.stiffness = r.number(r.child(f, "stiffness"), positive("N/m^p"));
      spec.exponent = r.number_or(r.child(f, "exponent"), between(1.0, false, kInf, false, "", ""),
                                  spec.exponent);
      spec.damping = r.number_or(r.child(f, "damping"), non_negative("s/m"), spec.damping);
      break;
    case 2:
      spec.model = ContactModelType::kRigidBilateral;
      spec.baumgarte_frequency =
          r.number_or(baumgarte, positive("rad/s"), spec.baumgarte_frequency);
      break;
    default:
      spec.model = ContactModelType::kRigidUnilateral;
      spec.restitution = r.number_or(r.child(f, "restitution"),
                                     between(0.0, false, 1.0, false, "", ""), spec.restitution);
      spec.baumgarte_frequency =
          r.number_or(baumgarte, positive("rad/s"), spec.baumgarte_frequency);
      break;
  }
  return spec;
}

TrajectorySpec read_trajectory(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{
      {"circle", {"type", "center", "radius", "angular_velocity", "phase"}},
      {"line", {"type", "start", "velocity"}},
      {"hold", {"type", "point"}}};
  r.require_map(f, "a map with type (circle, line or hold) and its keys");
  TrajectorySpec spec;
  switch (read_variant(r, f, "type", kSets)) {
    case 0:
      spec.type = TrajectoryType::kCircle;
      spec.center = r.vec2(r.child(f, "center"), detail::any_number("m"));
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      spec.angular_velocity = r.number(r.child(f, "angular_velocity"), detail::any_number("rad/s"));
      spec.phase = r.number_or(r.child(f, "phase"), detail::any_number("rad"), spec.phase);
      break;
    case 1:
      spec.type = TrajectoryType::kLine;
      spec.start = r.vec2(r.child(f, "start"), detail::any_number("m"));
      spec.velocity = r.vec2(r.child(f, "velocity"), detail::any_number("m/s"));
      break;
    default:
      spec.type = TrajectoryType::kHold;
      spec.point = r.vec2(r.child(f, "point"), detail::any_number("m"));
      break;
  }
  return spec;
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
    r.check_keys(item, {"start", "duration", "magnitude", "direction"});
    DisturbanceSpec spec;
    spec.start = r.number(r.child(item, "start"), non_negative("s"));
    spec.duration = r.number(r.child(item, "duration"), positive("s"));
    spec.magnitude = r.number(r.child(item, "magnitude"), non_negative("N"));
    const Field direction = r.child(item, "direction");
    if (direction.node && direction.node->kind == detail::TreeNode::Kind::kList) {
      const std::array<double, 2> v = r.nonzero_vec2(direction, "");
      const double norm = std::hypot(v[0], v[1]);
      if (!std::isfinite(norm) || norm == 0.0) {
        r.expected(direction, "a nonzero vector [fx, fy] of moderate size");
      }
      spec.direction = DisturbanceDirection::kFixed;
      spec.vector = {v[0] / norm, v[1] / norm};
    } else {
      static const DisturbanceDirection kDirections[] = {DisturbanceDirection::kOutwardNormal,
                                                         DisturbanceDirection::kInwardNormal,
                                                         DisturbanceDirection::kTangent};
      spec.direction = kDirections[r.choice(
          direction, {"outward_normal", "inward_normal", "tangent"}, " or a vector [fx, fy]")];
    }
    out.push_back(spec);
  }
  return out;
}

FuzzySpec read_fuzzy(const Reader& r, const Field& f, bool rule_set_1) {
  static const std::vector<std::string_view> kCommon{
      "d_small", "d_medium", "d_big", "lambda", "k_p", "k_n", "k_small", "k_medium", "k_big"};
  static const std::vector<std::string_view> kAll{"d_small", "d_medium", "d_big",     "lambda",
                                                  "k_p",     "k_n",      "k_small",   "k_medium",
                                                  "k_big",   "km_small", "km_medium", "km_big"};
  r.require_map(f, "a map of fuzzy parameters (d_small, d_medium, d_big, lambda, k_p, k_n, ...)");
  if (rule_set_1) {
    r.check_keys(f, kAll);
  } else {
    r.check_keys(f, kCommon, "controller type", "fuzzy_unidirectional",
                 {{"fuzzy_rule_set_1", kAll}});
  }
  FuzzySpec spec;
  const auto read = [&](std::string_view key, double& value, const char* unit) {
    value = r.number_or(r.child(f, key), positive(unit), value);
  };
  read("d_small", spec.d_small, "N s/m");
  read("d_medium", spec.d_medium, "N s/m");
  read("d_big", spec.d_big, "N s/m");
  read("lambda", spec.lambda, "1/s");
  read("k_p", spec.k_p, "");
  read("k_n", spec.k_n, "");
  read("k_small", spec.k_small, "");
  read("k_medium", spec.k_medium, "");
  read("k_big", spec.k_big, "");
  if (rule_set_1) {
    read("km_small", spec.km_small, "N/m");
    read("km_medium", spec.km_medium, "N/m");
    read("km_big", spec.km_big, "N/m");
  }
  return spec;
}

ControllerSpec read_controller(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{{"impedance", {"type", "inertia", "damping", "stiffness"}},
                                         {"fuzzy_unidirectional", {"type", "inertia", "fuzzy"}},
                                         {"fuzzy_rule_set_1", {"type", "inertia", "fuzzy"}}};
  r.require_map(f,
                "a map with type (impedance, fuzzy_unidirectional or fuzzy_rule_set_1) and "
                "its parameters");
  ControllerSpec spec;
  const std::size_t type = read_variant(r, f, "type", kSets);
  spec.type = std::string(kSets[type].name);
  spec.inertia = r.number(r.child(f, "inertia"), positive("kg"));
  if (type == 0) {
    spec.damping = r.number(r.child(f, "damping"), non_negative("N s/m"));
    spec.stiffness = r.number(r.child(f, "stiffness"), non_negative("N/m"));
  } else {
    const Field fuzzy = r.child(f, "fuzzy");
    if (fuzzy.node) spec.fuzzy = read_fuzzy(r, fuzzy, type == 2);
  }
  return spec;
}

InitialSpec read_initial(const Reader& r, const Field& f, std::size_t dof) {
  r.require_map(f, "a map with at, elbow, velocity (or q, dq)");
  r.check_keys(f, {"at", "elbow", "velocity", "q", "dq"});
  InitialSpec spec;
  const Field q = r.child(f, "q");
  const Field dq = r.child(f, "dq");
  if (q.node) {
    for (std::string_view key : {"at", "elbow", "velocity"}) {
      const Field other = r.child(f, key);
      if (other.node) {
        r.fail(other, fmt::format("expected either at: reference (with elbow, velocity) or an "
                                  "explicit q (with dq), found {} together with q",
                                  key));
      }
    }
    spec.at_reference = false;
    spec.q = r.numbers(q, dof, detail::any_number("rad"));
    spec.dq =
        dq.node ? r.numbers(dq, dof, detail::any_number("rad/s")) : std::vector<double>(dof, 0.0);
    return spec;
  }
  if (dq.node) r.fail(dq, "expected dq only together with an explicit q, found dq without q");
  const Field at = r.child(f, "at");
  if (at.node) r.choice(at, {"reference"});
  const Field elbow = r.child(f, "elbow");
  if (elbow.node) spec.elbow_positive = r.choice(elbow, {"positive", "negative"}) == 0;
  const Field velocity = r.child(f, "velocity");
  if (velocity.node) r.choice(velocity, {"zero"});
  return spec;
}

SimulationSpec read_simulation(const Reader& r, const Field& f) {
  r.require_map(f, "a map with duration, dt and optionally integrator, control_period");
  r.check_keys(f, {"duration", "dt", "integrator", "control_period"});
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
  const Field period = r.child(f, "control_period");
  spec.control_period = r.number_or(period, non_negative("s"), spec.control_period);
  if (spec.control_period > 0.0 && !is_multiple(spec.control_period, spec.dt)) {
    r.expected(period, fmt::format("0 or a positive integer multiple of simulation.dt = {} (s)",
                                   show(spec.dt)));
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
  spec.from =
      r.number_or(r.child(f, "from"),
                  between(0.0, false, sim.duration, true, "s",
                          fmt::format("in [0, simulation.duration) = [0, {})", show(sim.duration))),
                  spec.from);
  return spec;
}

Scenario build(const Reader& r, const detail::TreeNode& root_node) {
  const Field root{&root_node, "", root_node.where};
  r.check_keys(root, {"name", "robot", "surface", "contact", "trajectory", "force", "disturbances",
                      "controller", "initial", "simulation", "output", "metrics"});
  Scenario s;
  s.source = r.source();
  s.name = r.text(r.child(root, "name"), "a scenario name (a non-empty string)");
  s.robot = read_robot(r, r.child(root, "robot"));
  // no plant key in the schema yet: the true arm is the nominal one
  s.plant = s.robot;
  s.plant_given = false;
  s.surface = read_surface(r, r.child(root, "surface"));
  s.contact = read_contact(r, r.child(root, "contact"));
  s.trajectory = read_trajectory(r, r.child(root, "trajectory"));
  s.force = read_force(r, r.child(root, "force"));
  const Field disturbances = r.child(root, "disturbances");
  if (disturbances.node) s.disturbances = read_disturbances(r, disturbances);
  s.controller = read_controller(r, r.child(root, "controller"));
  const Field initial = r.child(root, "initial");
  if (initial.node) s.initial = read_initial(r, initial, s.robot.link_lengths.size());
  s.simulation = read_simulation(r, r.child(root, "simulation"));
  s.output = read_output(r, r.child(root, "output"), s.simulation);
  s.metrics = read_metrics(r, r.child(root, "metrics"), s.simulation);
  return s;
}

[[noreturn]] void internal_error(const std::string& source, std::string_view what) {
  throw ScenarioError(detail::format_error(
      source, {}, "", fmt::format("could not load the scenario (internal error: {})", what)));
}

}  // namespace

Scenario load_scenario_from_string(const std::string& text, const std::string& source,
                                   const std::vector<Override>& overrides) {
  try {
    if (text.size() > detail::kMaxFileBytes) {
      detail::fail(source, {}, "",
                   fmt::format("expected a scenario of at most {} bytes, found {} bytes",
                               detail::kMaxFileBytes, text.size()));
    }
    detail::TreeNode root = detail::parse_document(text, source);
    for (const Override& o : overrides) detail::apply_override(root, o, source);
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
    text = detail::read_scenario_file(path);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    internal_error(path, e.what());
  }
  return load_scenario_from_string(text, path, overrides);
}

}  // namespace fuzzyforce
