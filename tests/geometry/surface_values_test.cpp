/// \file surface_values_test.cpp
/// Circle, line and ellipse: curvature against closed forms, hand-computed values, results that
/// scale with the geometry.
#include "fuzzyforce/geometry/surface.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/surface2d.hpp"

namespace fuzzyforce::surface2d {
namespace {

// (4) curvature against the closed forms
TEST(SurfaceCurvature, CircleIsPlusMinusInverseRadius) {
  for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
    const auto circle = make_circle({-0.3, 0.7}, 0.45, solid);
    std::mt19937_64 rng(kSeed + 3);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < 200; ++i) {
      const SurfaceQuery q = query(*circle, {u(rng), u(rng)});
      EXPECT_DOUBLE_EQ(q.curvature, (solid == Solid::kInside ? 1.0 : -1.0) / 0.45);
    }
  }
}

TEST(SurfaceCurvature, LineIsZero) {
  const auto line = make_line({1.0, 2.0}, {-0.3, 0.4}, Solid::kOutside);
  const SurfaceQuery q = query(*line, {5.0, -7.0});
  EXPECT_EQ(q.curvature, 0.0);
  EXPECT_EQ(q.hessian.norm(), 0.0);
}

TEST(SurfaceCurvature, EllipseMatchesParametricFormula) {
  struct Shape {
    Eigen::Vector2d c, ab;
    double angle;
  };
  const std::vector<Shape> shapes = {{{0.5, -0.25}, {0.6, 0.25}, 0.7},
                                     {{0.0, 0.0}, {0.2, 0.5}, -1.1},
                                     {{1.0, 2.0}, {1.0, 0.01}, 0.3}};
  std::mt19937_64 rng(kSeed + 4);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Shape& s : shapes) {
    const double a = s.ab.x();
    const double b = s.ab.y();
    const double rho_min = std::min(a, b) * std::min(a, b) / std::max(a, b);
    const Eigen::Rotation2Dd rot(s.angle);
    for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
      const double side = solid == Solid::kInside ? 1.0 : -1.0;
      const auto ellipse = make_ellipse(s.c, s.ab, s.angle, solid);
      for (int i = 0; i < 300; ++i) {
        const double t = angle(rng);
        const double st = std::sin(t);
        const double ct = std::cos(t);
        const Eigen::Vector2d on = s.c + rot * Eigen::Vector2d(a * ct, b * st);
        const Eigen::Vector2d n = rot * Eigen::Vector2d(b * ct, a * st).normalized();
        // a small offset along the normal keeps x(t) the closest point on either side
        const Eigen::Vector2d p = on + 0.1 * rho_min * unit(rng) * n;
        const SurfaceQuery q = query(*ellipse, p);
        const double kappa = a * b / std::pow(a * a * st * st + b * b * ct * ct, 1.5);
        EXPECT_NEAR(q.curvature, side * kappa, 1e-10 * kappa) << "t=" << t;
        EXPECT_LE((v2(q.closest) - on).norm(), 1e-12);
        EXPECT_LE((v2(q.normal) - side * n).norm(), 1e-10);
      }
    }
  }
}

// (5) hand-computed values
void expect_query(const SurfaceQuery& q, double d, const Eigen::Vector2d& closest,
                  const Eigen::Vector2d& normal, double kappa, const Eigen::Matrix2d& hessian) {
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(q.distance, d, kTol);
  EXPECT_NEAR(q.closest(0), closest.x(), kTol);
  EXPECT_NEAR(q.closest(1), closest.y(), kTol);
  EXPECT_NEAR(q.normal(0), normal.x(), kTol);
  EXPECT_NEAR(q.normal(1), normal.y(), kTol);
  EXPECT_NEAR(q.tangents(0, 0), -normal.y(), kTol);
  EXPECT_NEAR(q.tangents(1, 0), normal.x(), kTol);
  EXPECT_NEAR(q.curvature, kappa, kTol);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(q.hessian(i, j), hessian(i, j), 1e-10);
  }
}

Eigen::Matrix2d diag(double x, double y) { return Eigen::Vector2d(x, y).asDiagonal(); }

