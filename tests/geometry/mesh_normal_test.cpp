/// \file mesh_normal_test.cpp
/// The mesh's smooth normal: the face normal across creases, continuous where the gradient
/// normal jumps, the crease angle checked.
#include "fuzzyforce/geometry/mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/build.hpp"
#include "geometry/check3d.hpp"
#include "geometry/meshes.hpp"

namespace fuzzyforce::mesh_test {
namespace {

// ---- the smooth normal --------------------------------------------------------------------------

Eigen::Vector3d smooth3(const SurfaceQuery& q) { return q.smooth_normal.head<3>(); }

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The shipped part's outward unit normal, the gradient of its implicit equation.
Eigen::Vector3d part_normal(const Eigen::Vector3d& x) {
  const double a = 0.1, b = 0.075, c = 0.04;
  return Eigen::Vector3d(std::pow(x.x() / a, 3) / a, std::pow(x.y() / b, 3) / b,
                         std::pow((x.z() - c) / c, 3) / c)
      .normalized();
}

/// The height of the shipped part's top above (x, y).
double part_top(double x, double y) {
  const double a = 0.1, b = 0.075, c = 0.04;
  return c + c * std::pow(1.0 - std::pow(x / a, 4) - std::pow(y / b, 4), 0.25);
}

// every edge of a box is a crease (90 degrees > 30): the smooth normal is the face normal of the
// closest triangle, on both sides; with no crease (180 degrees) it leans toward the corners
TEST(MeshSmoothNormal, IsTheFaceNormalOnABoxWhoseEdgesAreCreases) {
  const Eigen::Vector3d c(0.2, -0.1, 0.3), h(0.05, 0.08, 0.03);
  for (Solid solid : {Solid::kInside, Solid::kOutside}) {
    const double side = solid == Solid::kInside ? 1.0 : -1.0;
    const TriangleMesh mesh(box(c, h), solid);
    EXPECT_TRUE(mesh.has_smooth_normal());
    std::mt19937_64 rng(kSeed + 20);
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector3d p = in_box(rng, mesh, 0.5);
      const SurfaceQuery q = query3(mesh, p);
      const std::array<int, 3>& tri = mesh.triangles()[static_cast<std::size_t>(mesh.closest(p).triangle)];
      const Eigen::Vector3d& a = mesh.vertices()[static_cast<std::size_t>(tri[0])];
      const Eigen::Vector3d face = (mesh.vertices()[static_cast<std::size_t>(tri[1])] - a)
                                       .cross(mesh.vertices()[static_cast<std::size_t>(tri[2])] - a)
                                       .normalized();
      EXPECT_LE((smooth3(q) - side * face).norm(), 1e-15) << p.transpose();
      EXPECT_NEAR(smooth3(q).norm(), 1.0, 1e-15);
    }
  }
  // a quarter of the way across the top face, 1 mm inside: with no crease the corners' diagonal
  // normals tilt it by tens of degrees
  const TriangleMesh round(box(c, h), Solid::kInside, 1.0, Eigen::Vector3d::Zero(), kPi);
  const Eigen::Vector3d p = c + Eigen::Vector3d(0.5 * h.x(), 0.25 * h.y(), h.z() - 1e-3);
  EXPECT_GT(angle(smooth3(query3(round, p)), Eigen::Vector3d::UnitZ()), 10.0 * kPi / 180.0);
  EXPECT_LE((n3(query3(round, p)) - Eigen::Vector3d::UnitZ()).norm(), 1e-13);  // d is unchanged
}

// Along the shipped contour's region, 1 mm inside the part (a tool pressed at 10 N into
// k_e = 1e4 N/m): the gradient normal jumps by a facet's dihedral angle each time the closest point
// crosses an edge (the medial axis inside a convex edge); the smooth normal does not jump, and it
// is closer to the part's true normal than the facets'
TEST(MeshSmoothNormal, IsContinuousWhereTheGradientNormalJumpsOnTheShippedPart) {
  const TriangleMesh part(read_stl(shipped_part()), Solid::kInside);
  const int steps = 20000;
  const Eigen::Vector2d from(-0.05, -0.04), to(0.05, 0.04);
  Eigen::Vector3d last_n, last_s;
  double jump_n = 0.0, jump_s = 0.0, error_n = 0.0, error_s = 0.0;
  int jumps = 0;
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d xy = from + (to - from) * (static_cast<double>(i) / steps);
    const Eigen::Vector3d p(xy.x(), xy.y(), part_top(xy.x(), xy.y()) - 1e-3);
    const SurfaceQuery q = query3(part, p);
    const Eigen::Vector3d n = n3(q), s = smooth3(q);
    const Eigen::Vector3d truth = part_normal(Eigen::Vector3d(q.closest.head<3>()));
    error_n = std::max(error_n, angle(n, truth));
    error_s = std::max(error_s, angle(s, truth));
    if (i > 0) {
      const double dn = angle(n, last_n);
      jump_n = std::max(jump_n, dn);
      jumps += dn > 0.1 * kPi / 180.0;
      jump_s = std::max(jump_s, angle(s, last_s));
    }
    last_n = n;
    last_s = s;
  }
  std::printf("along 0.128 m in %d steps: the gradient normal jumps %d times (largest %.4f deg), "
              "the smooth normal's largest step %.6f deg; worst angle to the part's normal: "
              "gradient %.4f deg, smooth %.4f deg\n",
              steps, jumps, jump_n * 180.0 / kPi, jump_s * 180.0 / kPi, error_n * 180.0 / kPi,
              error_s * 180.0 / kPi);
  EXPECT_GT(jumps, 10);
  EXPECT_GT(jump_n, 0.25 * kPi / 180.0);  // 0.45 deg measured
  EXPECT_LT(jump_s, 0.03 * jump_n);       // 1.1 %: the closest point's jump across the medial axis
  EXPECT_LT(error_s, 0.25 * error_n);
}

TEST(MeshSmoothNormal, RefusesACreaseAngleOutsideZeroToPi) {
  for (const double bad : {0.0, -0.1, 3.2, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      const TriangleMesh mesh(box({0, 0, 0}, {1, 1, 1}), Solid::kInside, 1.0,
                              Eigen::Vector3d::Zero(), bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                fmt::format("make_mesh: expected a crease angle in (0, pi] rad, found {}", bad));
    }
  }
}

}  // namespace
}  // namespace fuzzyforce::mesh_test
