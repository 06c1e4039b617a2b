#include "fuzzyforce/model/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fuzzyforce/core/error.hpp"

#include "text.hpp"

namespace fuzzyforce {

namespace {

using model_text::show;

Transform to_transform(const urdf::Pose& p) {
  const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return {q.normalized().toRotationMatrix(), {p.position.x, p.position.y, p.position.z}};
}

// a link's inertial in the link frame (massless without one)
BodyInertia link_inertia(const urdf::Link& link) {
  if (!link.inertial) return {};
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const BodyInertia b{in.mass, Eigen::Vector3d::Zero(), I};
  return b.transformed(to_transform(in.origin));
}

// The radius of a link's capsule (ChainDescription::link_radii): its largest collision
// primitive, else visual (sphere, cylinder: the radius; box: half its middle side); NaN: none
double primitive_radius(const urdf::Link& link) {
  const auto largest = [](const auto& list) {
    double r = std::numeric_limits<double>::quiet_NaN();
    for (const auto& e : list) {
      if (!e || !e->geometry) continue;
      const urdf::Geometry& g = *e->geometry;
      double v = std::numeric_limits<double>::quiet_NaN();
      if (g.type == urdf::Geometry::SPHERE) v = static_cast<const urdf::Sphere&>(g).radius;
      if (g.type == urdf::Geometry::CYLINDER) v = static_cast<const urdf::Cylinder&>(g).radius;
      if (g.type == urdf::Geometry::BOX) {
        const auto& d = static_cast<const urdf::Box&>(g).dim;
        std::array<double, 3> s{d.x, d.y, d.z};
        std::sort(s.begin(), s.end());
        v = 0.5 * s[1];
      }
      if (std::isfinite(v) && v > 0.0) r = std::fmax(r, v);
    }
    return r;
  };
  const double c = largest(link.collision_array);
  return std::isnan(c) ? largest(link.visual_array) : c;
}

std::string link_list(const urdf::ModelInterface& model) {
  std::vector<std::string> names;
  for (const auto& [name, link] : model.links_) names.push_back(name);
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// "SOURCE: KEY: expected EXPECTED, found FOUND" (or "SOURCE: KEY: DETAIL" without expected), in
// parts for the scenario reader
[[noreturn]] void fail(const std::string& source, std::string key, std::string expected,
                       std::string found, std::string detail = {}) {
  ErrorParts parts;
  parts.source = source;
  parts.path = std::move(key);
  parts.expected = std::move(expected);
  parts.found = std::move(found);
  parts.detail = std::move(detail);
  throw SpecError(std::move(parts));
}

// ---- urdfdom's own reasons ----------------------------------------------------------------------

// urdfdom says why it refuses a file through console_bridge, whose output handler and level are
// process-wide. While parse() runs (one at a time: parses of the library are serialized by a
// mutex, they are short), this handler is installed and the level lowered to warnings; what the
// parsing thread logs is kept, what other threads log goes on to the handler it replaced, at the
// level that was set. The handler is a static object, so console_bridge's "previous handler"
// slot never points at a dead one.
class UrdfdomLog final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    Lines* const sink = thread_sink();
    if (sink == nullptr) {  // another thread's message (console_bridge calls under its lock)
      if (previous_ != nullptr && level >= previous_level_) previous_->log(text, level, filename, line);
      return;
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) sink->errors.push_back(clean(text));
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) sink->warnings.push_back(clean(text));
  }

  struct Lines {
    std::vector<std::string> errors, warnings;
  };

  static UrdfdomLog& instance() {
    static UrdfdomLog log;
    return log;
  }