TEST(SurfaceValues, Circle) {
  const auto disc = make_circle({0.8, -0.4}, 0.3, Solid::kInside);
  // on the top of the disc: t = (-1, 0), H = -(1/R) / (1 - 0) t t^T
  expect_query(query(*disc, {0.8, -0.1}), 0.0, {0.8, -0.1}, {0.0, 1.0}, 1.0 / 0.3,
               diag(-1.0 / 0.3, 0.0));
  // 0.1 right of the disc: r = 0.4, H = -(1/r) t t^T with t = (0, 1)
  expect_query(query(*disc, {1.2, -0.4}), -0.1, {1.1, -0.4}, {1.0, 0.0}, 1.0 / 0.3,
               diag(0.0, -2.5));
  // 0.1 inside, below the centre: n = (0, -1), t = (1, 0), H = -(1/0.2) t t^T
  expect_query(query(*disc, {0.8, -0.6}), 0.1, {0.8, -0.7}, {0.0, -1.0}, 1.0 / 0.3,
               diag(-5.0, 0.0));
  // a hole: at r = 0.1 the tool is 0.2 from the wall, n points back to the centre
  const auto hole = make_circle({0.8, -0.4}, 0.3, Solid::kOutside);
  expect_query(query(*hole, {0.8, -0.3}), -0.2, {0.8, -0.1}, {0.0, -1.0}, -1.0 / 0.3,
               diag(10.0, 0.0));
  // 0.1 into the wall of the hole: r = 0.4, H = +(1/r) t t^T
  expect_query(query(*hole, {0.4, -0.4}), 0.1, {0.5, -0.4}, {1.0, 0.0}, -1.0 / 0.3, diag(0.0, 2.5));
}

TEST(SurfaceValues, Line) {
  // the floor y = 1, solid below; the normal's length does not matter
  const auto floor = make_line({0.0, 1.0}, {0.0, 2.0}, Solid::kInside);
  expect_query(query(*floor, {3.0, 1.5}), -0.5, {3.0, 1.0}, {0.0, 1.0}, 0.0, diag(0.0, 0.0));
  expect_query(query(*floor, {-2.0, 0.75}), 0.25, {-2.0, 1.0}, {0.0, 1.0}, 0.0, diag(0.0, 0.0));
  // the same line as a ceiling: solid above, outward normal -normal
  const auto ceiling = make_line({0.0, 1.0}, {0.0, 2.0}, Solid::kOutside);
  expect_query(query(*ceiling, {3.0, 1.5}), 0.5, {3.0, 1.0}, {0.0, -1.0}, 0.0, diag(0.0, 0.0));
  // a 3-4-5 slope through the origin
  const auto slope = make_line({0.0, 0.0}, {3.0, 4.0}, Solid::kInside);
  expect_query(query(*slope, {3.0, 4.0}), -5.0, {0.0, 0.0}, {0.6, 0.8}, 0.0, diag(0.0, 0.0));
}

