#pragma once
/// \file disturbance.hpp
/// The external force pulses of a scenario (paper Section 4: 2 N for 0.06 s at t = 2 s) and the
/// actuators' torque saturation: small pure functions of the step. noexcept, no heap.

#include <algorithm>
#include <cmath>
#include <vector>

#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/sim/spec.hpp"

namespace fuzzyforce {

/// The sum of the pulses active at t_dist (start <= t_dist < start + duration), on the end
/// effector, with the outward normal n and the tangent basis T of the closest surface point
/// (the tangent directions use its first column). n has task_dim rows (a pose task's angular
/// rows are zero), T the surface's; the pulses are forces (the angular rows stay zero unless a
/// fixed vector has task_dim components). Writes `out` (task_dim).
inline void disturbance_force(const std::vector<DisturbanceSpec>& pulses, double t_dist,
                              const VectorX& n, const MatrixXT& T, VectorX& out) noexcept {
  out.setZero();
  for (const auto& d : pulses) {
    if (!(t_dist >= d.start && t_dist < d.start + d.duration)) continue;
    switch (d.direction) {
      case DisturbanceDirection::kOutwardNormal:
        out += d.magnitude * n;
        break;
      case DisturbanceDirection::kInwardNormal:
        out -= d.magnitude * n;
        break;
      case DisturbanceDirection::kTangent:
        out.head(T.rows()) += d.magnitude * T.col(0);
        break;
      case DisturbanceDirection::kNormalAngle: {
        const double a = d.angle * M_PI / 180.0;
        if (T.rows() == out.size()) {
          out += d.magnitude * (std::cos(a) * n + std::sin(a) * T.col(0));
        } else {
          out += d.magnitude * std::cos(a) * n;
          out.head(T.rows()) += d.magnitude * std::sin(a) * T.col(0);
        }
        break;
      }
      case DisturbanceDirection::kFixed:
        // a unit vector: the loader normalised it
        for (Eigen::Index i = 0; i < out.size() && i < static_cast<Eigen::Index>(d.vector.size()); ++i) {
          out[i] += d.magnitude * d.vector[static_cast<std::size_t>(i)];
        }
        break;
    }
  }
}

/// Clip each torque to [-limit_i, limit_i]; limits empty: unlimited. True when a limit clipped.
inline bool saturate(const VectorQ& limits, VectorQ& tau) noexcept {
  bool clipped = false;
  for (Eigen::Index i = 0; i < limits.size(); ++i) {
    if (tau[i] > limits[i] || tau[i] < -limits[i]) {
      tau[i] = std::clamp(tau[i], -limits[i], limits[i]);
      clipped = true;
    }
  }
  return clipped;
}

}  // namespace fuzzyforce
