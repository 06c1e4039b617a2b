#include "fuzzyforce/model/card.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fuzzyforce/model/posture.hpp"
#include "fuzzyforce/model/serial_chain.hpp"

#include "text.hpp"

namespace fuzzyforce {

namespace {

using model_text::show;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// the mimic joints of the whole file (read_urdf_chain has parsed it already, so urdfdom takes it)
std::vector<std::string> mimic_joints(const std::string& file) {
  std::vector<std::string> out;
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(read_text(file));
  if (!model) return out;
  for (const auto& [name, joint] : model->joints_) {
    if (!joint || !joint->mimic) continue;
    const urdf::JointMimic& m = *joint->mimic;
    out.push_back(name + " follows " + m.joint_name + " (q = " + show(m.multiplier) + " q_" +
                  m.joint_name + " + " + show(m.offset) + ")");
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

RobotCard robot_card(const std::string& file, const UrdfChainOptions& options) {
  const SerialChain arm(read_urdf_chain(file, options), options.keys);
  const ChainDescription& d = arm.description();
  RobotCard card;
  card.dof = arm.dof();
  card.mimic = mimic_joints(file);
  for (const ChainJoint& j : d.joints) {
    RobotCardJoint c;
    c.name = j.name;
    c.type = j.prismatic ? "prismatic" : std::isinf(j.limits.lower) ? "continuous" : "revolute";
    c.limits = j.limits;
    c.damping = j.damping;
    c.friction = j.friction;
    card.joints.push_back(c);
    card.mass_kg += j.body.mass;
  }
  // the reach: sampled (a lower bound of the largest distance), and the lengths summed (an upper
  // bound: each joint moves the rest of the chain by a rotation about its origin or a shift)
  const VectorQ zero = VectorQ::Zero(card.dof);
  for (int i = 0; i <= kReachSamples; ++i) {
    card.reach_m = std::max(card.reach_m, arm.tool_pose(posture_seed(arm, zero, i)).t.norm());
  }
  for (const ChainJoint& j : d.joints) {
    card.reach_bound_m += j.X_tree.t.norm();
    if (j.prismatic) card.reach_bound_m += std::max(std::abs(j.limits.lower), std::abs(j.limits.upper));
  }
  card.reach_bound_m += d.tool.t.norm();
  const Transform tip = arm.tool_pose(zero);
  card.tip_position = tip.t;
  card.tip_axes = tip.R;

  // what a scenario should know, and what would refuse it
  for (const ChainJoint& j : d.joints) {
    if (std::isinf(j.limits.effort)) {
      card.warnings.push_back("joint '" + j.name + "' has no effort limit: actuators.torque_limits: "
                              "urdf would be refused (give a list)");
    }
    if (std::isinf(j.limits.velocity)) {
      card.warnings.push_back("joint '" + j.name + "' has no velocity limit: max_joint_speed_ratio "
                              "leaves it out");
    }
    if (!(j.limits.lower <= 0.0 && 0.0 <= j.limits.upper)) {
      card.warnings.push_back("joint '" + j.name + "': q = 0 is outside its limits [" +
                              show(j.limits.lower) + ", " + show(j.limits.upper) +
                              "]: give initial.q_rest inside them");
    }
  }
  if (card.dof < 6) {
    card.warnings.push_back(std::to_string(card.dof) + " joints: a pose task (6 rows) cannot hold "
                            "every orientation; use task: position, or check the start");
  }
  // the simulator refuses a singular inertia matrix (compute_task_space): a moving joint that
  // carries no mass or inertia about its axis, at q = 0 and over the samples
  RobotData data = make_data(arm);
  for (int i = 0; i <= 64 && card.refusals.empty(); ++i) {
    const VectorQ q = posture_seed(arm, zero, i);
    arm.compute(q, zero, data);
    const Eigen::LLT<MatrixQ> llt(data.M);
    if (llt.info() == Eigen::Success && data.M.diagonal().minCoeff() > 1e-12) continue;
    Eigen::Index k = 0;
    data.M.diagonal().minCoeff(&k);
    card.refusals.push_back("the inertia matrix M(q) is singular (joint '" +
                            d.joints[static_cast<std::size_t>(k)].name +
                            "' moves no mass or inertia about its axis): the simulator refuses "
                            "it; give the links after it an <inertial>");
  }
  return card;
}

}  // namespace fuzzyforce
