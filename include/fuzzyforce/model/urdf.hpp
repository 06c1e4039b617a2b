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
  /// the joints' `<dynamics damping friction>` act in the chain (ChainDescription::joint_dynamics)
  bool joint_dynamics = false;
};

/// Read `file`. Throws a SpecError (core/error.hpp; source FILE, subject the key as
/// options.keys name it, e.g. robot.tip) with one line `FILE: KEY: expected ..., found ...`
/// for a missing file; an unexpanded xacro file (named .xacro, or with
/// xacro: elements or attributes; the line gives the `xacro` command); joints whose parent and
/// child links close a loop (named, before urdfdom reads the text); a file urdfdom refuses
/// (urdfdom's own reasons, logged through console_bridge and captured for the call, joined by
/// "; "); an unknown link, a base that is not an ancestor of the tip; more than kMaxDof moving
/// joints from base to tip (counted, named, the mimic and fixed ones among them named); a
/// mimic joint, an unsupported joint type (floating, planar) on the path; a revolute or
/// prismatic joint on the path whose <limit> has lower >= upper (an absent bound reads as 0),
/// a negative <dynamics> damping or friction; a link on the path
/// with a negative mass or an inertia whose principal moments are negative or break the
/// triangle inequality (named as the link). KEY is the name options.keys give the setting
/// (robot.base, ...). Parses are serialized (console_bridge's handler is process-wide).
ChainDescription read_urdf_chain(const std::string& file, const UrdfChainOptions& options);
/// The same from the text of a URDF; `source` names it in messages.
ChainDescription parse_urdf_chain(const std::string& xml, const std::string& source,
                                  const UrdfChainOptions& options);

/// A rotation from roll, pitch, yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw);

}  // namespace fuzzyforce
