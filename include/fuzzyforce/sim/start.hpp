#pragma once
/// \file start.hpp
/// The start posture of a run and the workspace check of its reference, by the multi-start
/// inverse kinematics of model/posture.hpp: a caller (the simulator's start at the reference,
/// a standoff start above it) gets a posture or one error line that says how near the best try
/// came, which joints stopped it at a limit and what to change. And the frame a pose task holds
/// against a surface: the tool's approach axis (robot.tool.approach_axis) along the inward
/// normal.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fuzzyforce/model/posture.hpp"

namespace fuzzyforce {

/// The joints' names of `model` (a URDF chain's; "joint 1", ... for others), for messages.
std::string joint_label(const RobotModel& model, int i);

/// "the best of N starts ... comes within E mm [and A deg]; at a limit there: NAME (upper V),
/// ...", what a search that did not reach found, for a message (for a closed-form model, which
/// has no residual to give, that no posture reaches).
std::string posture_residual(const RobotModel& model, const Posture& p, bool pose);

/// The posture with the tool at `x` (position rows) or, with `R` given, the tool frame at
/// (x, *R) (a pose task), found from `rest` and then the spread seeds. Throws ScenarioError
/// `SOURCE: initial.at: the reference at t = 0, (x) m, is out of reach of the arm[ with the tool
/// along the surface normal]: RESIDUAL; WHAT TO CHANGE` when no start reaches; `other_axis`,
/// when not empty, is an approach axis that does reach, and the line ends `set
/// robot.tool.approach_axis: OTHER`.
VectorQ reach_start(const RobotModel& model, const VectorX& x, const Eigen::Matrix3d* R,
                    bool elbow_positive, const VectorQ& rest, const std::string& source,
                    const std::string& other_axis = {});

/// The values of robot.tool.approach_axis: x, y, z, -x, -y, -z.
const std::vector<std::string>& approach_axes();

/// The rotation Q (det +1, entries 0 and +-1) with Q a = e_z for the tool axis a named `axis`
/// (one of approach_axes(); the identity for z): a tool rotation R_d Q puts a along R_d's z.
Eigen::Matrix3d approach_rotation(const std::string& axis);

/// The frame whose z axis is the unit vector `z` (the inward normal) and whose x axis is `x_ref`
/// made orthogonal to it (any orthogonal axis, chosen deterministically, when x_ref is along z).
Eigen::Matrix3d normal_frame(const Eigen::Vector3d& z, const Eigen::Vector3d& x_ref) noexcept;

}  // namespace fuzzyforce