  // parse `xml`; `reason` gets urdfdom's errors (else its warnings) joined by "; "
  urdf::ModelInterfaceSharedPtr parse(const std::string& xml, std::string& reason) {
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    Lines lines;
    previous_ = console_bridge::getOutputHandler();
    previous_level_ = console_bridge::getLogLevel();
    thread_sink() = &lines;
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
    struct Restore {
      UrdfdomLog& log;
      ~Restore() {
        console_bridge::setLogLevel(log.previous_level_);
        console_bridge::useOutputHandler(log.previous_);
        thread_sink() = nullptr;
      }
    } restore{*this};
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    const std::vector<std::string>& said = lines.errors.empty() ? lines.warnings : lines.errors;
    reason.clear();
    for (const auto& s : said) {
      if (!s.empty()) reason += (reason.empty() ? "" : "; ") + s;
    }
    return model;
  }

 private:
  UrdfdomLog() = default;

  static Lines*& thread_sink() {
    thread_local Lines* sink = nullptr;
    return sink;
  }

  // one line: newlines, returns and tabs become spaces, the ends trimmed
  static std::string clean(std::string text) {
    for (char& c : text) {
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    }
    const auto first = text.find_first_not_of(' ');
    if (first == std::string::npos) return {};
    return text.substr(first, text.find_last_not_of(' ') - first + 1);
  }

  console_bridge::OutputHandler* previous_ = nullptr;
  console_bridge::LogLevel previous_level_ = console_bridge::CONSOLE_BRIDGE_LOG_WARN;
};

// ---- xacro -------------------------------------------------------------------------------------

// the text without its XML comments
std::string without_comments(const std::string& xml) {
  std::string text;
  for (std::size_t pos = 0; pos < xml.size();) {
    const std::size_t open = xml.find("<!--", pos);
    text.append(xml, pos, open == std::string::npos ? std::string::npos : open - pos);
    if (open == std::string::npos) break;
    const std::size_t close = xml.find("-->", open + 4);
    if (close == std::string::npos) break;
    pos = close + 3;
  }
  return text;
}

// the value of the first `attr` attribute of the first <tag ...> in `block`, or ""
std::string first_attribute(const std::string& block, const std::string& tag, const std::string& attr) {
  const std::size_t at = block.find("<" + tag);
  if (at == std::string::npos) return {};
  const std::size_t end = block.find('>', at);
  const std::size_t key = block.find(attr + "=", at);
  if (key == std::string::npos || key > end || key + attr.size() + 1 >= block.size()) return {};
  const char quote = block[key + attr.size() + 1];
  if (quote != '"' && quote != '\'') return {};
  const std::size_t close = block.find(quote, key + attr.size() + 2);
  if (close == std::string::npos) return {};
  return block.substr(key + attr.size() + 2, close - key - attr.size() - 2);
}

// why the joints do not make the links a tree, or "": joints whose parent and child links close
// a loop, "joints that close a loop: J1 (A -> B), ..." along it (a joint from a link to itself is
// a loop of one), or a link that is the child of two joints. urdfdom refuses such a file, but its
// links then hold each other alive (a leak of the library's, tests/fuzz_regressions/urdf/leak-*),
// so it is refused before urdfdom reads the text. Each <joint> element with a <parent link> and a
// <child link> is an edge child -> parent; a scan that misses an edge cannot make a tree of what
// is none
std::string not_a_tree(const std::string& xml) {
  const std::string text = without_comments(xml);
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child: (parent, joint)
  for (std::size_t at = text.find("<joint"); at != std::string::npos; at = text.find("<joint", at + 6)) {
    const std::size_t close = text.find("</joint>", at);
    const std::string block = text.substr(at, close == std::string::npos ? std::string::npos : close - at);
    const std::string name = first_attribute(block, "joint", "name");
    const std::string parent = first_attribute(block, "parent", "link");
    const std::string child = first_attribute(block, "child", "link");
    if (parent.empty() || child.empty()) continue;
    if (parent == child) return "joints that close a loop: " + name + " (" + parent + " -> " + child + ")";
    const auto [it, fresh] = parent_of.emplace(child, std::make_pair(parent, name));
    if (!fresh) {
      return "link " + child + " the child of two joints, " + it->second.second + " and " + name;
    }
  }
  for (const auto& [start, edge] : parent_of) {
    std::string link = start, path;
    for (std::size_t steps = 0; steps <= parent_of.size(); ++steps) {
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      path += (path.empty() ? "" : ", ") + up->second.second + " (" + up->second.first + " -> " + link + ")";
      link = up->second.first;
      if (link == start) return "joints that close a loop: " + path;
    }
  }
  return {};
}

