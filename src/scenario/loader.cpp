// the scenario schema: every section read, range-checked and cross-checked once
#include "fuzzyforce/scenario/loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/scenario/detail/reader.hpp"
#include "fuzzyforce/scenario/detail/classic.hpp"
#include "fuzzyforce/scenario/detail/rule_base.hpp"
#include "fuzzyforce/scenario/detail/tree.hpp"
#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;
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

constexpr std::size_t kLinks = 2;  // planar_2link
// dimension of the task space the points, directions and forces of the scenario live in
constexpr std::size_t kTaskDim = 2;

// the lists and gravity of an arm; `partial` (plant): every key optional, `spec` (a copy of robot)
// keeps what is not given
void read_arm(const Reader& r, const Field& f, bool partial, RobotSpec& spec) {
  const auto read_list = [&](std::string_view key, const Range& range, std::vector<double>& out) {
    const Field field = r.child(f, key);
    if (!partial || field.node) out = r.numbers(field, kLinks, range);
    return field;
  };
  const Field lengths = read_list("link_lengths", positive("m"), spec.link_lengths);
  read_list("masses", positive("kg"), spec.masses);
  const Field com = read_list("com", non_negative("m"), spec.com);
  // the lengths the centres of mass must fit in, named by the section that set them
  const std::string lengths_from = lengths.node ? f.path : std::string("robot");
  if (com.node) {
    const std::vector<Field> com_items = r.items(com, "a list");
    for (std::size_t i = 0; i < kLinks; ++i) {
      const double length = spec.link_lengths[i];
      r.number(com_items[i], between(0.0, false, length, false, "m",
                                     fmt::format("in [0, {}.link_lengths[{}]] = [0, {}]",
                                                 lengths_from, i, show(length))));
    }
  } else if (lengths.node) {
    // plant: new lengths, robot's centres of mass
    const std::vector<Field> length_items = r.items(lengths, "a list");
    for (std::size_t i = 0; i < kLinks; ++i) {
      if (spec.link_lengths[i] < spec.com[i]) {
        r.expected(length_items[i],
                   fmt::format("a number >= robot.com[{}] = {} (m), the centre of mass {} takes "
                               "from robot (or set {}.com too)",
                               i, show(spec.com[i]), f.path, f.path),
                   detail::describe(*length_items[i].node));
      }
    }
  }
  read_list("inertias", non_negative("kg m^2"), spec.inertias);
  const Field gravity = r.child(f, "gravity");
  if (gravity.node) spec.gravity = r.numbers(gravity, kTaskDim, detail::any_number("m/s^2"));
}

// ---- robot type urdf -----------------------------------------------------------------------------

const KeySet kPlanarKeys{"planar_2link",
                         {"type", "link_lengths", "masses", "com", "inertias", "gravity"}};
const KeySet kUrdfKeys{"urdf", {"type", "file", "base", "tip", "task", "tool", "payload", "gravity"}};
const std::vector<std::string_view> kUrdfPlantKeys{"file", "tool", "payload", "gravity"};
const std::vector<std::string_view> kTasks{"planar", "position", "pose"};
// largest URDF read (the shipped ones are below 30 kB; a URDF refers to its meshes by name)
constexpr std::uintmax_t kMaxUrdfBytes = std::uintmax_t{16} << 20;

bool has_key(const KeySet& set, std::string_view key) {
  return std::find(set.keys.begin(), set.keys.end(), key) != set.keys.end();
}

// a URDF path as written, resolved against the folder of the scenario file (`source`)
std::string resolve_urdf(const std::string& source, const std::string& file) {
  const fs::path p(file);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(source).parent_path() / p).lexically_normal().string();
}

// robot.file (or plant.file): the path, resolved, and a file that exists
std::string read_urdf_file(const Reader& r, const Field& f) {
  const std::string written =
      r.text(f, "a URDF file path (relative to the scenario file's folder)");
  const std::string path = resolve_urdf(r.source(), written);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    r.expected(f, "a URDF file", fmt::format("no such file '{}'", path));
  }
  if (status.type() == fs::file_type::directory) {
    r.expected(f, "a URDF file", fmt::format("a directory '{}'", path));
  }
  if (ec) r.expected(f, "a readable URDF file", fmt::format("'{}' ({})", path, ec.message()));
  // not a device or a pipe (which could be read forever), nor a file of unreasonable size
  if (status.type() != fs::file_type::regular) {
    r.expected(f, "a URDF file", fmt::format("'{}', which is not a regular file", path));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxUrdfBytes) {
    r.expected(f, fmt::format("a URDF file of at most {} bytes", kMaxUrdfBytes),
               fmt::format("'{}' of {} bytes", path, size));
  }
  return path;
}

