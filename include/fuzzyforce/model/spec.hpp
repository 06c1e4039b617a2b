#pragma once
/// \file spec.hpp
/// robot (and plant): the arm of a scenario, as plain SI values (filled by the scenario loader,
/// turned into a RobotModel by make_robot in model/build.hpp).

#include <optional>
#include <string>
#include <vector>

#include "fuzzyforce/model/serial_chain.hpp"  // TaskKind

namespace fuzzyforce {

/// robot.payload (type urdf): a rigid body held at the tool centre point, in the tool frame.
struct PayloadSpec {
  double mass = 0.0;                           ///< kg, > 0
  std::vector<double> com{0.0, 0.0, 0.0};      ///< m, centre of mass in the tool frame (3 values)
  /// kg m^2, [ixx, iyy, izz, ixy, ixz, iyz] about the centre of mass, tool-frame axes (6 values);
  /// all zero (the default): a point mass, else positive definite with principal moments that
  /// satisfy the triangle inequality.
  std::vector<double> inertia{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};

/// robot: the arm, of one of two types.
///  - `planar_2link` (the default): the paper's arm, in closed form; the lists have one entry per
///    link and gravity lies in the plane (2 values).
///  - `urdf`: any serial chain of a URDF file from `base` to `tip` (model/urdf.hpp), 1 to kMaxDof
///    moving joints; gravity is 3-D (3 values, base frame).
struct RobotSpec {
  std::string type = "planar_2link";
  // planar_2link
  std::vector<double> link_lengths;  ///< m, > 0
  std::vector<double> masses;        ///< kg, > 0
  std::vector<double> com;           ///< distance of each link's centre of mass from its joint, m, >= 0
  std::vector<double> inertias;      ///< inertia of each link about its centre of mass, kg m^2, >= 0
  /// m/s^2, one value per axis of the arm's space: planar_2link [gx, gy] (default [0, -9.81], a
  /// vertical plane); urdf [gx, gy, gz] in the base frame (the loader's default [0, 0, -9.81],
  /// urdf_default_gravity()).
  std::vector<double> gravity{0.0, -9.81};
  // urdf
  std::string file;  ///< the URDF file; the loader resolves it against the scenario's folder
  std::string base;  ///< the fixed link the chain starts from
  std::string tip;   ///< the link the tool is attached to (base must be an ancestor)
  TaskKind task = TaskKind::kPosition;  ///< which tool coordinates the task uses (required key)
  std::vector<double> tool_xyz{0.0, 0.0, 0.0};  ///< m, tool centre point in the tip link's frame
  std::vector<double> tool_rpy{0.0, 0.0, 0.0};  ///< rad, URDF roll-pitch-yaw of the tool frame
  /// robot.tool.approach_axis: the tool axis a pose task holds along the inward surface normal,
  /// one of "x", "y", "z", "-x", "-y", "-z" (the tool frame's own axes)
  std::string approach_axis = "z";
  std::optional<PayloadSpec> payload;           ///< none by default
  /// plant.joint_dynamics: urdf: the URDF's joint damping and Coulomb friction act on this arm
  /// (a plant only; off by default)
  bool joint_dynamics = false;
};

/// The gravity a urdf robot gets when the scenario gives none, m/s^2 (base frame, z up).
inline std::vector<double> urdf_default_gravity() { return {0.0, 0.0, -9.81}; }

}  // namespace fuzzyforce