// what shows that `xml` (named `source`) is an unexpanded xacro file, or "" when nothing does:
// a name ending in .xacro, a xacro: element or attribute (outside comments); not the xacro
// namespace alone, which xacro's own output keeps on <robot>
std::string xacro_sign(const std::string& xml, const std::string& source) {
  const auto ends_with = [](const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
  };
  if (ends_with(source, ".xacro")) return "a file name ending in .xacro";
  const std::string text = without_comments(xml);
  const std::size_t element = text.find("<xacro:");
  if (element != std::string::npos) {
    const std::size_t end = text.find_first_of(" \t\r\n/>", element + 1);
    return "a <" + text.substr(element + 1, end == std::string::npos ? std::string::npos : end - element - 1) +
           "> element";
  }
  for (std::size_t at = text.find("xacro:"); at != std::string::npos; at = text.find("xacro:", at + 1)) {
    if (at > 0 && (text[at - 1] == ' ' || text[at - 1] == '\t' || text[at - 1] == '\n' || text[at - 1] == '\r')) {
      const std::size_t end = text.find_first_of("= \t\r\n", at);
      return "a " + text.substr(at, end == std::string::npos ? std::string::npos : end - at) + " attribute";
    }
  }
  return {};
}

// the command that expands `file`: xacro FILE > FILE minus .xacro (plus .urdf), or
// FILE.expanded.urdf for a file that is not named .xacro
std::string xacro_command(const std::string& file) {
  std::string out = file;
  const auto strip = [&](const std::string& end) {
    if (out.size() > end.size() && out.compare(out.size() - end.size(), end.size(), end) == 0) {
      out.resize(out.size() - end.size());
      return true;
    }
    return false;
  };
  if (strip(".xacro")) {
    if (!(out.size() > 5 && out.compare(out.size() - 5, 5, ".urdf") == 0)) out += ".urdf";
  } else {
    strip(".urdf");
    out += ".expanded.urdf";
  }
  return "xacro " + file + " > " + out;
}

// ---- links -------------------------------------------------------------------------------------

// what is wrong with a link's inertial, or "": a finite mass >= 0 and a finite inertia tensor
// about its centre of mass whose principal moments are >= 0 and each at most the sum of the
// other two (up to 1e-9 of the largest); a massless link, a point mass and a thin rod pass (as
// SerialChain accepts a positive semidefinite tensor)
std::string inertial_problem(const urdf::Link& link) {
  if (!link.inertial) return {};
  const urdf::Inertial& in = *link.inertial;
  const std::string name = "link '" + link.name + "': ";
  if (!(std::isfinite(in.mass) && in.mass >= 0.0)) {
    return name + "expected a mass >= 0 (kg), found " + show(in.mass);
  }
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const std::string expected =
      "expected an inertia tensor about the centre of mass with principal moments >= 0, each at "
      "most the sum of the other two (kg m^2), found ";
  if (!I.allFinite()) return name + expected + "a non-finite entry";
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = es.eigenvalues();  // ascending
  const double tol = 1e-9 * l.cwiseAbs().maxCoeff();
  // eigenvalues to 6 digits (the last ones are rounding)
  const auto g6 = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return std::string(buffer);
  };
  const std::string moments = "principal moments (" + g6(l[0]) + ", " + g6(l[1]) + ", " + g6(l[2]) + ")";
  if (l[0] < -tol) return name + expected + moments + ": not positive semidefinite";
  if (l[0] + l[1] < l[2] - tol) {
    return name + expected + moments + ": " + g6(l[2]) + " > " + g6(l[0]) + " + " + g6(l[1]) +
           " (no rigid body has them)";
  }
  return {};
}

