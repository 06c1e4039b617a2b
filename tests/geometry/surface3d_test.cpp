/// \file surface3d_test.cpp
/// Plane, sphere and cylinder: every query field against its closed form, derivatives against
/// central differences, the curvature the Hessian implies, the solid side, degenerate points,
/// the documented tangent frames, no allocation, argument checks and make_surface.

#include "fuzzyforce/geometry/surface3d.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/build.hpp"
#include "geometry/allocations.hpp"
#include "geometry/check3d.hpp"

namespace fuzzyforce {
namespace {

using test::expect_derivatives;
using test::expect_well_formed;
using test::h3;
using test::n3;
using test::query3;

constexpr std::uint64_t kSeed = 20240611;

enum class Kind { kPlane, kSphere, kCylinder };

/// A surface and the numbers of its closed form.
struct Case {
  std::string name;
  Kind kind;
  Eigen::Vector3d point;      // plane point, sphere centre, a point of the cylinder's axis
  Eigen::Vector3d direction;  // plane normal, cylinder axis (not normalised)
  double radius = 1.0;
  Solid solid = Solid::kInside;

  std::unique_ptr<Surface> make(Solid s) const {
    switch (kind) {
      case Kind::kPlane:
        return make_plane(point, direction, s);
      case Kind::kSphere:
        return make_sphere(point, radius, s);
      case Kind::kCylinder:
        return make_cylinder(point, direction, radius, s);
    }
    return nullptr;
  }
  std::unique_ptr<Surface> make() const { return make(solid); }
  double side() const { return solid == Solid::kInside ? 1.0 : -1.0; }

  /// The closed form: d, closest, n, curvature, H.
  SurfaceQuery exact(const Eigen::Vector3d& p) const {
    SurfaceQuery q = make_surface_query(3);
    const double s = side();
    Eigen::Vector3d closest, n;
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    if (kind == Kind::kPlane) {
      const Eigen::Vector3d u = direction.normalized();
      q.distance = -s * u.dot(p - point);
      n = s * u;
      closest = p - u * u.dot(p - point);
      q.curvature = 0.0;
    } else if (kind == Kind::kSphere) {
      const double r = (p - point).norm();
      const Eigen::Vector3d e = (p - point) / r;
      q.distance = s * (radius - r);
      n = s * e;
      closest = point + radius * e;
      q.curvature = s / radius;
      H = -(s / r) * (Eigen::Matrix3d::Identity() - e * e.transpose());
    } else {
      const Eigen::Vector3d a = direction.normalized();
      const Eigen::Vector3d v = p - point;
      const Eigen::Vector3d radial = v - a * a.dot(v);
      const double r = radial.norm();
      const Eigen::Vector3d e = radial / r;
      q.distance = s * (radius - r);
      n = s * e;
      closest = point + a * a.dot(v) + radius * e;
      q.curvature = s / (2.0 * radius);
      const Eigen::Vector3d around = a.cross(e);
      H = -(s / r) * around * around.transpose();
    }
    q.closest = test::vec3(closest);
    q.normal = test::vec3(n);
    q.hessian = H;
    return q;
  }

  /// A random point: within one radius of the surface, or within 0.05 radius of it.
  Eigen::Vector3d sample(std::mt19937_64& rng, bool shell) const {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::Vector3d u(unit(rng), unit(rng), unit(rng));
    while (u.norm() < 1e-3) u = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    u.normalize();
    const double off = (shell ? 0.05 : 0.9) * radius * unit(rng);
    if (kind == Kind::kPlane) {
      const Eigen::Vector3d nn = direction.normalized();
      const Eigen::Vector3d tangential = u - nn * nn.dot(u);
      return point + 3.0 * radius * tangential + off * nn;
    }
    if (kind == Kind::kSphere) return point + (radius + off) * u;
    const Eigen::Vector3d a = direction.normalized();
    Eigen::Vector3d radial = u - a * a.dot(u);
    while (radial.norm() < 1e-3) {
      u = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      radial = u - a * a.dot(u);
    }
    return point + 4.0 * radius * unit(rng) * a + (radius + off) * radial.normalized();
  }
};

std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (Solid s : {Solid::kInside, Solid::kOutside}) {
    const std::string side = s == Solid::kInside ? "Inside" : "Outside";
    out.push_back({"TiltedPlane" + side, Kind::kPlane, {0.5, -0.2, 0.1}, {0.3, -0.2, 2.0}, 0.2, s});
    out.push_back({"DownPlane" + side, Kind::kPlane, {0.0, 0.0, 0.3}, {0.0, 0.0, -1.0}, 0.2, s});
    out.push_back({"Sphere" + side, Kind::kSphere, {0.6, 0.1, 0.2}, {}, 0.15, s});
    out.push_back({"SmallSphere" + side, Kind::kSphere, {-1.0, 2.0, 0.5}, {}, 1e-3, s});
    out.push_back({"Cylinder" + side, Kind::kCylinder, {0.5, 0.0, 0.2}, {0.0, 1.0, 0.0}, 0.1, s});
    out.push_back(
        {"SlantCylinder" + side, Kind::kCylinder, {0.1, 0.2, 0.3}, {1.0, -2.0, 0.5}, 0.05, s});
  }
  return out;
}

class Surface3dTest : public ::testing::TestWithParam<Case> {};

TEST_P(Surface3dTest, EveryFieldMatchesTheClosedForm) {
  const Case& c = GetParam();
  const auto surface = c.make();
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p = c.sample(rng, i % 2 == 0);
    const SurfaceQuery q = query3(*surface, p);
    const SurfaceQuery x = c.exact(p);
    const double scale = 1.0 + p.norm();
    expect_well_formed(q, p);
    EXPECT_NEAR(q.distance, x.distance, 1e-14 * scale) << p.transpose();
    EXPECT_LE((q.closest - x.closest).norm(), 1e-14 * scale);
    EXPECT_LE((q.normal - x.normal).norm(), 1e-13);
    EXPECT_NEAR(q.curvature, x.curvature, 1e-12 * std::abs(x.curvature));
    EXPECT_LE((q.hessian - x.hessian).norm(), 1e-12 * (1.0 + x.hessian.norm()));
  }
}