// tool: {xyz, rpy}; `partial` (plant): keys left out keep spec's values, else their defaults
void read_tool(const Reader& r, const Field& f, bool partial, RobotSpec& spec) {
  r.require_map(f, "a map with xyz (m) and rpy (rad), the tool frame in the tip link's frame");
  r.check_keys(f, {"xyz", "rpy"});
  if (!partial) spec.tool_xyz = spec.tool_rpy = {0.0, 0.0, 0.0};
  const Field xyz = r.child(f, "xyz");
  if (xyz.node) spec.tool_xyz = r.numbers(xyz, 3, detail::any_number("m"));
  const Field rpy = r.child(f, "rpy");
  if (rpy.node) spec.tool_rpy = r.numbers(rpy, 3, detail::any_number("rad"));
}

// payload: {mass, com, inertia}; a plant's payload keeps robot's values for the keys it leaves out
void read_payload(const Reader& r, const Field& f, RobotSpec& spec) {
  r.require_map(f,
                "a map with mass (kg) and optionally com (m) and inertia [ixx, iyy, izz, ixy, "
                "ixz, iyz] (kg m^2), in the tool frame");
  r.check_keys(f, {"mass", "com", "inertia"});
  const bool inherited = spec.payload.has_value();
  PayloadSpec p = spec.payload.value_or(PayloadSpec{});
  const Field mass = r.child(f, "mass");
  p.mass = inherited ? r.number_or(mass, positive("kg"), p.mass) : r.number(mass, positive("kg"));
  const Field com = r.child(f, "com");
  if (com.node) p.com = r.numbers(com, 3, detail::any_number("m"));
  const Field inertia = r.child(f, "inertia");
  if (inertia.node) {
    p.inertia = r.numbers(inertia, 6, detail::any_number("kg m^2"));
    const std::string problem = payload_inertia_problem(p.inertia, false);
    if (!problem.empty()) {
      r.expected(inertia,
                 "a rigid body's inertia tensor [ixx, iyy, izz, ixy, ixz, iyz] about the payload's "
                 "centre of mass (kg m^2): positive definite, each principal moment at most the "
                 "sum of the other two (leave the key out for a point mass)",
                 problem);
    }
  }
  spec.payload = p;
}

// where read_urdf_chain's message points: "FILE: robot.base: expected ..." -> (base, "expected ...")
struct ChainProblem {
  enum class Key { kFile, kBase, kTip } key = Key::kFile;
  std::string message;
};

ChainProblem chain_problem(const std::string& file, const std::string& what) {
  std::string_view m(what);
  const std::string prefix = file + ": ";
  if (m.substr(0, prefix.size()) == prefix) m.remove_prefix(prefix.size());
  static const std::pair<std::string_view, ChainProblem::Key> kKeys[] = {
      {"robot.file: ", ChainProblem::Key::kFile},
      {"robot.base: ", ChainProblem::Key::kBase},
      {"robot.tip: ", ChainProblem::Key::kTip},
      {"robot: ", ChainProblem::Key::kFile}};
  for (const auto& [key, which] : kKeys) {
    if (m.substr(0, key.size()) == key) return {which, std::string(m.substr(key.size()))};
  }
  return {ChainProblem::Key::kFile, std::string(m)};
}

// the fields of a robot or plant section a chain problem can point at
struct UrdfFields {
  Field file, base, tip;
  bool plant = false;  // base and tip come from robot: a problem with them is plant.file's
};

// reads the chain as make_robot will and builds it: every problem of the file, the links and the
// chain becomes this scenario's error at its key. Returns the number of moving joints.
std::size_t check_urdf(const Reader& r, const UrdfFields& f, const RobotSpec& spec) {
  ChainDescription chain;
  try {
    chain = read_urdf_chain(spec.file, urdf_chain_options(spec));
  } catch (const std::invalid_argument& e) {
    const ChainProblem p = chain_problem(spec.file, e.what());
    if (f.plant && p.key != ChainProblem::Key::kFile) {
      r.fail(f.file, fmt::format("{} (the plant's, taken from robot): {}",
                                 p.key == ChainProblem::Key::kBase ? "robot.base" : "robot.tip",
                                 p.message));
    }
    if (p.key == ChainProblem::Key::kBase) r.fail(f.base, p.message);
    if (p.key == ChainProblem::Key::kTip) r.fail(f.tip, p.message);
    r.fail(f.file, fmt::format("{} in '{}'", p.message, spec.file));
  }
  try {
    const SerialChain arm(chain);
    return static_cast<std::size_t>(arm.dof());
  } catch (const std::invalid_argument& e) {
    r.fail(f.file, fmt::format("{} in '{}'", chain_problem(spec.file, e.what()).message, spec.file));
  }
}

