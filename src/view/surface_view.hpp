#pragma once
// The workpiece drawn for the run viewer (src/view/run_view.cpp): its JSON over the region the
// paths cover. Private to the view layer.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "fuzzyforce/geometry/spec.hpp"

namespace fuzzyforce::view::detail {

/// Appends the first n coordinates of p to a JSON list being written.
void append_point(std::string& out, const Eigen::Vector3d& p, int n);

/// The axis-aligned box the paths cover.
struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = Eigen::Vector3d::Constant(-HUGE_VAL);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
  double size() const { return (hi - lo).norm(); }
};

/// The workpiece for drawing: a polyline in 2-D, triangles in 3-D, over `box` widened; a kind the
/// viewer has no drawing of is sampled through its own closest-point query.
std::string surface_json(const SurfaceSpec& s, const Box& box);

}  // namespace fuzzyforce::view::detail
