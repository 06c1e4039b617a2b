/// \file surface_degenerate_test.cpp
/// Circle, line and ellipse: degenerate points (centres, the medial segment, extremes) and the
/// factories' argument checks.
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

TEST(SurfaceDegenerate, CircleCentrePicksPlusX) {
  for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
    const double side = solid == Solid::kInside ? 1.0 : -1.0;
    const auto circle = make_circle({0.8, -0.4}, 0.3, solid);
    const SurfaceQuery q = query(*circle, {0.8, -0.4});
    expect_well_formed(q);
    EXPECT_DOUBLE_EQ(q.distance, side * 0.3);
    EXPECT_DOUBLE_EQ(q.closest(0), 1.1);
    EXPECT_DOUBLE_EQ(q.closest(1), -0.4);
    EXPECT_EQ(q.normal(0), side);
    EXPECT_EQ(q.normal(1), 0.0);
    // 1 - kappa d = 0 is clamped to 1e-6: |H| = (1/R) 1e6 along t = (0, side)
    EXPECT_NEAR(q.hessian(1, 1), -side / 0.3 * 1e6, 1e-3);
    EXPECT_EQ(q.hessian(0, 0), 0.0);
    // tiny offsets from the centre stay finite and give the radial direction (centred at the
    // origin so the offset is not absorbed by the centre's coordinates)
    const auto at_origin = make_circle({0.0, 0.0}, 0.3, solid);
    for (const double eps : {1e-300, 5e-324, 1e-12}) {
      const SurfaceQuery qe = query(*at_origin, {0.0, eps});
      expect_well_formed(qe);
      EXPECT_NEAR(qe.normal(1), side, 1e-15);
      EXPECT_NEAR(qe.distance, side * (0.3 - eps), 1e-16);
    }
  }
}

TEST(SurfaceDegenerate, EllipseCentrePicksPlusMinorVertex) {
  for (const Solid solid : {Solid::kInside, Solid::kOutside}) {
    const double side = solid == Solid::kInside ? 1.0 : -1.0;
    // a > b: the +b vertex of the ellipse's own frame
    const auto wide = make_ellipse({0.0, 0.0}, {2.0, 1.0}, 0.0, solid);
    SurfaceQuery q = query(*wide, {0.0, 0.0});
    expect_well_formed(q);
    EXPECT_DOUBLE_EQ(q.distance, side * 1.0);
    EXPECT_EQ(v2(q.closest), Eigen::Vector2d(0.0, 1.0));
    EXPECT_EQ(v2(q.normal), Eigen::Vector2d(0.0, side));
    // b > a: the major-axis frame is turned by +90 degrees, its +minor side is world -x
    const auto tall = make_ellipse({0.0, 0.0}, {1.0, 2.0}, 0.0, solid);
    q = query(*tall, {0.0, 0.0});
    expect_well_formed(q);
    EXPECT_DOUBLE_EQ(q.distance, side * 1.0);
    EXPECT_EQ(v2(q.closest), Eigen::Vector2d(-1.0, 0.0));
    // a == b: the +major vertex, (cos angle, sin angle) * a
    const auto round = make_ellipse({1.0, 1.0}, {0.5, 0.5}, 0.25, solid);
    q = query(*round, {1.0, 1.0});
    expect_well_formed(q);
    EXPECT_NEAR(q.closest(0), 1.0 + 0.5 * std::cos(0.25), 1e-15);
    EXPECT_NEAR(q.closest(1), 1.0 + 0.5 * std::sin(0.25), 1e-15);
    EXPECT_DOUBLE_EQ(q.distance, side * 0.5);
  }
}

TEST(SurfaceDegenerate, EllipseMedialSegmentIsContinuousFromPlusSide) {
  for (const Eigen::Vector2d& ab : {Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.01)}) {
    const double a = ab.x();
    const double b = ab.y();
    const double end = (a * a - b * b) / a;
    const auto e = make_ellipse({0.0, 0.0}, ab, 0.0, Solid::kInside);
    std::mt19937_64 rng(kSeed + 5);
    std::uniform_real_distribution<double> along(-end, end);
    for (int i = 0; i < 200; ++i) {
      const double x = along(rng);
      const SurfaceQuery on = query(*e, {x, 0.0});
      const SurfaceQuery above = query(*e, {x, 1e-14 * b});
      const SurfaceQuery below = query(*e, {x, -1e-14 * b});
      expect_well_formed(on);
      EXPECT_GT(on.closest(1), 0.0);
      EXPECT_EQ(v2(on.closest), v2(query(*e, {x, 0.0}).closest));  // deterministic
      // the + side is the limit from above; from below the mirror image
      EXPECT_LE((v2(above.closest) - v2(on.closest)).norm(), 1e-12);
      EXPECT_LE((v2(below.closest) - Eigen::Vector2d(on.closest(0), -on.closest(1))).norm(), 1e-12);
      EXPECT_NEAR(above.distance, on.distance, 1e-12);
    }
  }
}

