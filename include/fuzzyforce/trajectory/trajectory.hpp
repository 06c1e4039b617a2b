#pragma once
/// \file trajectory.hpp
/// Planned end-effector motion r_d(t) with exact first and second derivatives.
///  - circle (paper eq. 21-22): x_d = c_x - R sin(w t + phase), y_d = c_y + R cos(w t + phase)
///  - line: r_d = start + v t
///  - hold: r_d = point

#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce {

/// Position, velocity and acceleration of the reference at one instant (task_dim each).
struct Reference {
  VectorX x;    ///< r_d, m
  VectorX v;    ///< dr_d/dt, m/s
  VectorX a;    ///< d^2 r_d/dt^2, m/s^2
};

class Trajectory {
 public:
  explicit Trajectory(const TrajectorySpec& spec) noexcept : spec_(spec) {}
  /// Fill `ref` at time t (s). noexcept, no heap.
  void evaluate(double t, Reference& ref) const noexcept;
  const TrajectorySpec& spec() const noexcept { return spec_; }

 private:
  TrajectorySpec spec_;
};

/// A Reference sized for a planar task.
Reference make_reference();

}  // namespace fuzzyforce