// what is wrong with the position range of a revolute or prismatic joint's <limit>, or "": a
// range with lower >= upper (urdfdom reads an absent bound as 0) lets the joint no motion, which
// is not what such a file means; the line says which type it wants
std::string range_problem(const urdf::Joint& joint) {
  const urdf::JointLimits& l = *joint.limits;
  if (std::isfinite(l.lower) && std::isfinite(l.upper) && l.lower < l.upper) return {};
  const bool prismatic = joint.type == urdf::Joint::PRISMATIC;
  return "joint '" + joint.name + "' on the path from base to tip: expected lower < upper in its <limit> (" +
         (prismatic ? "m" : "rad") + "), found lower = " + show(l.lower) + ", upper = " + show(l.upper) +
         " (an absent bound reads as 0): a joint that cannot move is type fixed" +
         (prismatic ? "" : ", a revolute joint without position limits is type continuous");
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

ChainDescription parse_urdf_chain(const std::string& xml, const std::string& source,
                                  const UrdfChainOptions& opt) {
  // an unexpanded xacro file may even parse (urdfdom skips the elements it does not know)
  if (const std::string sign = xacro_sign(xml, source); !sign.empty()) {
    fail(source, "", "a URDF robot description (run `" + xacro_command(source) + "` first)",
         "unexpanded xacro (" + sign + ")");
  }
  if (const std::string why = not_a_tree(xml); !why.empty()) {
    fail(source, "", "a URDF robot description (its links a tree)", why);
  }
  // urdfdom reports through console_bridge; its reason becomes part of the one error line
  std::string reason;
  const urdf::ModelInterfaceSharedPtr model = UrdfdomLog::instance().parse(xml, reason);
  if (!model) {
    fail(source, "", "a URDF robot description",
         "text urdfdom cannot parse (urdfdom: " + (reason.empty() ? "no reason given" : reason) + ")");
  }
  const RobotKeys& keys = opt.keys;
  for (const auto* key : {&opt.base, &opt.tip}) {
    if (!model->getLink(*key)) {
      fail(source, key == &opt.base ? keys.base : keys.tip,
           "one of the URDF's links (" + link_list(*model) + ")", "'" + *key + "'");
    }
  }
  // the joints from the tip up to the base
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model->getLink(opt.tip); link->name != opt.base;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      fail(source, keys.base, "an ancestor of " + keys.tip + " '" + opt.tip + "'",
           "'" + opt.base + "' (the tip's root is '" + link->name + "')");
    }
    path.push_back(joint);
    link = model->getLink(joint->parent_link_name);
  }
  std::reverse(path.begin(), path.end());

  // the moving joints, the mimic and the fixed ones on the way
  std::vector<std::string> moving, mimic, fixed;
  const urdf::Joint* first_mimic = nullptr;
  for (const auto& joint : path) {
    const bool moves = joint->type == urdf::Joint::REVOLUTE ||
                       joint->type == urdf::Joint::CONTINUOUS ||
                       joint->type == urdf::Joint::PRISMATIC;
    if (joint->type == urdf::Joint::FIXED) fixed.push_back(joint->name);
    if (!moves) continue;
    moving.push_back(joint->name);
    if (joint->mimic) {
      mimic.push_back(joint->name + " of " + joint->mimic->joint_name);
      if (first_mimic == nullptr) first_mimic = joint.get();
    }
  }
  if (static_cast<int>(moving.size()) > kMaxDof) {
    std::string found = std::to_string(moving.size()) + " (" + joined(moving);
    if (!mimic.empty()) found += "; mimic: " + joined(mimic);
    if (!fixed.empty()) found += "; fixed, not counted: " + joined(fixed);
    fail(source, keys.tip, "at most " + std::to_string(kMaxDof) + " moving joints from base to tip",
         found + ")");
  }
  // a mimic joint is not an independent coordinate: reading it as one would be silently wrong
  if (first_mimic != nullptr) {
    const urdf::JointMimic& m = *first_mimic->mimic;
    fail(source, keys.robot, "", "",
         "joint '" + first_mimic->name +
             "' on the path from base to tip: expected an independent joint, found a mimic of joint '" +
             m.joint_name + "' (q = " + show(m.multiplier) + " q_" + m.joint_name + " + " + show(m.offset) +
             "), which fuzzyforce does not follow: end the chain before it");
  }

  ChainDescription d;
  d.name = model->getName();
  d.task = opt.task;
  d.gravity = opt.gravity;
  d.joint_dynamics = opt.joint_dynamics;
  Transform X;  // the current link's frame in the current body's frame
  BodyInertia* body = nullptr;  // nullptr: still the fixed base
  d.link_radii.push_back(primitive_radius(*model->getLink(opt.base)));
  for (const auto& joint : path) {
    X = X * to_transform(joint->parent_to_joint_origin_transform);
    const urdf::Link& child_link = *model->getLink(joint->child_link_name);
    // a fixed link widens the link before it, a moving joint starts the next
    const double radius = primitive_radius(child_link);
    if (joint->type == urdf::Joint::FIXED) d.link_radii.back() = std::fmax(d.link_radii.back(), radius);
    else d.link_radii.push_back(radius);
    if (const std::string problem = inertial_problem(child_link); !problem.empty()) {
      fail(source, keys.robot, "", "", problem);
    }
    const BodyInertia child = link_inertia(child_link);
    switch (joint->type) {
      case urdf::Joint::FIXED:
        if (body != nullptr) *body = *body + child.transformed(X);
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        ChainJoint j;
        j.name = joint->name;
        j.prismatic = joint->type == urdf::Joint::PRISMATIC;
        j.X_tree = X;
        j.axis = {joint->axis.x, joint->axis.y, joint->axis.z};
        j.body = child;
        if (joint->limits) {
          // a continuous joint has no position limits (urdfdom leaves them 0); its velocity and
          // effort limits stand
          const urdf::JointLimits& l = *joint->limits;
          if (joint->type != urdf::Joint::CONTINUOUS) {
            if (const std::string problem = range_problem(*joint); !problem.empty()) {
              fail(source, keys.robot, "", "", problem);
            }
            j.limits.lower = l.lower;
            j.limits.upper = l.upper;
          }
          if (l.velocity > 0.0) j.limits.velocity = l.velocity;
          if (l.effort > 0.0) j.limits.effort = l.effort;
        }
        if (joint->dynamics) {
          const urdf::JointDynamics& dyn = *joint->dynamics;
          if (!(std::isfinite(dyn.damping) && dyn.damping >= 0.0 && std::isfinite(dyn.friction) &&
                dyn.friction >= 0.0)) {
            fail(source, keys.robot, "", "",
                 "joint '" + joint->name + "': expected <dynamics> damping >= 0 and friction >= 0, found damping = " +
                     show(dyn.damping) + ", friction = " + show(dyn.friction));
          }
          j.damping = dyn.damping;
          j.friction = dyn.friction;
        }
        d.joints.push_back(j);
        body = &d.joints.back().body;
        X = Transform{};
        break;
      }
      default:
        fail(source, keys.robot, "", "",
             "joint '" + joint->name +
                 "' on the path from base to tip: expected revolute, continuous, prismatic or "
                 "fixed, found a floating or planar joint");
    }
  }
  if (d.joints.empty()) {
    fail(source, keys.tip,
         "at least one moving joint between '" + opt.base + "' and '" + opt.tip + "'", "none");
  }
  // the tool centre point and the payload, in the last body's frame
  d.tool = X * opt.tool;
  if (opt.payload) *body = *body + opt.payload->transformed(d.tool);
  return d;
}

ChainDescription read_urdf_chain(const std::string& file, const UrdfChainOptions& options) {
  std::ifstream in(file);
  if (!in) fail(file, options.keys.file, "a readable URDF file", "none");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_urdf_chain(ss.str(), file, options);
}

}  // namespace fuzzyforce
