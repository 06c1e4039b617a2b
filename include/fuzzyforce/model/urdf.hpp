#pragma once
/// \file urdf.hpp
/// A serial chain from a URDF file (read with urdfdom, the ROS parser): the links from `base` to
/// `tip`; revolute, continuous and prismatic joints become the chain's joints, fixed joints are
/// merged into the body before them (their links' inertias added with the parallel-axis
/// theorem; before the first moving joint they belong to the fixed base and are dropped); joint
/// origins (xyz + rpy), axes, limits and inertials (with their own origin and rotated tensor) are
/// taken as written; a link without an inertial is massless. Links off the base-tip path are not
/// part of the chain (as in KDL's Chain). A tool transform from the tip link to the tool centre
/// point and a payload rigidly attached at the tool complete it.

#include <optional>
#include <string>

#include "fuzzyforce/model/serial_chain.hpp"

namespace fuzzyforce {

/// What the scenario (or the command line) adds to the URDF.
struct UrdfChainOptions {
  std::string base;  ///< the fixed link the chain starts from
  std::string tip;   ///< the link the tool is attached to
  TaskKind task = TaskKind::kPosition;
  Transform tool;                       ///< the tool centre point in the tip link's frame
  std::optional<BodyInertia> payload;   ///< in the tool frame
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  RobotKeys keys;  ///< how the messages name the file, the links and the robot
};

/// Read `file`. Throws a SpecError (core/error.hpp; source FILE, subject the key as
/// options.keys name it, e.g. robot.tip) with one line `FILE: KEY: expected ..., found ...`
/// for a missing or unparsable file, an unknown link, a base that is not an ancestor of the tip,
/// an unsupported joint type (floating, planar) on the path, or a chain of more than kMaxDof
/// moving joints; KEY is the name options.keys give the setting (robot.base, ...).
ChainDescription read_urdf_chain(const std::string& file, const UrdfChainOptions& options);
/// The same from the text of a URDF; `source` names it in messages.
ChainDescription parse_urdf_chain(const std::string& xml, const std::string& source,
                                  const UrdfChainOptions& options);

/// A rotation from roll, pitch, yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw);

}  // namespace fuzzyforce
