#pragma once
/// \file robot.hpp
/// Internal to the scenario loader: the robot and plant sections (planar_2link, urdf), read,
/// range-checked and, for a URDF, the chain read and built as make_robot will.

#include <cstddef>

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

}  // namespace fuzzyforce::detail