TEST_P(Surface3dTest, DerivativesMatchFiniteDifferences) {
  const Case& c = GetParam();
  const auto surface = c.make();
  std::mt19937_64 rng(kSeed + 1);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p = c.sample(rng, i % 2 == 0);
    SCOPED_TRACE(c.name);
    expect_derivatives(*surface, p, 1e-5 * c.radius, 1e-8, 1e-5);
  }
}

TEST_P(Surface3dTest, CurvatureIsWhatTheHessianImplies) {
  const Case& c = GetParam();
  const auto surface = c.make();
  std::mt19937_64 rng(kSeed + 2);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p = c.sample(rng, i % 2 == 0);
    const SurfaceQuery q = query3(*surface, p);
    EXPECT_NEAR(test::curvature_from_hessian(q), q.curvature, 1e-9 / c.radius) << p.transpose();
  }
}

TEST_P(Surface3dTest, SolidSideFlipsSigns) {
  const Case& c = GetParam();
  const auto in = c.make(Solid::kInside);
  const auto out = c.make(Solid::kOutside);
  std::mt19937_64 rng(kSeed + 3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = c.sample(rng, i % 2 == 0);
    const SurfaceQuery qi = query3(*in, p);
    const SurfaceQuery qo = query3(*out, p);
    EXPECT_EQ(qo.distance, -qi.distance);
    EXPECT_EQ(qo.curvature, -qi.curvature);
    EXPECT_EQ(qo.closest, qi.closest);
    EXPECT_EQ(qo.normal, -qi.normal);
    EXPECT_LE((qo.hessian + qi.hessian).norm(), 1e-15 * qi.hessian.norm());
  }
}

TEST_P(Surface3dTest, QueryDoesNotAllocateOrThrow) {
  const auto surface = GetParam().make();
  SurfaceQuery q;  // not even pre-sized: the bounded types grow in place
  const VectorX p = test::vec3({0.123, -0.456, 0.789});
  static_assert(noexcept(surface->query(p, q)));
  const long before = test::allocation_count();
  for (int i = 0; i < 100; ++i) surface->query(p, q);
  EXPECT_EQ(test::allocation_count(), before);
}

TEST_P(Surface3dTest, WrongSizedPointGivesNan) {
  const auto surface = GetParam().make();
  SurfaceQuery q;
  VectorX p(2);
  p << 0.1, 0.2;
  surface->query(p, q);
  EXPECT_TRUE(std::isnan(q.distance));
  EXPECT_TRUE(q.closest.hasNaN());
  EXPECT_TRUE(q.tangents.hasNaN());
  EXPECT_TRUE(q.hessian.hasNaN());
  EXPECT_EQ(q.hessian.rows(), 3);
}

TEST_P(Surface3dTest, NameAndDimension) {
  const auto surface = GetParam().make();
  EXPECT_EQ(surface->dim(), 3);
  const char* expected = GetParam().kind == Kind::kPlane    ? "plane"
                         : GetParam().kind == Kind::kSphere ? "sphere"
                                                            : "cylinder";
  EXPECT_STREQ(surface->type_name(), expected);
}

