// the robot and plant sections of a scenario: the planar arm's lists, a URDF chain and its
// tool and payload, and a plant that replaces some of robot's keys
#include "fuzzyforce/scenario/detail/robot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/sim/start.hpp"

namespace fuzzyforce::detail {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kLinks = kPlanarLinks;
constexpr std::size_t kTaskDim = kPlanarTaskDim;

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
                   describe(*length_items[i].node));
      }
    }
  }
  read_list("inertias", non_negative("kg m^2"), spec.inertias);
  const Field gravity = r.child(f, "gravity");
  if (gravity.node) spec.gravity = r.numbers(gravity, kTaskDim, any_number("m/s^2"));
}

// ---- robot type urdf -----------------------------------------------------------------------------

const KeySet kPlanarKeys{"planar_2link",
                         {"type", "link_lengths", "masses", "com", "inertias", "gravity"}};
const KeySet kUrdfKeys{"urdf", {"type", "file", "base", "tip", "task", "tool", "payload", "gravity"}};
const std::vector<std::string_view> kUrdfPlantKeys{"engine", "file", "tool", "payload",
                                                   "gravity", "joint_dynamics"};
const std::vector<std::string_view> kTasks{"planar", "position", "pose"};
// largest URDF read (the shipped ones are below 30 kB; a URDF refers to its meshes by name)
constexpr std::uintmax_t kMaxUrdfBytes = std::uintmax_t{16} << 20;

bool has_key(const KeySet& set, std::string_view key) {
  return std::find(set.keys.begin(), set.keys.end(), key) != set.keys.end();
}

