#pragma once
/// \file posture.hpp
/// A joint posture that puts the tool at a point (and, for a pose task, in a rotation): a
/// deterministic multi-start inverse kinematics. The model's own solver (RobotModel's
/// inverse_kinematics_rest, inverse_kinematics_pose) starts first from the rest posture, then
/// from a fixed set of seeds spread over the joint ranges (a Halton sequence, one prime base per
/// joint, in [lower, upper], or [-pi, pi] for a joint without position limits); the first seed
/// that reaches wins (so what reached from the rest posture before still does, unchanged), and
/// when none does the posture of the smallest residual is kept with its residual and the joints
/// at a limit there. Every solution stays within the joint limits (the solvers clamp to them).

#include <Eigen/Core>
#include <vector>

#include "fuzzyforce/model/robot_model.hpp"

namespace fuzzyforce {

/// Seeds after the rest posture (kPostureSeeds + 1 solver starts at most).
inline constexpr int kPostureSeeds = 32;

/// What a multi-start search found.
struct Posture {
  bool reached = false;       ///< a solver start reached the target
  VectorQ q;                  ///< the solution, or the posture of the smallest residual
  int start = -1;             ///< which start: 0 the rest posture, k the k-th seed
  double position_error = 0.0;  ///< m, |p - x(q)| at q
  double angle_error = 0.0;     ///< rad, the angle of R R(q)^T at q (a pose target; else 0)
  std::vector<int> at_limit;    ///< the joints within 1e-6 of a position limit at q
};

/// The i-th seed (i >= 1) spread over `model`'s joint ranges; seed 0 is `rest`. \param[in] rest
/// dim model.dof().
VectorQ posture_seed(const RobotModel& model, const VectorQ& rest, int i);

/// The tool point at `x` (the task's position rows, dim 2 or 3): inverse_kinematics_rest from
/// each start toward `rest` (dim dof), `elbow_positive` as the model reads it; with
/// `toward_rest` false, inverse_kinematics from each start (any solution: a reach check, which
/// need not pay for the pull toward rest).
Posture find_posture(const RobotModel& model, const VectorX& x, bool elbow_positive,
                     const VectorQ& rest, bool toward_rest = true);

/// The tool frame at position p with rotation R (a pose task): inverse_kinematics_pose from
/// each start, pulled toward `rest` (dim dof).
Posture find_posture_pose(const RobotModel& model, const Eigen::Vector3d& p,
                          const Eigen::Matrix3d& R, const VectorQ& rest);

}  // namespace fuzzyforce