RobotSpec read_urdf_robot(const Reader& r, const Field& f, std::size_t& dof) {
  RobotSpec spec;
  spec.type = "urdf";
  UrdfFields fields{r.child(f, "file"), r.child(f, "base"), r.child(f, "tip")};
  spec.file = read_urdf_file(r, fields.file);
  spec.base = r.text(fields.base, "the name of the URDF link the chain starts from");
  spec.tip = r.text(fields.tip, "the name of the URDF link the tool is attached to");
  spec.task = static_cast<TaskKind>(r.choice(r.child(f, "task"), kTasks));
  const Field tool = r.child(f, "tool");
  if (tool.node) read_tool(r, tool, false, spec);
  const Field payload = r.child(f, "payload");
  if (payload.node) read_payload(r, payload, spec);
  const Field gravity = r.child(f, "gravity");
  spec.gravity = gravity.node ? r.numbers(gravity, 3, detail::any_number("m/s^2"))
                              : urdf_default_gravity();
  dof = check_urdf(r, fields, spec);
  return spec;
}

// ---- robot and plant -----------------------------------------------------------------------------

RobotSpec read_robot(const Reader& r, const Field& f, std::size_t& dof) {
  r.require_map(f,
                "a map with type, link_lengths, masses, com, inertias and optionally gravity "
                "(planar_2link), or type, file, base, tip, task and optionally tool, payload, "
                "gravity (urdf)");
  const Field type = r.child(f, "type");
  if (type.node == nullptr) {
    // the unknown-key message lists the keys of the type the others belong to
    bool planar = false, urdf = false;
    for (const auto& e : f.node->entries) {
      planar = planar || (has_key(kPlanarKeys, e.key) && !has_key(kUrdfKeys, e.key));
      urdf = urdf || (has_key(kUrdfKeys, e.key) && !has_key(kPlanarKeys, e.key));
    }
    if (planar != urdf) {
      r.check_keys(f, planar ? kPlanarKeys.keys : kUrdfKeys.keys);
    } else {
      std::vector<std::string_view> all = kPlanarKeys.keys;
      for (std::string_view k : kUrdfKeys.keys) {
        if (!has_key(kPlanarKeys, k)) all.push_back(k);
      }
      r.check_keys(f, all);
    }
    r.expected(type, "one of planar_2link, urdf");
  }
  const std::vector<KeySet> sets{kPlanarKeys, kUrdfKeys};
  const std::size_t index = r.choice(type, {kPlanarKeys.name, kUrdfKeys.name});
  r.check_keys(f, sets[index].keys, "type", sets[index].name, sets);
  if (index == 1) return read_urdf_robot(r, f, dof);
  RobotSpec spec;
  spec.type = "planar_2link";
  read_arm(r, f, false, spec);
  dof = kLinks;
  return spec;
}

// plant of a urdf robot: another file (the same links), tool, payload or gravity
RobotSpec read_urdf_plant(const Reader& r, const Field& f, const RobotSpec& robot,
                          std::size_t dof) {
  r.require_map(f, "a map with any of " + detail::join(kUrdfPlantKeys));
  for (const auto& e : f.node->entries) {
    if (e.key == "type" || e.key == "base" || e.key == "tip" || e.key == "task") {
      r.fail(Field{&e.value, f.path + "." + e.key, e.where},
             "unknown key, expected one of " + detail::join(kUrdfPlantKeys) +
                 " (the plant always has robot.type, robot.base, robot.tip and robot.task)");
    }
  }
  r.check_keys(f, kUrdfPlantKeys);
  if (f.node->entries.empty()) {
    r.expected(f, "at least one of " + detail::join(kUrdfPlantKeys) + " (the robot keys to change)");
  }
  RobotSpec spec = robot;
  UrdfFields fields{r.child(f, "file"), r.child(f, "file"), r.child(f, "file"), true};
  if (fields.file.node) spec.file = read_urdf_file(r, fields.file);
  const Field tool = r.child(f, "tool");
  if (tool.node) read_tool(r, tool, true, spec);
  const Field payload = r.child(f, "payload");
  if (payload.node) read_payload(r, payload, spec);
  const Field gravity = r.child(f, "gravity");
  if (gravity.node) spec.gravity = r.numbers(gravity, 3, detail::any_number("m/s^2"));
  const std::size_t n = check_urdf(r, fields, spec);
  if (n != dof) {
    r.expected(fields.file,
               fmt::format("a URDF whose chain robot.base -> robot.tip ('{}' -> '{}') has {} "
                           "moving joints like robot.file's",
                           spec.base, spec.tip, dof),
               fmt::format("{} in '{}'", n, spec.file));
  }
  return spec;
}

// plant: the true arm (paper Remark 3), robot with the given keys replaced
RobotSpec read_plant(const Reader& r, const Field& f, const RobotSpec& robot, std::size_t dof) {
  if (robot.type == "urdf") return read_urdf_plant(r, f, robot, dof);
  static const std::vector<std::string_view> kKeys{"link_lengths", "masses", "com", "inertias",
                                                   "gravity"};
  r.require_map(f, "a map with any of link_lengths, masses, com, inertias, gravity");
  for (const auto& e : f.node->entries) {
    if (e.key == "type") {
      r.fail(Field{&e.value, f.path + ".type", e.where}, "unknown key, expected one of " +
                                                             detail::join(kKeys) +
                                                             " (the plant always has robot.type)");
    }
  }
  r.check_keys(f, kKeys);
  if (f.node->entries.empty()) {
    r.expected(f, "at least one of " + detail::join(kKeys) + " (the robot keys to change)");
  }
  RobotSpec spec = robot;
  read_arm(r, f, true, spec);
  return spec;
}