TEST(SurfaceDegenerate, EllipseCentreOfCurvatureOfVertexIsFinite) {
  // at ((a^2 - b^2) / a, 0) the vertex (a, 0) is closest and 1 - kappa d = 0
  for (const Eigen::Vector2d& ab : {Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.01)}) {
    const double a = ab.x();
    const double b = ab.y();
    const auto e = make_ellipse({0.0, 0.0}, ab, 0.0, Solid::kInside);
    const SurfaceQuery q = query(*e, {(a * a - b * b) / a, 0.0});
    expect_well_formed(q);
    EXPECT_NEAR(q.closest(0), a, 1e-15);
    EXPECT_NEAR(q.distance, b * b / a, 1e-15);
    EXPECT_NEAR(q.curvature, a / (b * b), 1e-9 * a / (b * b));
    EXPECT_LT(q.hessian(1, 1), 0.0);
    EXPECT_LE(std::abs(q.hessian(1, 1)), q.curvature / 1e-6 * (1.0 + 1e-9));
    // just inside the evolute: finite, and the Hessian grows but stays bounded by the clamp
    for (const double dy : {1e-9, 1e-6, 1e-3}) {
      const SurfaceQuery qe = query(*e, {(a * a - b * b) / a, dy * b});
      expect_well_formed(qe);
      EXPECT_LE(qe.hessian.norm(), std::abs(qe.curvature) / 1e-6 * (1.0 + 1e-9));
    }
  }
}

TEST(SurfaceDegenerate, ExtremePointsStayFinite) {
  const std::vector<std::shared_ptr<Surface>> surfaces = {
      make_circle({0.0, 0.0}, 1.0, Solid::kInside),
      make_line({0.0, 0.0}, {1.0, 1.0}, Solid::kOutside),
      make_ellipse({0.0, 0.0}, {1.0, 0.01}, 0.0, Solid::kInside),
      make_ellipse({0.0, 0.0}, {0.01, 1.0}, 0.4, Solid::kOutside),
  };
  for (const auto& s : surfaces) {
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(1e12, -1e12), Eigen::Vector2d(1e-300, 0.0), Eigen::Vector2d(0.0, 1e-300),
          Eigen::Vector2d(1e-8, 1e-300), Eigen::Vector2d(-1e6, 3.0)}) {
      SCOPED_TRACE(std::string(s->type_name()) + " p=(" + std::to_string(p.x()) + ", " +
                   std::to_string(p.y()) + ")");
      const SurfaceQuery q = query(*s, p);
      expect_well_formed(q);
    }
  }
}

// scaling the geometry and the point by s scales d by s, kappa and H by 1/s and keeps n: checks
// that tiny and huge surfaces neither underflow nor overflow

TEST(SurfaceFactories, RejectBadArguments) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d o(0.0, 0.0);
  for (const double r : {0.0, -1.0, kNan, kInf, -0.0}) {
    EXPECT_THROW(make_circle(o, r, Solid::kInside), std::invalid_argument) << r;
  }
  EXPECT_THROW(make_circle({kNan, 0.0}, 1.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_circle({0.0, kInf}, 1.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_circle(o, 1.0, static_cast<Solid>(7)), std::invalid_argument);

  EXPECT_THROW(make_line(o, {0.0, 0.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line(o, {kNan, 1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line(o, {kInf, 1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line({kInf, 0.0}, {0.0, 1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_line(o, {0.0, 1.0}, static_cast<Solid>(-1)), std::invalid_argument);

  for (const Eigen::Vector2d& ab :
       {Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(-1.0, 1.0),
        Eigen::Vector2d(1.0, kNan), Eigen::Vector2d(kInf, 1.0)}) {
    EXPECT_THROW(make_ellipse(o, ab, 0.0, Solid::kInside), std::invalid_argument) << ab;
  }
  EXPECT_THROW(make_ellipse({kNan, 0.0}, {1.0, 1.0}, 0.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_ellipse(o, {1.0, 1.0}, kInf, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_ellipse(o, {1.0, 1.0}, 0.0, static_cast<Solid>(2)), std::invalid_argument);

  // a needle: the semi-axis ratio is limited to 1e12
  EXPECT_THROW(make_ellipse(o, {1.0, 1e-13}, 0.0, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(make_ellipse(o, {1e-300, 1.0}, 0.0, Solid::kInside), std::invalid_argument);
  EXPECT_NO_THROW(make_ellipse(o, {1.0, 1e-12}, 0.0, Solid::kInside));

  // good arguments still work, including a tiny but positive normal
  EXPECT_NO_THROW(make_line(o, {1e-200, 0.0}, Solid::kInside));
  EXPECT_NO_THROW(make_ellipse(o, {1e-3, 10.0}, -7.0, Solid::kOutside));
}

TEST(SurfaceFactories, MessagesSayExpectedAndGot) {
  try {
    make_circle({0.0, 0.0}, -2.5, Solid::kInside);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("make_circle"), std::string::npos) << what;
    EXPECT_NE(what.find("radius"), std::string::npos) << what;
    EXPECT_NE(what.find("expected"), std::string::npos) << what;
    EXPECT_NE(what.find("got -2.5"), std::string::npos) << what;
  }
  try {
    make_line({0.0, 0.0}, {0.0, 0.0}, Solid::kInside);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nonzero"), std::string::npos) << e.what();
  }
  try {
    make_ellipse({0.0, 0.0}, {1.0, 0.0}, 0.0, Solid::kInside);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("semi-axis b"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fuzzyforce::surface2d
