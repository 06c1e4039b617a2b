#pragma once
/// \file surface2d.hpp
/// Helpers of the circle, line and ellipse tests (surface*_test.cpp): points, a query, the checks
/// every 2-D query must pass.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>

#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce::surface2d {

constexpr std::uint64_t kSeed = 20240517;
constexpr double kPi = std::numbers::pi;

inline VectorX vec(double x, double y) {
  VectorX v(2);
  v << x, y;
  return v;
}
inline VectorX vec(const Eigen::Vector2d& p) { return vec(p.x(), p.y()); }
inline Eigen::Vector2d v2(const VectorX& v) { return {v(0), v(1)}; }

inline SurfaceQuery query(const Surface& s, const Eigen::Vector2d& p) {
  SurfaceQuery q;
  s.query(vec(p), q);
  return q;
}

inline bool all_finite(const SurfaceQuery& q) {
  return std::isfinite(q.distance) && std::isfinite(q.curvature) && q.closest.allFinite() &&
         q.normal.allFinite() && q.tangents.allFinite() && q.hessian.allFinite();
}

/// Checks shared by every query: sizes, unit normal, tangent = normal rotated by +90 degrees,
/// symmetric rank-one Hessian along the tangent.
inline void expect_well_formed(const SurfaceQuery& q) {
  ASSERT_EQ(q.closest.size(), 2);
  ASSERT_EQ(q.normal.size(), 2);
  ASSERT_EQ(q.tangents.rows(), 2);
  ASSERT_EQ(q.tangents.cols(), 1);
  ASSERT_EQ(q.hessian.rows(), 2);
  ASSERT_EQ(q.hessian.cols(), 2);
  EXPECT_TRUE(all_finite(q));
  EXPECT_NEAR(q.normal.norm(), 1.0, 1e-14);
  EXPECT_DOUBLE_EQ(q.tangents(0, 0), -q.normal(1));
  EXPECT_DOUBLE_EQ(q.tangents(1, 0), q.normal(0));
  EXPECT_DOUBLE_EQ(q.hessian(0, 1), q.hessian(1, 0));
  const double h = std::max(1.0, q.hessian.norm());
  EXPECT_NEAR((q.hessian * q.normal).norm() / h, 0.0, 1e-14);
}

}  // namespace fuzzyforce::surface2d