ActuatorSpec read_actuators(const Reader& r, const Field& f, std::size_t joints) {
  r.require_map(f, "a map with torque_limits");
  r.check_keys(f, {"torque_limits"});
  ActuatorSpec spec;
  const Field limits = r.child(f, "torque_limits");
  if (limits.node) spec.torque_limits = r.numbers(limits, joints, positive("N m"));
  return spec;
}

Solid read_solid(const Reader& r, const Field& map) {
  return r.choice(r.child(map, "solid"), {"inside", "outside"}) == 0 ? Solid::kInside
                                                                     : Solid::kOutside;
}

// ---- surface ------------------------------------------------------------------------------------

// points and directions of the surfaces of a 3-D task
constexpr std::size_t kSpaceDim = 3;
// largest workpiece file read (a heightfield CSV, an STL mesh; the geometry readers have the same
// bounds and check them again)
constexpr std::uintmax_t kMaxWorkpieceBytes = std::uintmax_t{128} << 20;

// surface.file: the path as written, resolved against the scenario's folder, of a regular file
std::string read_workpiece_file(const Reader& r, const Field& f, std::string_view what) {
  const std::string written =
      r.text(f, fmt::format("the path of {} (relative to the scenario file's folder)", what));
  const std::string path = resolve_urdf(r.source(), written);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    r.expected(f, what, fmt::format("no such file '{}'", path));
  }
  if (status.type() == fs::file_type::directory) {
    r.expected(f, what, fmt::format("a directory '{}'", path));
  }
  if (ec) r.expected(f, what, fmt::format("'{}' ({})", path, ec.message()));
  // not a device or a pipe (which could be read forever)
  if (status.type() != fs::file_type::regular) {
    r.expected(f, what, fmt::format("'{}', which is not a regular file", path));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxWorkpieceBytes) {
    r.expected(f, fmt::format("{} of at most {} bytes", what, kMaxWorkpieceBytes),
               fmt::format("'{}' of {} bytes", path, size));
  }
  return path;
}

SurfaceSpec read_surface(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{
      {"circle", {"type", "center", "radius", "solid"}},
      {"line", {"type", "point", "normal", "solid"}},
      {"ellipse", {"type", "center", "semi_axes", "angle", "solid"}},
      {"plane", {"type", "point", "normal", "solid"}},
      {"sphere", {"type", "center", "radius", "solid"}},
      {"cylinder", {"type", "point", "axis", "radius", "solid"}},
      {"heightfield", {"type", "file", "origin", "spacing", "solid"}},
      {"mesh", {"type", "file", "scale", "origin", "solid", "crease_angle"}}};
  r.require_map(f,
                "a map with type (circle, line, ellipse, plane, sphere, cylinder, heightfield or "
                "mesh) and its keys");
  SurfaceSpec spec;
  const std::size_t type = read_variant(r, f, "type", kSets);
  spec.type = std::string(kSets[type].name);
  const auto point = [&](std::string_view key, std::size_t dim) {
    return r.numbers(r.child(f, key), dim, detail::any_number("m"));
  };
  switch (type) {
    case 0:  // circle
      spec.center = point("center", kTaskDim);
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      break;
    case 1:  // line
      spec.point = point("point", kTaskDim);
      spec.normal = r.nonzero_vector(r.child(f, "normal"), kTaskDim, "");
      break;
    case 2:  // ellipse
      spec.center = point("center", kTaskDim);
      spec.semi_axes = r.numbers(r.child(f, "semi_axes"), kTaskDim, positive("m"));
      spec.angle = r.number(r.child(f, "angle"), detail::any_number("rad"));
      break;
    case 3:  // plane
      spec.point = point("point", kSpaceDim);
      spec.normal = r.nonzero_vector(r.child(f, "normal"), kSpaceDim, "");
      break;
    case 4:  // sphere
      spec.center = point("center", kSpaceDim);
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      break;
    case 5:  // cylinder
      spec.point = point("point", kSpaceDim);
      spec.axis = r.nonzero_vector(r.child(f, "axis"), kSpaceDim, "");
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      break;
    case 6:  // heightfield
      spec.file = read_workpiece_file(r, r.child(f, "file"), "a CSV grid of heights");
      spec.origin = point("origin", kSpaceDim);
      spec.spacing = r.numbers(r.child(f, "spacing"), 2, positive("m"));
      break;
    default: {  // mesh
      spec.file = read_workpiece_file(r, r.child(f, "file"), "an STL file");
      spec.scale = r.number_or(r.child(f, "scale"), positive("m per file unit"), spec.scale);
      spec.crease_angle = r.number_or(r.child(f, "crease_angle"),
                                      between(0.0, true, 180.0, false, "deg", ""), spec.crease_angle);
      const Field origin = r.child(f, "origin");
      if (origin.node) spec.origin = point("origin", kSpaceDim);
      break;
    }
  }
  spec.solid = read_solid(r, f);
  if (!spec.file.empty()) {
    // the file is read now: a CSV that does not parse or a mesh that is not watertight is this
    // key's error, "FILE:LINE: surface.file: PATH[:LINE]: expected ..., found ..."
    try {
      make_surface(spec);
    } catch (const std::invalid_argument& e) {
      std::string what = e.what();
      const std::string prefix = "surface.file: ";
      if (what.rfind(prefix, 0) != 0) r.fail(f, what);
      r.fail(r.child(f, "file"), what.substr(prefix.size()));
    }
  }
  return spec;
}