INSTANTIATE_TEST_SUITE_P(AllSurfaces, Surface3dTest, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

// ---- degenerate points and the documented frames -----------------------------------------------

TEST(Surface3dDegenerate, SphereCentrePicksPlusX) {
  const Eigen::Vector3d c(0.3, -0.2, 0.1);
  for (Solid s : {Solid::kInside, Solid::kOutside}) {
    const double side = s == Solid::kInside ? 1.0 : -1.0;
    const auto sphere = make_sphere(c, 0.2, s);
    const SurfaceQuery q = query3(*sphere, c);
    EXPECT_EQ(q.distance, side * 0.2);
    EXPECT_EQ(q.closest.head<3>(), c + Eigen::Vector3d(0.2, 0.0, 0.0));
    EXPECT_EQ(n3(q), side * Eigen::Vector3d::UnitX());
    expect_well_formed(q, c);
    // the focal factor r / R is clamped to 1e-6: |H| = (1/R) / 1e-6 on the tangent plane
    EXPECT_NEAR(h3(q).norm(), std::sqrt(2.0) / 0.2 / 1e-6, 1e-6 / 0.2 / 1e-6);
    EXPECT_TRUE(q.hessian.allFinite());
  }
}

TEST(Surface3dDegenerate, CylinderAxisPicksTheDocumentedDirection) {
  // u0: the unit part of +x orthogonal to the axis, or of +y when |a_x| > 0.9
  struct Axis {
    Eigen::Vector3d a, u0;
  };
  const Axis axes[] = {{{0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}},
                       {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}},
                       {{1.0, 1.0, 0.0}, Eigen::Vector3d(0.5, -0.5, 0.0).normalized()}};
  for (const Axis& ax : axes) {
    const Eigen::Vector3d point(0.1, 0.2, 0.3);
    const auto cyl = make_cylinder(point, ax.a, 0.1, Solid::kInside);
    const Eigen::Vector3d on_axis = point + 0.7 * ax.a.normalized();
    const SurfaceQuery q = query3(*cyl, on_axis);
    EXPECT_NEAR(q.distance, 0.1, 1e-15);
    EXPECT_LE((n3(q) - ax.u0).norm(), 1e-15) << ax.a.transpose();
    EXPECT_LE((q.closest.head<3>() - (on_axis + 0.1 * ax.u0)).norm(), 1e-15);
    expect_well_formed(q, on_axis);
    EXPECT_TRUE(q.hessian.allFinite());
  }
}

TEST(Surface3dFrames, DocumentedTangents) {
  // plane facing up: the identity frame; facing down: (x, -y)
  {
    const auto up = make_plane({0, 0, 0}, {0, 0, 2}, Solid::kInside);
    const SurfaceQuery q = query3(*up, {0.3, 0.4, 0.5});
    EXPECT_EQ(Eigen::Vector3d(q.tangents.col(0)), Eigen::Vector3d::UnitX());
    EXPECT_EQ(Eigen::Vector3d(q.tangents.col(1)), Eigen::Vector3d::UnitY());
    const auto down = make_plane({0, 0, 0}, {0, 0, 2}, Solid::kOutside);
    const SurfaceQuery r = query3(*down, {0.3, 0.4, 0.5});
    EXPECT_EQ(Eigen::Vector3d(r.tangents.col(0)), Eigen::Vector3d::UnitX());
    EXPECT_EQ(Eigen::Vector3d(r.tangents.col(1)), -Eigen::Vector3d::UnitY());
  }
  // sphere top: (x, y); cylinder: (a x n, a)
  {
    const auto ball = make_sphere({0, 0, 0}, 1.0, Solid::kInside);
    const SurfaceQuery q = query3(*ball, {0.0, 0.0, 2.0});
    EXPECT_LE((Eigen::Vector3d(q.tangents.col(0)) - Eigen::Vector3d::UnitX()).norm(), 1e-16);
    EXPECT_LE((Eigen::Vector3d(q.tangents.col(1)) - Eigen::Vector3d::UnitY()).norm(), 1e-16);
    const Eigen::Vector3d a = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    const auto cyl = make_cylinder({0, 0, 0}, a, 0.1, Solid::kInside);
    const SurfaceQuery c = query3(*cyl, {0.3, 0.2, 0.1});
    EXPECT_LE((Eigen::Vector3d(c.tangents.col(1)) - a).norm(), 1e-15);
    EXPECT_LE((Eigen::Vector3d(c.tangents.col(0)) - a.cross(n3(c))).norm(), 1e-15);
  }
}

// the sphere's tangents move by O(step) everywhere but near the bottom (n = -z)
TEST(Surface3dFrames, SphereTangentsAreContinuousAwayFromTheBottom) {
  const auto ball = make_sphere({0.1, 0.2, 0.3}, 0.5, Solid::kInside);
  std::mt19937_64 rng(kSeed + 4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kStep = 1e-6;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    if (u.z() < -0.99) continue;
    const Eigen::Vector3d p = Eigen::Vector3d(0.1, 0.2, 0.3) + 0.6 * u;
    const Eigen::Vector3d dp = kStep * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    const SurfaceQuery a = query3(*ball, p);
    const SurfaceQuery b = query3(*ball, p + dp);
    // the frame turns at most like the normal does, times 1 / (1 + n_z) near the bottom
    const double turn = (a.tangents - b.tangents).norm() / (dp.norm() / 0.6);
    worst = std::max(worst, turn * (1.0 + u.z()));
  }
  EXPECT_LT(worst, 10.0);
}

