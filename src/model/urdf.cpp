#include "fuzzyforce/model/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fuzzyforce/core/error.hpp"

namespace fuzzyforce {

namespace {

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

}  // namespace

Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

ChainDescription parse_urdf_chain(const std::string& xml, const std::string& source,
                                  const UrdfChainOptions& opt) {
  // urdfdom reports through console_bridge on stderr; the one error line is ours (set once: the
  // level is process-wide and parses may run in parallel sweep rows)
  static std::once_flag quiet;
  std::call_once(quiet, [] { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); });
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) fail(source, "", "a URDF robot description", "text urdfdom cannot parse");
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

  ChainDescription d;
  d.name = model->getName();
  d.task = opt.task;
  d.gravity = opt.gravity;
  Transform X;  // the current link's frame in the current body's frame
  BodyInertia* body = nullptr;  // nullptr: still the fixed base
  for (const auto& joint : path) {
    X = X * to_transform(joint->parent_to_joint_origin_transform);
    const BodyInertia child = link_inertia(*model->getLink(joint->child_link_name));
    switch (joint->type) {
      case urdf::Joint::FIXED:
        if (body != nullptr) *body = *body + child.transformed(X);
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        if (static_cast<int>(d.joints.size()) == kMaxDof) {
          fail(source, keys.tip,
               "at most " + std::to_string(kMaxDof) + " moving joints from base to tip", "more");
        }
        ChainJoint j;
        j.name = joint->name;
        j.prismatic = joint->type == urdf::Joint::PRISMATIC;
        j.X_tree = X;
        j.axis = {joint->axis.x, joint->axis.y, joint->axis.z};
        j.body = child;
        if (joint->limits && joint->type != urdf::Joint::CONTINUOUS) {
          const urdf::JointLimits& l = *joint->limits;
          j.limits.lower = l.lower;
          j.limits.upper = l.upper;
          if (l.velocity > 0.0) j.limits.velocity = l.velocity;
          if (l.effort > 0.0) j.limits.effort = l.effort;
          if (!(l.lower < l.upper)) j.limits.lower = -JointLimits::kInf, j.limits.upper = JointLimits::kInf;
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
