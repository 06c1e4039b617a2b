#pragma once
/// \file card.hpp
/// A robot card: what a URDF chain from `base` to `tip` is, in the numbers a user needs before
/// writing a scenario on it (`fuzzyforce robot FILE --base B --tip T`): its joints and their
/// limits, the mimic joints of the file, the moving mass, the reach, the tip frame's axes at
/// q = 0, warnings, and the reasons a scenario on it would be refused.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fuzzyforce/model/urdf.hpp"

namespace fuzzyforce {

/// Samples of the joint ranges the reach is the largest distance over (the Halton seeds of
/// model/posture.hpp, and q = 0).
inline constexpr int kReachSamples = 4096;

struct RobotCardJoint {
  std::string name;
  std::string type;  ///< revolute, continuous (a revolute joint without position limits), prismatic
  JointLimits limits;
  double damping = 0.0, friction = 0.0;  ///< its <dynamics>
};

struct RobotCard {
  int dof = 0;
  std::vector<RobotCardJoint> joints;  ///< base to tip
  /// every mimic joint of the file, "NAME follows LEADER (q = M q_LEADER + O)" (a chain through
  /// one is refused, so these are off the chain: a tip past one of them would be refused)
  std::vector<std::string> mimic;
  double mass_kg = 0.0;       ///< of the moving bodies (links after the first moving joint)
  double reach_m = 0.0;       ///< largest base-origin-to-tool distance over kReachSamples + 1 postures
  double reach_bound_m = 0.0; ///< an upper bound: the joint offsets' and the tool's lengths summed
  Eigen::Vector3d tip_position = Eigen::Vector3d::Zero();   ///< the tool point at q = 0, m
  Eigen::Matrix3d tip_axes = Eigen::Matrix3d::Identity();   ///< the tool frame at q = 0 (columns x, y, z)
  std::vector<std::string> warnings;  ///< what a scenario on it should know
  std::vector<std::string> refusals;  ///< why any scenario on it would be refused (empty: none)
};

/// The card of the chain `options` pick from `file`; throws what read_urdf_chain and
/// SerialChain throw for a chain that cannot be read.
RobotCard robot_card(const std::string& file, const UrdfChainOptions& options);

}  // namespace fuzzyforce