// robot.file (or plant.file): the path, resolved, and a file that exists
std::string read_urdf_file(const Reader& r, const Field& f) {
  const std::string written =
      r.text(f, "a URDF file path (relative to the scenario file's folder)");
  const std::string path = resolve_path(r.source(), written);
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

// tool: {xyz, rpy, approach_axis}; `partial` (plant): keys left out keep spec's values, else
// their defaults; the approach axis is the task's (robot's), not the plant's
void read_tool(const Reader& r, const Field& f, bool partial, RobotSpec& spec) {
  r.require_map(f, partial ? "a map with xyz (m) and rpy (rad), the tool frame in the tip link's frame"
                           : "a map with xyz (m) and rpy (rad), the tool frame in the tip "
                             "link's frame, and approach_axis (x, y, z, -x, -y, -z)");
  if (partial) {
    r.check_keys(f, {"xyz", "rpy"});
  } else {
    r.check_keys(f, {"xyz", "rpy", "approach_axis"});
  }
  const Field axis = r.child(f, "approach_axis");
  if (axis.node) {
    std::vector<std::string_view> axes;
    for (const std::string& a : approach_axes()) axes.push_back(a);
    spec.approach_axis = approach_axes()[r.choice(axis, axes)];
    if (spec.task != TaskKind::kPose) {
      r.expected(axis, "no approach_axis: only a pose task holds a tool axis along the normal",
                 fmt::format("approach_axis: {} with robot.task: {}", spec.approach_axis,
                             kTasks[static_cast<std::size_t>(spec.task)]));
    }
  }
  if (!partial) spec.tool_xyz = spec.tool_rpy = {0.0, 0.0, 0.0};
  const Field xyz = r.child(f, "xyz");
  if (xyz.node) spec.tool_xyz = r.numbers(xyz, 3, any_number("m"));
  const Field rpy = r.child(f, "rpy");
  if (rpy.node) spec.tool_rpy = r.numbers(rpy, 3, any_number("rad"));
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
  if (com.node) p.com = r.numbers(com, 3, any_number("m"));
  const Field inertia = r.child(f, "inertia");
  if (inertia.node) {
    p.inertia = r.numbers(inertia, 6, any_number("kg m^2"));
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

// where a problem of the chain (read_urdf_chain's, SerialChain's) points: its subject robot.base
// or robot.tip is that key's, robot.file, robot and none the file's; another subject stays in
// the message
struct ChainProblem {
  enum class Key { kFile, kBase, kTip } key = Key::kFile;
  ErrorParts parts;  // the message: expected and found, or detail
};

ChainProblem chain_problem(const SpecError& e) {
  const std::string& subject = e.subject();
  ChainProblem p;
  p.parts.expected = e.parts().expected;
  p.parts.found = e.parts().found;
  p.parts.detail = e.parts().detail;
  if (subject == "robot.base") p.key = ChainProblem::Key::kBase;
  if (subject == "robot.tip") p.key = ChainProblem::Key::kTip;
  if (p.key == ChainProblem::Key::kFile && !subject.empty() && subject != "robot.file" &&
      subject != "robot") {
    p.parts = ErrorParts();
    p.parts.detail = subject + ": " + e.message();
  }
  return p;
}

// fails at `field` with the problem's message, `suffix` appended (to what was found)
[[noreturn]] void fail_chain(const Reader& r, const Field& field, const ErrorParts& message,
                             std::string_view suffix = {}) {
  if (message.expected.empty()) r.fail(field, message.detail + std::string(suffix));
  r.expected(field, message.expected, message.found + std::string(suffix));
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
  } catch (const SpecError& e) {
    const ChainProblem p = chain_problem(e);
    if (f.plant && p.key != ChainProblem::Key::kFile) {
      r.fail(f.file, fmt::format("{} (the plant's, taken from robot): {}",
                                 p.key == ChainProblem::Key::kBase ? "robot.base" : "robot.tip",
                                 p.parts.message()));
    }
    if (p.key == ChainProblem::Key::kBase) fail_chain(r, f.base, p.parts);
    if (p.key == ChainProblem::Key::kTip) fail_chain(r, f.tip, p.parts);
    fail_chain(r, f.file, p.parts, fmt::format(" in '{}'", spec.file));
  }
  try {
    const SerialChain arm(chain);
    return static_cast<std::size_t>(arm.dof());
  } catch (const SpecError& e) {
    fail_chain(r, f.file, chain_problem(e).parts, fmt::format(" in '{}'", spec.file));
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
  spec.gravity = gravity.node ? r.numbers(gravity, 3, any_number("m/s^2"))
                              : urdf_default_gravity();
  dof = check_urdf(r, fields, spec);
  return spec;
}

}  // namespace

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

// a plant section: a map of at least one of `allowed`, none of robot's `fixed` keys (`why` says
// whose they are)
void check_plant_keys(const Reader& r, const Field& f, const std::vector<std::string_view>& allowed,
                      const std::vector<std::string_view>& fixed, std::string_view why) {
  r.require_map(f, "a map with any of " + join(allowed));
  for (const auto& e : f.node->entries) {
    if (std::find(fixed.begin(), fixed.end(), e.key) != fixed.end()) {
      r.fail(Field{&e.value, f.path + "." + e.key, e.where},
             fmt::format("unknown key, expected one of {} ({})", join(allowed), why),
             ErrorKind::kUnknownKey);
    }
  }
  r.check_keys(f, allowed);
  if (f.node->entries.empty()) {
    r.expected(f, "at least one of " + join(allowed) + " (the robot keys to change)");
  }
}

// plant of a urdf robot: another file (the same links), tool, payload or gravity
RobotSpec read_urdf_plant(const Reader& r, const Field& f, const RobotSpec& robot,
                          std::size_t dof) {
  check_plant_keys(r, f, kUrdfPlantKeys, {"type", "base", "tip", "task"},
                   "the plant always has robot.type, robot.base, robot.tip and robot.task");
  RobotSpec spec = robot;
  UrdfFields fields{r.child(f, "file"), r.child(f, "file"), r.child(f, "file"), true};
  if (fields.file.node) spec.file = read_urdf_file(r, fields.file);
  const Field tool = r.child(f, "tool");
  if (tool.node) read_tool(r, tool, true, spec);
  const Field payload = r.child(f, "payload");
  if (payload.node) read_payload(r, payload, spec);
  const Field gravity = r.child(f, "gravity");
  if (gravity.node) spec.gravity = r.numbers(gravity, 3, any_number("m/s^2"));
  const Field dynamics = r.child(f, "joint_dynamics");
  if (dynamics.node) spec.joint_dynamics = r.choice(dynamics, {"none", "urdf"}) == 1;
  const std::size_t n = check_urdf(r, fields, spec);
  if (spec.joint_dynamics) {
    // the key would do nothing on a chain without <dynamics>: said, not ignored
    bool any = false;
    for (const ChainJoint& j : urdf_joints(spec)) any = any || j.damping > 0.0 || j.friction > 0.0;
    if (!any) {
      r.expected(dynamics,
                 "none, or urdf with <dynamics damping friction> on a joint of the chain (the "
                 "joint damping and friction to apply)",
                 fmt::format("urdf, and no joint from '{}' to '{}' in '{}' has damping or friction",
                             spec.base, spec.tip, spec.file));
    }
  }
  if (n != dof) {
    r.expected(fields.file,
               fmt::format("a URDF whose chain robot.base -> robot.tip ('{}' -> '{}') has {} "
                           "moving joints like robot.file's",
                           spec.base, spec.tip, dof),
               fmt::format("{} in '{}'", n, spec.file));
  }
  return spec;
}

std::vector<ChainJoint> urdf_joints(const RobotSpec& spec) {
  if (spec.type != "urdf") return {};
  return read_urdf_chain(spec.file, urdf_chain_options(spec)).joints;
}

void check_joint_ranges(const Reader& r, const Field& list, const std::vector<double>& values,
                        const std::vector<ChainJoint>& joints, const std::string& file) {
  if (!list.node || joints.size() != values.size()) return;
  const std::vector<Field> items = r.items(list, "a list");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const JointLimits& l = joints[i].limits;
    if (values[i] >= l.lower && values[i] <= l.upper) continue;
    r.expected(items[i],
               fmt::format("a value within joint '{}''s limits [{}, {}] {} (its <limit> in '{}')",
                           joints[i].name, show(l.lower), show(l.upper),
                           joints[i].prismatic ? "m" : "rad", file),
               show(values[i]));
  }
}

void read_torque_limits(const Reader& r, const Field& f, const std::vector<ChainJoint>& joints,
                        const std::string& file, ActuatorSpec& spec) {
  const std::size_t n = joints.empty() ? kPlanarLinks : joints.size();
  const std::string list = fmt::format(
      "a list of {} number{} > 0 (N m), or urdf (the effort limits of a URDF arm's joints)", n,
      n == 1 ? "" : "s");
  if (f.node->kind != TreeNode::Kind::kScalar || f.node->text != "urdf") r.expected(f, list);
  if (joints.empty()) r.expected(f, list, "urdf, for an arm of robot.type planar_2link");
  spec.torque_limits.clear();
  for (const ChainJoint& j : joints) {
    if (!std::isfinite(j.limits.effort)) {
      r.expected(f, list,
                 fmt::format("urdf, and joint '{}' has no effort limit in '{}'", j.name, file));
    }
    spec.torque_limits.push_back(j.limits.effort);
  }
  spec.from_urdf = true;
}

// plant: the true arm (paper Remark 3), robot with the given keys replaced
RobotSpec read_plant(const Reader& r, const Field& f, const RobotSpec& robot, std::size_t dof) {
  if (robot.type == "urdf") return read_urdf_plant(r, f, robot, dof);
  static const std::vector<std::string_view> kKeys{"engine", "link_lengths", "masses", "com",
                                                   "inertias", "gravity"};
  check_plant_keys(r, f, kKeys, {"type"}, "the plant always has robot.type");
  RobotSpec spec = robot;
  read_arm(r, f, true, spec);
  return spec;
}

}  // namespace fuzzyforce::detail