// ---- argument checks and make_surface ----------------------------------------------------------

TEST(Surface3dFactories, RejectBadArguments) {
  const double kNan = std::numeric_limits<double>::quiet_NaN();
  const double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d ok(0.1, 0.2, 0.3);
  const auto bad_solid = static_cast<Solid>(7);
  const std::vector<std::function<void()>> calls = {
      [&] {
        make_plane({kNan, 0, 0}, ok, Solid::kInside);
      },
      [&] {
        make_plane(ok, {0, 0, 0}, Solid::kInside);
      },
      [&] {
        make_plane(ok, {0, kInf, 1}, Solid::kInside);
      },
      [&] { make_plane(ok, ok, bad_solid); },
      [&] {
        make_sphere({0, kInf, 0}, 1.0, Solid::kInside);
      },
      [&] { make_sphere(ok, 0.0, Solid::kInside); },
      [&] { make_sphere(ok, -1.0, Solid::kInside); },
      [&] { make_sphere(ok, kNan, Solid::kInside); },
      [&] { make_sphere(ok, kInf, Solid::kInside); },
      [&] { make_sphere(ok, 1.0, bad_solid); },
      [&] {
        make_cylinder(ok, {0, 0, 0}, 1.0, Solid::kInside);
      },
      [&] {
        make_cylinder(ok, {0, 0, 1}, 0.0, Solid::kInside);
      },
      [&] {
        make_cylinder({0, 0, kNan}, {0, 0, 1}, 1.0, Solid::kInside);
      },
      [&] {
        make_cylinder(ok, {0, 0, 1}, 1.0, bad_solid);
      },
  };
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_THROW(calls[i](), std::invalid_argument) << "call " << i;
  }
  // a huge or tiny direction is normalised without overflow or underflow
  for (double size : {1e308, 1e-300}) {
    const auto plane = make_plane(ok, {size, size, size}, Solid::kInside);
    const SurfaceQuery q = query3(*plane, {1, 1, 1});
    EXPECT_LE((n3(q) - Eigen::Vector3d::Ones().normalized()).norm(), 1e-15) << size;
  }
  try {
    make_cylinder(ok, {0, 0, 0}, 1.0, Solid::kInside);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "make_cylinder: axis must be nonzero (expected a nonzero finite vector, got (0, "
                 "0, 0))");
  }
}

TEST(Surface3dBuild, MakeSurfaceBuildsEachTypeFromItsKeys) {
  SurfaceSpec plane;
  plane.type = "plane";
  plane.point = {0.1, 0.2, 0.3};
  plane.normal = {0.0, 1.0, 1.0};
  plane.solid = Solid::kOutside;
  SurfaceSpec sphere;
  sphere.type = "sphere";
  sphere.center = {0.5, 0.0, 0.2};
  sphere.radius = 0.1;
  SurfaceSpec cylinder;
  cylinder.type = "cylinder";
  cylinder.point = {0.5, 0.0, 0.2};
  cylinder.axis = {1.0, 0.0, 0.0};
  cylinder.radius = 0.05;
  const Eigen::Vector3d p(0.4, 0.3, 0.1);
  const auto check = [&](const SurfaceSpec& spec, const Surface& direct) {
    const auto built = make_surface(spec);
    EXPECT_STREQ(built->type_name(), spec.type.c_str());
    EXPECT_EQ(built->dim(), 3);
    const SurfaceQuery a = query3(*built, p);
    const SurfaceQuery b = query3(direct, p);
    EXPECT_EQ(a.distance, b.distance) << spec.type;
    EXPECT_EQ(a.normal, b.normal) << spec.type;
  };
  check(plane, *make_plane({0.1, 0.2, 0.3}, {0.0, 1.0, 1.0}, Solid::kOutside));
  check(sphere, *make_sphere({0.5, 0.0, 0.2}, 0.1, Solid::kInside));
  check(cylinder, *make_cylinder({0.5, 0.0, 0.2}, {1.0, 0.0, 0.0}, 0.05, Solid::kInside));

  // a planar vector on a 3-D type says which key and how many values
  SurfaceSpec flat = sphere;
  flat.center = {0.5, 0.0};
  try {
    make_surface(flat);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "surface.center: expected 3 values, got 2");
  }
  SurfaceSpec unknown;
  unknown.type = "torus";
  EXPECT_THROW(make_surface(unknown), std::invalid_argument);
}

}  // namespace
}  // namespace fuzzyforce