ContactSpec read_contact(const Reader& r, const Field& f) {
  static const std::vector<KeySet> kSets{
      {"kelvin_voigt", {"model", "stiffness", "damping", "friction"}},
      {"hunt_crossley", {"model", "stiffness", "exponent", "damping", "friction"}},
      {"rigid_bilateral", {"model", "baumgarte_frequency", "friction"}},
      {"rigid_unilateral", {"model", "restitution", "baumgarte_frequency", "friction"}}};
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

// the dimension of the space a surface lives in: the planar curves 2, every other surface 3
std::size_t surface_space(const SurfaceSpec& s) {
  return s.type == "circle" || s.type == "line" || s.type == "ellipse" ? 2 : 3;
}

bool read_flag(const Reader& r, const Field& f, bool fallback) {
  return f.node ? r.choice(f, {"true", "false"}) == 0 : fallback;
}

// trajectory.orientation: read by a pose task's orientation controller only
OrientationSpec read_orientation(const Reader& r, const Field& f, const RobotSpec& robot) {
  r.require_map(f, "a map with mode (normal or fixed) and, for fixed, rpy (rad)");
  r.check_keys(f, {"mode", "rpy"});
  if (robot.type != "urdf" || robot.task != TaskKind::kPose) {
    r.fail(f,
           fmt::format("expected orientation only with robot.task: pose (no other task holds "
                       "the tool's orientation), found it with {}",
                       robot.type != "urdf"
                           ? fmt::format("robot.type: {}", robot.type)
                           : fmt::format("robot.task: {}",
                                         robot.task == TaskKind::kPlanar ? "planar" : "position")));
  }
  OrientationSpec spec;
  const Field mode = r.child(f, "mode");
  spec.mode =
      r.choice(mode, {"normal", "fixed"}) == 0 ? OrientationMode::kNormal : OrientationMode::kFixed;
  const Field rpy = r.child(f, "rpy");
  if (spec.mode == OrientationMode::kFixed) {
    spec.rpy = r.numbers(rpy, 3, detail::any_number("rad"));
  } else if (rpy.node) {
    r.fail(rpy, fmt::format("expected rpy only with mode fixed (set {}: fixed), found it with "
                            "mode normal",
                            mode.path));
  }
  return spec;
}

// raster: the rectangle, the lanes and the speed
void read_raster(const Reader& r, const Field& f, std::size_t space, TrajectorySpec& spec) {
  spec.origin = r.numbers(r.child(f, "origin"), space, detail::any_number("m"));
  const Field u = r.child(f, "u"), v = r.child(f, "v");
  spec.u = r.nonzero_vector(u, space, "");
  spec.v = r.nonzero_vector(v, space, "");
  // the sine of the angle between u and v: |v - (v.u) u| / |v| for a unit u
  double uu = 0.0, uv = 0.0, vv = 0.0;
  for (std::size_t i = 0; i < space; ++i) {
    uu += spec.u[i] * spec.u[i];
    uv += spec.u[i] * spec.v[i];
    vv += spec.v[i] * spec.v[i];
  }
  const double sine2 = 1.0 - uv * uv / (uu * vv);
  if (!(sine2 >= Trajectory::kParallelSine * Trajectory::kParallelSine)) {
    r.expected(
        v, fmt::format("a direction not parallel to {} (the lanes step across it)", u.path),
        fmt::format("[{}], parallel to [{}]", fmt::join(spec.v, ", "), fmt::join(spec.u, ", ")));
  }
  spec.length = r.number(r.child(f, "length"), positive("m"));
  spec.width = r.number(r.child(f, "width"), non_negative("m"));
  const Field spacing = r.child(f, "lane_spacing");
  spec.lane_spacing = r.number(spacing, positive("m"));
  const double lanes = Trajectory::raster_lanes(spec.width, spec.lane_spacing);
  if (!(lanes <= Trajectory::kMaxLanes)) {
    r.expected(spacing,
               fmt::format("a spacing that gives at most {} lanes over width {} (m)",
                           Trajectory::kMaxLanes, show(spec.width)),
               fmt::format("{} ({} lanes)", show(spec.lane_spacing), show(lanes)));
  }
  spec.speed = r.number(r.child(f, "speed"), positive("m/s"));
  const double lane_time = spec.length / spec.speed;
  spec.ramp_time =
      r.number_or(r.child(f, "ramp_time"),
                  between(0.0, false, lane_time, false, "s",
                          fmt::format("in [0, length / speed] = [0, {}]", show(lane_time))),
                  spec.ramp_time);
}

// waypoints: the points and their time law
void read_waypoints(const Reader& r, const Field& f, std::size_t space, TrajectorySpec& spec) {
  const Field points = r.child(f, "points");
  const std::string what =
      fmt::format("a list of at least 2 points (each a list of {} numbers, m)", space);
  const std::vector<Field> items = r.items(points, what);
  if (items.size() < 2) r.expected(points, what);
  for (const Field& item : items) {
    spec.points.push_back(r.numbers(item, space, detail::any_number("m")));
  }
  const std::size_t n = items.size();
  const Field law = r.child(f, "time_law");
  if (law.node) {
    spec.time_law =
        r.choice(law, {"quintic", "trapezoidal"}) == 0 ? TimeLaw::kQuintic : TimeLaw::kTrapezoidal;
  }
  const Field durations = r.child(f, "durations"), times = r.child(f, "times");
  const Field vmax = r.child(f, "max_velocity"), amax = r.child(f, "max_acceleration");
  if (spec.time_law == TimeLaw::kTrapezoidal) {
    for (const Field* other : {&durations, &times}) {
      if (other->node) {
        r.expected(*other, fmt::format("no {} with time_law trapezoidal (its segments take the "
                                       "least time within max_velocity and max_acceleration)",
                                       other == &durations ? "durations" : "times"));
      }
    }
    spec.max_velocity = r.number(vmax, positive("m/s"));
    spec.max_acceleration = r.number(amax, positive("m/s^2"));
    return;
  }
  for (const Field* other : {&vmax, &amax}) {
    if (other->node) {
      r.fail(*other, fmt::format("expected {} only with time_law trapezoidal (set {}: "
                                 "trapezoidal), found it with time_law quintic",
                                 other == &vmax ? "max_velocity" : "max_acceleration", law.path));
    }
  }
  if (durations.node && times.node) {
    r.fail(times, "expected either durations or times, found both");
  }
  if (durations.node) {
    spec.durations = r.numbers(durations, n - 1, positive("s"));
    return;
  }
  if (!times.node) {
    r.expected(durations,
               fmt::format("durations (a list of {} numbers > 0, s, one per segment) or times "
                           "(a list of {} increasing numbers >= 0, s, one per point) with time_law "
                           "quintic",
                           n - 1, n));
  }
  spec.times = r.numbers(times, n, non_negative("s"));
  const std::vector<Field> time_items = r.items(times, "a list");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(spec.times[i] > spec.times[i - 1])) {
      r.expected(time_items[i], fmt::format("a number > {} = {} (s, the points in order)",
                                            time_items[i - 1].path, show(spec.times[i - 1])));
    }
  }
}

