#pragma once
/// \file robot.hpp
/// Internal to the scenario loader: the robot and plant sections (planar_2link, urdf), read,
/// range-checked and, for a URDF, the chain read and built as make_robot will.

#include <cstddef>
#include <string>
#include <vector>

#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce::detail {

using namespace fuzzyforce::schema;  // the schema reads of scenario/reader.hpp

/// planar_2link: its links, and the dimension of its task space (the plane), which the points,
/// directions and forces of a planar scenario share.
inline constexpr std::size_t kPlanarLinks = 2;
inline constexpr std::size_t kPlanarTaskDim = 2;

/// The robot section; `dof` becomes the arm's joints (the length of every per-joint list).
/// Throws ScenarioError naming FILE:LINE and the key.
RobotSpec read_robot(const Reader& r, const Field& f, std::size_t& dof);

/// The plant section (paper Remark 3): `robot` with the keys given replaced; a URDF plant's chain
/// must have robot's `dof` joints.
RobotSpec read_plant(const Reader& r, const Field& f, const RobotSpec& robot, std::size_t dof);

/// The joints of a URDF arm's chain as make_robot reads them (names, limits, dynamics); none for
/// planar_2link. Call after read_robot / read_plant, which have refused every bad chain.
std::vector<ChainJoint> urdf_joints(const RobotSpec& spec);

/// initial.q_rest or initial.q (`list`, read as `values`): each value within its joint's
/// position limits (`joints`, of the URDF `file`), else the item's error naming the joint, the
/// value and the range. Nothing to check without joints (planar_2link) or limits (continuous).
void check_joint_ranges(const Reader& r, const Field& list, const std::vector<double>& values,
                        const std::vector<ChainJoint>& joints, const std::string& file);

/// actuators.torque_limits given as a scalar: `urdf`, the effort limits of `joints` (the plant's
/// chain, of the URDF `file`), refused naming the joint without one; anything else (or urdf on a
/// planar_2link arm) is this key's error.
void read_torque_limits(const Reader& r, const Field& f, const std::vector<ChainJoint>& joints,
                        const std::string& file, ActuatorSpec& spec);

}  // namespace fuzzyforce::detail