TEST(SurfaceValues, Ellipse) {
  const auto e = make_ellipse({0.0, 0.0}, {2.0, 1.0}, 0.0, Solid::kInside);
  // past the major vertex: kappa = a / b^2 = 2, H = -2 / (1 + 2 * 1) t t^T, t = (0, 1)
  expect_query(query(*e, {3.0, 0.0}), -1.0, {2.0, 0.0}, {1.0, 0.0}, 2.0, diag(0.0, -2.0 / 3.0));
  // inside below the minor vertex: kappa = b / a^2 = 1/4, H = -(1/4) / (1 - 1/8) t t^T
  expect_query(query(*e, {0.0, 0.5}), 0.5, {0.0, 1.0}, {0.0, 1.0}, 0.25, diag(-2.0 / 7.0, 0.0));
  // on the medial segment at x = 0.5: closest x0 = a * (a x / (a^2 - b^2)) = 2/3,
  // y0 = b sqrt(1 - 1/9), d^2 = (1/6)^2 + 8/9 = 33/36
  const SurfaceQuery q = query(*e, {0.5, 0.0});
  EXPECT_NEAR(q.closest(0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(q.closest(1), std::sqrt(8.0) / 3.0, 1e-15);
  EXPECT_NEAR(q.distance, std::sqrt(33.0) / 6.0, 1e-15);
  // a rotated ellipse: major axis along +y, centre (1, 1)
  const auto r = make_ellipse({1.0, 1.0}, {2.0, 1.0}, kPi / 2.0, Solid::kOutside);
  const SurfaceQuery qr = query(*r, {1.0, 4.0});
  EXPECT_NEAR(qr.distance, 1.0, 1e-12);
  EXPECT_NEAR(qr.closest(0), 1.0, 1e-12);
  EXPECT_NEAR(qr.closest(1), 3.0, 1e-12);
  EXPECT_NEAR(qr.normal(0), 0.0, 1e-12);
  EXPECT_NEAR(qr.normal(1), -1.0, 1e-12);
  EXPECT_NEAR(qr.curvature, -2.0, 1e-12);
}

// (6) degenerate points: deterministic, documented, finite

TEST(SurfaceScale, ResultsScaleWithTheGeometry) {
  const Eigen::Vector2d p(0.37, -0.21);
  for (const double s : {1e-150, 1e-8, 1e8, 1e150}) {
    for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
      const std::vector<std::pair<std::unique_ptr<Surface>, std::unique_ptr<Surface>>> pairs = [&] {
        std::vector<std::pair<std::unique_ptr<Surface>, std::unique_ptr<Surface>>> v;
        v.emplace_back(make_circle({0.1, 0.2}, 0.3, solid),
                       make_circle({0.1 * s, 0.2 * s}, 0.3 * s, solid));
        v.emplace_back(make_ellipse({0.1, 0.2}, {0.6, 0.25}, 0.7, solid),
                       make_ellipse({0.1 * s, 0.2 * s}, {0.6 * s, 0.25 * s}, 0.7, solid));
        v.emplace_back(make_ellipse({0.0, 0.0}, {1.0, 0.01}, -0.2, solid),
                       make_ellipse({0.0, 0.0}, {1.0 * s, 0.01 * s}, -0.2, solid));
        return v;
      }();
      for (const auto& [unit, scaled] : pairs) {
        SCOPED_TRACE(std::string(unit->type_name()) + " s=" + std::to_string(s));
        const SurfaceQuery q1 = query(*unit, p);
        const SurfaceQuery qs = query(*scaled, s * p);
        expect_well_formed(qs);
        EXPECT_NEAR(qs.distance / s, q1.distance, 1e-13);
        EXPECT_LE((v2(qs.closest) / s - v2(q1.closest)).norm(), 1e-13);
        EXPECT_LE((v2(qs.normal) - v2(q1.normal)).norm(), 1e-13);
        EXPECT_NEAR(qs.curvature * s, q1.curvature, 1e-12 * std::abs(q1.curvature));
        EXPECT_LE((Eigen::Matrix2d(qs.hessian) * s - Eigen::Matrix2d(q1.hessian)).norm(),
                  1e-12 * q1.hessian.norm());
      }
    }
  }
}

TEST(SurfaceScale, VeryThinEllipsesStayAccurate) {
  std::mt19937_64 rng(kSeed + 6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const double ratio : {1e4, 1e8, 1e12}) {
    const Eigen::Vector2d ab(1.0, 1.0 / ratio);
    const auto e = make_ellipse({0.0, 0.0}, ab, 0.0, Solid::kInside);
    for (int i = 0; i < 2000; ++i) {
      // boxes of the ellipse's size and of its width, and points near the sharp vertices
      Eigen::Vector2d p(1.5 * unit(rng), 1.5 * ab.y() * unit(rng));
      if (i % 3 == 1) p = Eigen::Vector2d(2.0 * unit(rng), 2.0 * unit(rng));
      if (i % 3 == 2)
        p = Eigen::Vector2d(std::copysign(1.0, unit(rng)) + 1e-6 * unit(rng), 1e-6 * unit(rng));
      const SurfaceQuery q = query(*e, p);
      expect_well_formed(q);
      const double cx = q.closest(0);
      const double cy = q.closest(1) * ratio;
      EXPECT_NEAR(cx * cx + cy * cy - 1.0, 0.0, 1e-12)
          << "ratio " << ratio << " p " << p.transpose();
      EXPECT_NEAR((p - v2(q.closest)).norm(), std::abs(q.distance), 1e-12 * (1.0 + p.norm()));
    }
  }
}

// (7) argument checks

}  // namespace
}  // namespace fuzzyforce::surface2d