// trajectory: its points and directions live in the surface's space (`space` axes)
TrajectorySpec read_trajectory(const Reader& r, const Field& f, std::size_t space,
                               const RobotSpec& robot) {
  static const std::vector<KeySet> kSets{
      {"circle",
       {"type", "center", "radius", "angular_velocity", "phase", "normal", "project",
        "orientation"}},
      {"line", {"type", "start", "velocity", "project", "orientation"}},
      {"hold", {"type", "point", "project", "orientation"}},
      {"raster",
       {"type", "origin", "u", "v", "length", "width", "lane_spacing", "speed", "ramp_time",
        "project", "orientation"}},
      {"waypoints",
       {"type", "points", "time_law", "durations", "times", "max_velocity", "max_acceleration",
        "project", "orientation"}}};
  r.require_map(f, "a map with type (circle, line, hold, raster or waypoints) and its keys");
  TrajectorySpec spec;
  switch (read_variant(r, f, "type", kSets)) {
    case 0: {
      spec.type = TrajectoryType::kCircle;
      spec.center = r.numbers(r.child(f, "center"), space, detail::any_number("m"));
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      spec.angular_velocity = r.number(r.child(f, "angular_velocity"), detail::any_number("rad/s"));
      spec.phase = r.number_or(r.child(f, "phase"), detail::any_number("rad"), spec.phase);
      const Field normal = r.child(f, "normal");
      if (normal.node && space != 3) {
        r.expected(normal, fmt::format("no normal with a {}-D surface (a planar circle lies in "
                                       "the task's plane)",
                                       space));
      }
      if (normal.node) spec.normal = r.nonzero_vector(normal, space, "");
      break;
    }
    case 1:
      spec.type = TrajectoryType::kLine;
      spec.start = r.numbers(r.child(f, "start"), space, detail::any_number("m"));
      spec.velocity = r.numbers(r.child(f, "velocity"), space, detail::any_number("m/s"));
      break;
    case 2:
      spec.type = TrajectoryType::kHold;
      spec.point = r.numbers(r.child(f, "point"), space, detail::any_number("m"));
      break;
    case 3:
      spec.type = TrajectoryType::kRaster;
      read_raster(r, f, space, spec);
      break;
    default:
      spec.type = TrajectoryType::kWaypoints;
      read_waypoints(r, f, space, spec);
      break;
  }
  spec.project = read_flag(r, r.child(f, "project"), spec.project);
  const Field orientation = r.child(f, "orientation");
  if (orientation.node) spec.orientation = read_orientation(r, orientation, robot);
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
    r.check_keys(item, {"start", "duration", "magnitude", "direction", "angle"});
    DisturbanceSpec spec;
    spec.start = r.number(r.child(item, "start"), non_negative("s"));
    spec.duration = r.number(r.child(item, "duration"), positive("s"));
    spec.magnitude = r.number(r.child(item, "magnitude"), non_negative("N"));
    const Field direction = r.child(item, "direction");
    if (direction.node && direction.node->kind == detail::TreeNode::Kind::kList) {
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
      spec.angle = r.number(angle, detail::any_number("degrees"));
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

// controller (type unidirectional): the keys of our law, all optional (control/spec.hpp)
UnidirectionalSpec read_unidirectional(const Reader& r, const Field& f) {
  UnidirectionalSpec spec;
  const auto read = [&](std::string_view key, double& value, const Range& range) {
    value = r.number_or(r.child(f, key), range, value);
  };
  read("force_gain", spec.force_gain, non_negative(""));
  read("integral_rate", spec.integral_rate, non_negative("1/s"));
  read("integral_limit", spec.integral_limit, non_negative("N"));
  read("normal_damping", spec.normal_damping, non_negative("1/s"));
  read("approach_damping", spec.approach_damping, non_negative("1/s"));
  read("push_min", spec.push_min, detail::any_number("N"));
  read("push_max", spec.push_max,
       between(spec.push_min, true, kInf, true, "N",
               fmt::format("> controller.push_min = {}", show(spec.push_min))));
  read("floor_force", spec.floor_force, non_negative("N"));
  read("floor_gain", spec.floor_gain, non_negative(""));
  read("tangent_stiffness", spec.tangent_stiffness, non_negative("1/s^2"));
  read("tangent_damping", spec.tangent_damping, non_negative("1/s"));
  return spec;
}

ControllerSpec read_controller(const Reader& r, const Field& f) {
  // normal, normal_min_force, singular_threshold and singular_damping apply to every type
  // one key set per ControllerType, in enum order, named by the one name table
  using T = ControllerType;
  const auto name = [](T t) { return to_string(t); };
  // keys of every type: the normal source, singularity handling, the null space of a redundant
  // arm and the orientation of a pose task
  const auto with_common = [](std::vector<std::string_view> own) {
    std::vector<std::string_view> keys{"type", "inertia"};
    keys.insert(keys.end(), own.begin(), own.end());
    for (std::string_view k : {"normal", "normal_min_force", "singular_threshold",
                               "singular_damping", "null_space", "orientation",
                               "payload_compensation"}) {
      keys.push_back(k);
    }
    return keys;
  };
  // a classic type's own keys and the common ones but inertia (impedance_force_tracking lists it)
  const auto classic = [&](T t) {
    std::vector<std::string_view> keys = with_common(detail::classic_controller_keys(t));
    keys.erase(std::find(keys.begin() + 1, keys.end(), "inertia"));
    return keys;
  };
  const auto without_inertia = [](std::vector<std::string_view> keys) {
    keys.erase(std::find(keys.begin(), keys.end(), std::string_view("inertia")));
    return keys;
  };
  static const std::vector<KeySet> kSets{
      {name(T::kImpedance), with_common({"damping", "stiffness"})},
      {name(T::kFuzzyUnidirectional), with_common({"fuzzy"})},
      {name(T::kFuzzyRuleSet1), with_common({"fuzzy"})},
      {name(T::kFuzzyRuleBase), with_common({"rule_base"})},
      {name(T::kForcePi), classic(T::kForcePi)},
      {name(T::kImpedanceForceTracking), classic(T::kImpedanceForceTracking)},
      {name(T::kAdmittance), classic(T::kAdmittance)},
      {name(T::kHybrid), classic(T::kHybrid)},
      {name(T::kParallel), classic(T::kParallel)},
      // ours: gains per unit apparent mass, so no inertia key
      {name(T::kUnidirectional), without_inertia(with_common(
          {"force_gain", "integral_rate", "integral_limit", "normal_damping", "approach_damping",
           "push_min", "push_max", "floor_force", "floor_gain", "tangent_stiffness", "tangent_damping"}))}};
  r.require_map(f,
                "a map with type (impedance, fuzzy_unidirectional, fuzzy_rule_set_1, "
                "fuzzy_rule_base, force_pi, impedance_force_tracking, admittance, hybrid, parallel "
                "or unidirectional) and its parameters");
  ControllerSpec spec;
  spec.type = static_cast<T>(read_variant(r, f, "type", kSets));
  if (is_classic(spec.type)) detail::read_classic_controller(r, f, spec);
  if (spec.type == T::kUnidirectional) {
    spec.unidirectional = read_unidirectional(r, f);
  } else if (!is_classic(spec.type)) {
    spec.inertia = r.number(r.child(f, "inertia"), positive("kg"));
  }
  if (spec.type == T::kImpedance) {
    spec.damping = r.number(r.child(f, "damping"), non_negative("N s/m"));
    spec.stiffness = r.number(r.child(f, "stiffness"), non_negative("N/m"));
  } else if (spec.type == T::kFuzzyRuleBase) {
    spec.rule_base = detail::read_rule_base(r, r.child(f, "rule_base"));
  } else if (spec.type != T::kUnidirectional) {
    const Field fuzzy = r.child(f, "fuzzy");
    if (fuzzy.node) spec.fuzzy = read_fuzzy(r, fuzzy, spec.type == T::kFuzzyRuleSet1);
  }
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

InitialSpec read_initial(const Reader& r, const Field& f, std::size_t dof) {
  r.require_map(f, "a map with at, elbow, velocity, q_rest (or q, dq)");
  r.check_keys(f, {"at", "elbow", "velocity", "q_rest", "q", "dq"});
  InitialSpec spec;
  const Field q = r.child(f, "q");
  const Field dq = r.child(f, "dq");
  if (q.node) {
    for (std::string_view key : {"at", "elbow", "velocity", "q_rest"}) {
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
  const Field q_rest = r.child(f, "q_rest");
  if (q_rest.node) spec.q_rest = r.numbers(q_rest, dof, detail::any_number("rad"));
  return spec;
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
  const Field period = r.child(f, "control_period");
  spec.control_period = r.number_or(period, non_negative("s"), spec.control_period);
  if (spec.control_period > 0.0 && !is_multiple(spec.control_period, spec.dt)) {
    r.expected(period, fmt::format("0 or a positive integer multiple of simulation.dt = {} (s)",
                                   show(spec.dt)));
  }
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
                "position_noise, velocity_noise, seed");
  r.check_keys(f, {"force_noise", "force_bias", "force_cutoff", "force_delay", "position_noise",
                   "velocity_noise", "seed"});
  SensorSpec spec;
  spec.force_noise = r.number_or(r.child(f, "force_noise"), non_negative("N"), spec.force_noise);
  const Field bias = r.child(f, "force_bias");
  if (bias.node) spec.force_bias = r.numbers(bias, kTaskDim, detail::any_number("N"));
  // a first-order low-pass discretised with dt: 0 (off) or below the Nyquist frequency
  const double nyquist = 1.0 / (2.0 * sim.dt);
  spec.force_cutoff =
      r.number_or(r.child(f, "force_cutoff"),
                  between(0.0, false, nyquist, true, "Hz",
                          fmt::format("in [0, 1/(2 simulation.dt)) = [0, {})", show(nyquist))),
                  spec.force_cutoff);
  // the delay line holds whole steps
  const Field delay = r.child(f, "force_delay");
  spec.force_delay = r.number_or(delay, non_negative("s"), spec.force_delay);
  if (spec.force_delay > 0.0 && !is_multiple(spec.force_delay, sim.dt)) {
    r.expected(delay, fmt::format("0 or a positive integer multiple of simulation.dt = {} (s)",
                                  show(sim.dt)));
  }
  spec.position_noise =
      r.number_or(r.child(f, "position_noise"), non_negative("rad"), spec.position_noise);
  spec.velocity_noise =
      r.number_or(r.child(f, "velocity_noise"), non_negative("rad/s"), spec.velocity_noise);
  const Field seed = r.child(f, "seed");
  if (seed.node) spec.seed = r.unsigned_integer(seed, "an integer in [0, 2^64)");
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
  r.check_keys(
      root, {"name", "robot", "plant", "surface", "contact", "trajectory", "force", "disturbances",
             "controller", "sensor", "actuators", "initial", "simulation", "output", "metrics"});
  Scenario s;
  s.source = r.source();
  s.name = r.text(r.child(root, "name"), "a scenario name (a non-empty string)");
  std::size_t dof = 0;  // the arm's joints: the length of every per-joint list
  s.robot = read_robot(r, r.child(root, "robot"), dof);
  const Field plant = r.child(root, "plant");
  s.plant_given = plant.node != nullptr;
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
  const Field actuators = r.child(root, "actuators");
  if (actuators.node) s.actuators = read_actuators(r, actuators, dof);
  s.simulation = read_simulation(r, r.child(root, "simulation"));
  const Field sensor = r.child(root, "sensor");
  if (sensor.node) s.sensor = read_sensor(r, sensor, s.simulation);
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
