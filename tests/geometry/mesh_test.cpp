/// \file mesh_test.cpp
/// The triangle mesh: distance against brute force over all triangles, sign and distance against
/// closed-form solids (a cube exactly, a tessellated sphere and torus within their tessellation
/// error, the shipped part against its implicit equation), derivatives against central
/// differences, the refusal of meshes that are not watertight, STL reading and writing, no
/// allocation, make_surface with scale and origin.

#include "fuzzyforce/geometry/mesh.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/build.hpp"
#include "geometry/allocations.hpp"
#include "geometry/check3d.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;
using test::expect_derivatives;
using test::expect_well_formed;
using test::h3;
using test::n3;
using test::query3;
using Tri = std::array<Eigen::Vector3d, 3>;

constexpr std::uint64_t kSeed = 20240613;
constexpr double kPi = std::numbers::pi;

// ---- meshes with a closed form
// -------------------------------------------------------------------

/// Axis-aligned box of half sizes h about c, 12 triangles counter-clockwise from outside.
TriangleSoup box(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  const auto v = [&](int i) {
    return Eigen::Vector3d(c.x() + ((i & 1) ? h.x() : -h.x()), c.y() + ((i & 2) ? h.y() : -h.y()),
                           c.z() + ((i & 4) ? h.z() : -h.z()));
  };
  // each face as a quad counter-clockwise from outside
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  TriangleSoup s;
  for (const auto& q : quads) {
    s.triangles.push_back({v(q[0]), v(q[1]), v(q[2])});
    s.triangles.push_back({v(q[0]), v(q[2]), v(q[3])});
  }
  return s;
}

/// A closed grid surface x(u, v), u in [0, 2 pi) periodic, v in [0, pi] with poles (sphere) or
/// periodic too (torus), as quads split in two, oriented by the caller's parameter order.
TriangleSoup uv_sphere(const Eigen::Vector3d& c, double r, int rings, int segments) {
  const auto at = [&](int i, int j) -> Eigen::Vector3d {
    if (i == 0) return c + Eigen::Vector3d(0, 0, r);
    if (i == rings) return c - Eigen::Vector3d(0, 0, r);
    const double th = kPi * i / rings, ph = 2 * kPi * (j % segments) / segments;
    return c + r * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                   std::cos(th));
  };
  TriangleSoup s;
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i + 1, j), cc = at(i + 1, j + 1), d = at(i, j + 1);
      if (i > 0) s.triangles.push_back({a, b, d});
      if (i < rings - 1) s.triangles.push_back({b, cc, d});
    }
  }
  return s;
}

TriangleSoup torus(double major, double minor, int nu, int nv) {
  const auto at = [&](int i, int j) -> Eigen::Vector3d {
    const double u = 2 * kPi * (i % nu) / nu, v = 2 * kPi * (j % nv) / nv;
    return {(major + minor * std::cos(v)) * std::cos(u),
            (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v)};
  };
  TriangleSoup s;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  }
  return s;
}

/// The L-shaped prism over (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) (scaled by s), 0 < z < h: a concave
/// edge along (s, s, z) and sharp convex ones.
TriangleSoup l_prism(double s, double h) {
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const auto b = [&](int i) { return Eigen::Vector3d(s * xy[i % 6][0], s * xy[i % 6][1], 0.0); };
  const auto t = [&](int i) { return Eigen::Vector3d(s * xy[i % 6][0], s * xy[i % 6][1], h); };
  TriangleSoup out;
  for (int i = 0; i < 6; ++i) {
    out.triangles.push_back({b(i), b(i + 1), t(i + 1)});
    out.triangles.push_back({b(i), t(i + 1), t(i)});
  }
  // the caps as a fan from corner 0 (every fan triangle is inside the L)
  for (int i = 1; i < 5; ++i) {
    out.triangles.push_back({t(0), t(i), t(i + 1)});
    out.triangles.push_back({b(0), b(i + 1), b(i)});
  }
  return out;
}

bool in_l_prism(const Eigen::Vector3d& p, double s, double h) {
  const double x = p.x() / s, y = p.y() / s;
  const bool in_l = (x > 0 && x < 2 && y > 0 && y < 1) || (x > 0 && x < 1 && y > 0 && y < 2);
  return in_l && p.z() > 0 && p.z() < h;
}

double signed_volume(const TriangleSoup& s) {
  double v = 0.0;
  for (const Tri& t : s.triangles) v += t[0].dot(t[1].cross(t[2])) / 6.0;
  return v;
}

// ---- an independent closest point: the plane's foot if inside, else the nearest edge ----------

Eigen::Vector3d on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return a + t * e;
}

Eigen::Vector3d brute_closest_on_triangle(const Eigen::Vector3d& p, const Tri& t) {
  const Eigen::Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0];
  Eigen::Matrix2d G;
  G << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
  const Eigen::Vector2d w = G.inverse() * Eigen::Vector2d(e1.dot(p - t[0]), e2.dot(p - t[0]));
  if (w.x() >= 0 && w.y() >= 0 && w.x() + w.y() <= 1) return t[0] + w.x() * e1 + w.y() * e2;
  Eigen::Vector3d best = on_segment(p, t[0], t[1]);
  for (const Eigen::Vector3d& c : {on_segment(p, t[1], t[2]), on_segment(p, t[2], t[0])}) {
    if ((p - c).norm() < (p - best).norm()) best = c;
  }
  return best;
}

double brute_distance(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& ids : mesh.triangles()) {
    const Tri t{mesh.vertices()[static_cast<std::size_t>(ids[0])],
                mesh.vertices()[static_cast<std::size_t>(ids[1])],
                mesh.vertices()[static_cast<std::size_t>(ids[2])]};
    best = std::min(best, (p - brute_closest_on_triangle(p, t)).norm());
  }
  return best;
}

/// A point of the bounding box grown by `grow` of its size on every side.
Eigen::Vector3d in_box(std::mt19937_64& rng, const TriangleMesh& mesh, double grow) {
  Eigen::Vector3d lo = mesh.vertices()[0], hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d size = hi - lo;
  return lo - grow * size +
         Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).cwiseProduct((1 + 2 * grow) * size);
}

std::string shipped_part() { return std::string(FF_SOURCE_DIR) + "/workpieces/part.stl"; }

/// The shipped part's implicit equation (workpieces/make_part.py): < 0 inside.
double part_implicit(const Eigen::Vector3d& x) {
  const double a = 0.1, b = 0.075, c = 0.04;
  return std::pow(std::abs(x.x() / a), 4) + std::pow(std::abs(x.y() / b), 4) +
         std::pow(std::abs((x.z() - c) / c), 4) - 1.0;
}

// ---- distance and sign
// ---------------------------------------------------------------------------

TEST(MeshDistance, MatchesBruteForceOverAllTriangles) {
  const TriangleMesh ring(torus(0.1, 0.03, 48, 24), Solid::kInside);
  const TriangleMesh part(read_stl(shipped_part()), Solid::kInside);
  for (const TriangleMesh* mesh : {&ring, &part}) {
    std::mt19937_64 rng(kSeed);
    int inside = 0;
    // the part has 76800 triangles: fewer points keep the brute force short
    const int samples = mesh == &part ? 400 : 1500;
    for (int i = 0; i < samples; ++i) {
      // a wide box, and points within a few mm of a random vertex (near the surface)
      Eigen::Vector3d p = in_box(rng, *mesh, 0.3);
      if (i % 2 == 1) {
        const auto& v = mesh->vertices()[rng() % mesh->vertices().size()];
        p = v + 0.004 * (in_box(rng, *mesh, 0.0) - v).normalized();
      }
      const SurfaceQuery q = query3(*mesh, p);
      const double brute = brute_distance(*mesh, p);
      EXPECT_NEAR(std::abs(q.distance), brute, 1e-15 + 1e-13 * brute) << p.transpose();
      const MeshHit hit = mesh->closest(p);
      EXPECT_EQ(hit.distance, std::abs(q.distance));
      EXPECT_EQ(hit.point, Eigen::Vector3d(q.closest.head<3>()));
      expect_well_formed(q, p, 1e-13);
      inside += q.distance > 0.0;
    }
    EXPECT_GT(inside, samples / 15);  // both sides were sampled
  }
}

TEST(MeshDistance, BoxIsExactIncludingEdgesAndCorners) {
  const Eigen::Vector3d c(0.2, -0.1, 0.3), h(0.05, 0.08, 0.03);
  for (Solid solid : {Solid::kInside, Solid::kOutside}) {
    const double side = solid == Solid::kInside ? 1.0 : -1.0;
    const TriangleMesh mesh(box(c, h), solid);
    std::mt19937_64 rng(kSeed + 1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d p =
          c + 2.0 * h.cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      const Eigen::Vector3d a = (p - c).cwiseAbs();
      const Eigen::Vector3d beyond = (a - h).cwiseMax(0.0);
      // the box's signed distance, positive inside
      const bool in = (a - h).maxCoeff() < 0.0;
      const double d = in ? (h - a).minCoeff() : -beyond.norm();
      const SurfaceQuery q = query3(mesh, p);
      EXPECT_NEAR(q.distance, side * d, 1e-15) << p.transpose();
      expect_well_formed(q, p, 1e-14);
      if (!in) {
        // outside: the level sets are the box rounded by |p - c|; H = -(1/delta) times the
        // projector onto the directions orthogonal to the rounded part's flat axes
        const Eigen::Vector3d m = (p - c).cwiseSign().cwiseProduct(beyond);
        const Eigen::Vector3d u = m / m.norm();
        Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - u * u.transpose();
        for (int k = 0; k < 3; ++k) {
          if (beyond[k] == 0.0)
            P -= Eigen::Vector3d::Unit(k) * Eigen::Vector3d::Unit(k).transpose();
        }
        EXPECT_LE((n3(q) - side * u).norm(), 1e-12);
        EXPECT_LE((h3(q) - side * (-1.0 / m.norm()) * P).norm(), 1e-9 / m.norm()) << p.transpose();
      } else {
        EXPECT_EQ(h3(q), Eigen::Matrix3d::Zero());
        EXPECT_EQ(q.curvature, 0.0);
      }
    }
  }
}

TEST(MeshDistance, FineSphereWithinItsTessellationError) {
  const Eigen::Vector3d c(0.1, 0.2, -0.1);
  const double r = 0.08;
  const int rings = 64, segments = 128;
  const TriangleMesh mesh(uv_sphere(c, r, rings, segments), Solid::kInside);
  // vertices are on the sphere, so the mesh lies inside it, at most one triangle's sagitta below:
  // R (1 - cos(alpha)) with alpha the angular circumradius of a grid cell, < pi / rings
  const double sagitta = r * (1.0 - std::cos(kPi / rings));
  std::mt19937_64 rng(kSeed + 2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = c + 2.0 * r * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    const double exact = r - (p - c).norm();
    const SurfaceQuery q = query3(mesh, p);
    // inside the mesh is inside the sphere; outside the sphere, the mesh is at most `sagitta`
    // farther than the sphere
    EXPECT_LE(q.distance, exact + 1e-15) << p.transpose();
    EXPECT_GE(q.distance, exact - sagitta) << p.transpose();
    if (std::abs(exact) > sagitta) EXPECT_EQ(q.distance > 0.0, exact > 0.0) << p.transpose();
    // the normal is the radial direction to within a grid cell's angular size
    if ((p - c).norm() > 0.1 * r) {
      EXPECT_LE((n3(q) - (p - c).normalized()).norm(), 2.0 * kPi / rings) << p.transpose();
    }
  }
  // the volume is the sphere's less the chordal caps
  EXPECT_LT(mesh.volume(), 4.0 / 3.0 * kPi * r * r * r);
  EXPECT_GT(mesh.volume(), 4.0 / 3.0 * kPi * std::pow(r - sagitta, 3));
}

TEST(MeshDistance, TorusAndPartSignsMatchTheirSolids) {
  const double R = 0.1, r = 0.03;
  const int nu = 96, nv = 48;
  const TriangleMesh ring(torus(R, r, nu, nv), Solid::kInside);
  // the grid's chords cut at most R_outer (1 - cos(pi / nu)) + r (1 - cos(pi / nv)) into the tube
  const double ring_error = (R + r) * (1 - std::cos(kPi / nu)) + r * (1 - std::cos(kPi / nv));
  const TriangleMesh part(read_stl(shipped_part()), Solid::kInside);
  std::mt19937_64 rng(kSeed + 3);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p = in_box(rng, ring, 0.2);
    const double tube = std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - r;  // < 0 inside
    const SurfaceQuery q = query3(ring, p);
    EXPECT_LE(std::abs(q.distance + tube), ring_error + 1e-15) << p.transpose();
    if (std::abs(tube) > ring_error) EXPECT_EQ(q.distance > 0.0, tube < 0.0) << p.transpose();
    // the part: its implicit equation decides, away from the chords (2 % of the size)
    const Eigen::Vector3d x = in_box(rng, part, 0.2);
    const double f = part_implicit(x);
    if (std::abs(f) > 0.05) {
      ++checked;
      EXPECT_EQ(query3(part, x).distance > 0.0, f < 0.0) << x.transpose();
    }
  }
  EXPECT_GT(checked, 2000);
}

// sharp edges (a flat tetrahedron) and a concave edge (an L prism), where the face normal alone
// gives the wrong sign and only the pseudo-normals are right, against exact inside tests
TEST(MeshDistance, SignIsExactAtSharpAndConcaveEdges) {
  const Eigen::Vector3d a(0, 0, 0), b(0.1, 0, 0), c(0, 0.1, 0), d(0.03, 0.03, 0.01);
  TriangleSoup tet;
  tet.triangles = {{a, c, b}, {a, b, d}, {b, c, d}, {c, a, d}};
  const TriangleMesh wedge(tet, Solid::kInside);
  const TriangleMesh ell(l_prism(0.05, 0.04), Solid::kInside);
  const auto in_tet = [&](const Eigen::Vector3d& p) {
    Eigen::Matrix3d E;
    E << b - a, c - a, d - a;
    const Eigen::Vector3d w = E.inverse() * (p - a);
    return w.minCoeff() > 0 && w.sum() < 1;
  };
  std::mt19937_64 rng(kSeed + 7);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = in_box(rng, wedge, 0.5);
    const SurfaceQuery q = query3(wedge, p);
    if (std::abs(q.distance) > 1e-12) EXPECT_EQ(q.distance > 0.0, in_tet(p)) << p.transpose();
    const Eigen::Vector3d x = in_box(rng, ell, 0.5);
    const SurfaceQuery r = query3(ell, x);
    if (std::abs(r.distance) > 1e-12) {
      EXPECT_EQ(r.distance > 0.0, in_l_prism(x, 0.05, 0.04)) << x.transpose();
    }
  }
}

TEST(MeshDistance, DerivativesMatchFiniteDifferences) {
  const TriangleMesh ring(torus(0.1, 0.03, 40, 20), Solid::kInside);
  const TriangleMesh cube(box({0, 0, 0}, {0.05, 0.04, 0.03}), Solid::kOutside);
  for (const TriangleMesh* mesh : {&ring, &cube}) {
    std::mt19937_64 rng(kSeed + 4);
    int checked = 0, kinds[3] = {0, 0, 0};
    for (int i = 0; i < 1500; ++i) {
      const Eigen::Vector3d p = in_box(rng, *mesh, 0.3);
      const double h = 1e-7;
      // the Hessian is the closest feature's: compare only where p +- h stay with that feature
      const MeshHit hit = mesh->closest(p);
      bool same = true;
      for (int k = 0; k < 3 && same; ++k) {
        for (double s : {-h, h}) {
          const MeshHit other = mesh->closest(p + s * Eigen::Vector3d::Unit(k));
          same = same && other.triangle == hit.triangle && other.feature == hit.feature &&
                 other.index == hit.index;
        }
      }
      if (!same || hit.distance < 1e-4) continue;
      ++checked;
      ++kinds[static_cast<int>(hit.feature)];
      expect_derivatives(*mesh, p, h, 1e-7, 1e-4);
      const SurfaceQuery q = query3(*mesh, p);
      EXPECT_NEAR(q.curvature, -0.5 * h3(q).trace(), 1e-12 * (1 + h3(q).norm()));
    }
    EXPECT_GT(checked, 1200);
    EXPECT_GT(kinds[0], 50);  // face, edge and vertex regions each checked
    EXPECT_GT(kinds[1], 10);
    EXPECT_GT(kinds[2], 5);
  }
}

TEST(MeshDistance, OnTheSurfaceTheNormalIsThePseudoNormal) {
  const TriangleMesh cube(box({0, 0, 0}, {0.05, 0.04, 0.03}), Solid::kInside);
  // a corner: the angle-weighted mean of three perpendicular faces
  const SurfaceQuery corner = query3(cube, {0.05, 0.04, 0.03});
  EXPECT_EQ(corner.distance, 0.0);
  EXPECT_LE((n3(corner) - Eigen::Vector3d(1, 1, 1).normalized()).norm(), 1e-15);
  EXPECT_TRUE(corner.hessian.allFinite());
  // an edge: the mean of its two faces; a face: its normal
  const SurfaceQuery edge = query3(cube, {0.05, 0.0, 0.03});
  EXPECT_LE((n3(edge) - Eigen::Vector3d(1, 0, 1).normalized()).norm(), 1e-15);
  const SurfaceQuery face = query3(cube, {0.01, 0.02, 0.03});
  EXPECT_LE((n3(face) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(MeshDistance, QueryDoesNotAllocateOrThrowAndRefusesBadPoints) {
  const TriangleMesh part(read_stl(shipped_part()), Solid::kInside);
  SurfaceQuery q;
  const VectorX probe = test::vec3({0.0, 0.0, 0.0});
  static_assert(noexcept(part.query(probe, q)));
  std::mt19937_64 rng(kSeed + 5);
  std::vector<VectorX> points;
  for (int i = 0; i < 200; ++i) points.push_back(test::vec3(in_box(rng, part, 0.5)));
  const long before = test::allocation_count();
  for (const VectorX& p : points) part.query(p, q);
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_EQ(part.dim(), 3);
  EXPECT_STREQ(part.type_name(), "mesh");
  for (const VectorX& bad :
       {VectorX(test::vec3({0.1, std::numeric_limits<double>::infinity(), 0.0})),
        VectorX(VectorX::Zero(2))}) {
    part.query(bad, q);
    EXPECT_TRUE(std::isnan(q.distance));
  }
  part.query(test::vec3({1e9, -1e9, 1e9}), q);
  EXPECT_TRUE(q.closest.allFinite() && q.hessian.allFinite());
  EXPECT_LT(q.distance, 0.0);
}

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

// ---- building ----------------------------------------------------------------------------------

std::string refusal(const TriangleSoup& soup) {
  try {
    TriangleMesh mesh(soup, Solid::kInside);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshBuild, RefusesMeshesThatAreNotWatertight) {
  const TriangleSoup cube = box({0, 0, 0}, {1, 1, 1});
  ASSERT_EQ(refusal(cube), "(no error)");
  struct Case {
    const char* name;
    TriangleSoup soup;
    const char* message;
  };
  std::vector<Case> cases;
  {
    TriangleSoup s = cube;
    s.triangles.pop_back();
    cases.push_back({"open", s,
                     "make_mesh: expected a watertight mesh (every edge shared by exactly two "
                     "triangles), found 3 open edges, the first from "});
  }
  {
    TriangleSoup s = cube;
    s.triangles.push_back(s.triangles[0]);
    cases.push_back({"three on an edge", s, "shared by 3 triangles (1, 10, 13)"});
  }
  {
    TriangleSoup s = cube;
    std::swap(s.triangles[4][1], s.triangles[4][2]);
    cases.push_back({"one flipped", s,
                     "make_mesh: expected consistently oriented triangles (the two triangles of "
                     "an edge traverse it in opposite directions), found triangles "});
  }
  {
    TriangleSoup s = cube;
    const TriangleSoup other = box({2, 2, 2}, {1, 1, 1});  // touches the first at (1, 1, 1)
    s.triangles.insert(s.triangles.end(), other.triangles.begin(), other.triangles.end());
    cases.push_back({"corners touching", s,
                     "make_mesh: expected one fan of triangles around each vertex, found the "
                     "vertex (1, 1, 1) where separate sheets of the surface touch (6 of its 12 "
                     "triangles in one fan)"});
  }
  {
    // a flat tetrahedron: its apex in the base's plane
    const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0.25, 0.25, 0);
    TriangleSoup s;
    s.triangles = {{a, c, b}, {a, b, d}, {b, c, d}, {c, a, d}};
    cases.push_back({"folded", s, "make_mesh: expected a solid of nonzero thickness, found "});
  }
  {
    TriangleSoup s = cube;
    s.triangles[0][2] = 0.5 * (s.triangles[0][0] + s.triangles[0][1]);
    cases.push_back({"collinear", s,
                     "make_mesh: expected triangles of nonzero area, found triangle 1 with "
                     "collinear corners"});
  }
  {
    TriangleSoup s = cube;
    s.triangles.resize(3);
    cases.push_back(
        {"too few", s, "make_mesh: expected a closed mesh of 4 to 2000000 triangles, found 3"});
  }
  {
    TriangleSoup s = cube;
    s.triangles[5][1].x() = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({"nan", s, "make_mesh: expected finite vertex coordinates, found (nan, "});
  }
  for (const Case& c : cases) {
    const std::string message = refusal(c.soup);
    EXPECT_NE(message.find(c.message), std::string::npos) << c.name << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << c.name;
  }
}

TEST(MeshBuild, WeldsCornersAndTurnsAnInsideOutMeshOver) {
  const TriangleSoup cube = box({0.1, 0.2, 0.3}, {0.05, 0.05, 0.05});
  TriangleSoup noisy = cube;
  TriangleSoup inverted = cube;
  std::mt19937_64 rng(kSeed + 6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (Tri& t : noisy.triangles) {
    // 1e-9 m of noise: below the welding tolerance of 1e-7 of the 0.17 m diagonal
    for (Eigen::Vector3d& v : t) v += 1e-9 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  }
  for (Tri& t : inverted.triangles) std::swap(t[1], t[2]);
  ASSERT_LT(signed_volume(inverted), 0.0);
  const TriangleMesh a(cube, Solid::kInside), b(noisy, Solid::kInside), c(inverted, Solid::kInside);
  EXPECT_EQ(a.vertices().size(), 8u);
  EXPECT_EQ(b.vertices().size(), 8u);
  EXPECT_NEAR(c.volume(), 1e-3, 1e-15);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = in_box(rng, a, 0.5);
    EXPECT_EQ(query3(c, p).distance, query3(a, p).distance);
    EXPECT_NEAR(query3(b, p).distance, query3(a, p).distance, 5e-9);
  }
  // a sliver whose corners weld together is dropped
  TriangleSoup sliver = cube;
  sliver.triangles.push_back({cube.triangles[0][0],
                              cube.triangles[0][0] + Eigen::Vector3d(1e-10, 0, 0),
                              cube.triangles[0][1]});
  EXPECT_EQ(TriangleMesh(sliver, Solid::kInside).triangles().size(), 12u);
}

// ---- STL ---------------------------------------------------------------------------------------

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("ff_mesh_test_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string ascii_stl(const TriangleSoup& s) {
  std::string out = "solid test part\n";
  for (const Tri& t : s.triangles) {
    out += "  facet normal 0 0 0\n    outer loop\n";
    for (const Eigen::Vector3d& v : t)
      out += fmt::format("      vertex {} {} {}\n", v.x(), v.y(), v.z());
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid test part\n";
}

std::string stl_error(const std::string& path) {
  try {
    read_stl(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshStl, BinaryAndAsciiReadBack) {
  TempDir dir;
  const TriangleSoup ring = torus(0.1, 0.03, 16, 8);
  write_binary_stl(dir.path("ring.stl"), ring);
  EXPECT_EQ(fs::file_size(dir.path("ring.stl")), 84u + 50u * ring.triangles.size());
  const TriangleSoup binary = read_stl(dir.path("ring.stl"));
  const TriangleSoup ascii = read_stl(dir.write("ring_ascii.stl", ascii_stl(ring)));
  ASSERT_EQ(binary.triangles.size(), ring.triangles.size());
  ASSERT_EQ(ascii.triangles.size(), ring.triangles.size());
  for (std::size_t t = 0; t < ring.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = ring.triangles[t][static_cast<std::size_t>(k)];
      // binary: float32; ASCII: the shortest round-trip text, exact
      EXPECT_LE((binary.triangles[t][static_cast<std::size_t>(k)] - v).norm(), 1e-7 * 0.13);
      EXPECT_EQ(ascii.triangles[t][static_cast<std::size_t>(k)], v);
    }
  }
  // both build the same closed mesh (to float precision)
  const TriangleMesh a(binary, Solid::kInside), b(ascii, Solid::kInside);
  EXPECT_EQ(a.vertices().size(), b.vertices().size());
  EXPECT_NEAR(a.volume(), b.volume(), 1e-6 * b.volume());
  // a binary file whose header starts with "solid" is still binary (its size says so)
  std::string bytes;
  {
    std::ifstream in(dir.path("ring.stl"), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes.replace(0, 5, "solid");
  EXPECT_EQ(read_stl(dir.write("solid_header.stl", bytes)).triangles.size(), ring.triangles.size());
}

TEST(MeshStl, EachProblemIsOneLineWithItsPlace) {
  TempDir dir;
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
      "0\nendloop\nendfacet\n";
  struct Bad {
    std::string text;
    std::string message;  // after the path
  };
  const Bad cases[] = {
      {"solid x\n" + facet + "facet normal 0 0 1\nouter loop\nvertex 0 0 zero\n",
       ":11: expected 'vertex x y z' with 3 finite numbers (m), found 'vertex 0 0 zero'"},
      {"solid x\n" + facet +
           "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 "
           "1 0\nvertex 1 1 0\n",
       ":14: expected 'endloop' after a facet's 3 vertices (triangles only), found 'vertex 1 1 0'"},
      {"solid x\nfacet normal 0 0 1\nloop\n", ":3: expected 'outer loop', found 'loop'"},
      {"solid x\n" + facet,
       ":9: expected 'facet normal nx ny nz' or 'endsolid', found the end of the file"},
      {"solid x\nfacet 0 0 1\n",
       ":2: expected 'facet normal nx ny nz' or 'endsolid', found 'facet 0 0 1'"},
      {"solid x\n" + facet + "vertex 1 1 1\n",
       ":9: expected 'facet normal nx ny nz' or 'endsolid', found 'vertex 1 1 1'"},
      {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n",
       ":4: expected 'vertex x y z' with 3 finite numbers (m), found 'vertex 0 0 nan'"},
      {"not an stl\n",
       ": expected an STL file (binary: 84 + 50 n bytes for its n triangles; ASCII: "
       "starting with 'solid'), found 11 bytes"},
      {std::string(84, '\0') + "x",
       ": expected an STL file (binary: 84 + 50 n bytes for its n "
       "triangles; ASCII: starting with 'solid'), found 85 bytes "
       "whose header declares 0 triangles (84 bytes)"},
  };
  for (const Bad& b : cases) {
    const std::string path = dir.write("bad.stl", b.text);
    const std::string message = stl_error(path);
    EXPECT_EQ(message, path + b.message);
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_EQ(stl_error("/nonexistent/part.stl"),
            "/nonexistent/part.stl: expected an STL file, found a file that cannot be read");
}

TEST(MeshStl, ShippedPartIsTheDocumentedBlock) {
  const TriangleSoup soup = read_stl(shipped_part());
  EXPECT_EQ(soup.triangles.size(), 76800u);  // workpieces/README.md
  EXPECT_GT(signed_volume(soup), 0.0);      // written outward
  const TriangleMesh part(soup, Solid::kInside);
  EXPECT_EQ(part.vertices().size(), 38402u);
  // 8 a b c Gamma(1 + 1/4)^3 / Gamma(1 + 3/4), less the chords
  const double exact = 8 * 0.1 * 0.075 * 0.04 * std::pow(std::tgamma(1.25), 3) / std::tgamma(1.75);
  EXPECT_LT(part.volume(), exact);
  EXPECT_GT(part.volume(), 0.98 * exact);
  for (const Eigen::Vector3d& v : part.vertices()) EXPECT_NEAR(part_implicit(v), 0.0, 1e-5);
}

TEST(MeshStl, MakeSurfaceScalesMovesAndNamesTheFile) {
  TempDir dir;
  const TriangleSoup cube_mm = box({0, 0, 0}, {50, 40, 30});  // a part drawn in millimetres
  SurfaceSpec spec;
  spec.type = "mesh";
  spec.file = dir.path("cube.stl");
  write_binary_stl(spec.file, cube_mm);
  spec.scale = 1e-3;
  spec.origin = {0.5, 0.1, 0.2};
  spec.solid = Solid::kInside;
  const auto surface = make_surface(spec);
  EXPECT_STREQ(surface->type_name(), "mesh");
  // 1 cm above the top face (z = 0.2 + 0.03)
  const SurfaceQuery q = query3(*surface, {0.51, 0.12, 0.24});
  EXPECT_NEAR(q.distance, -0.01, 1e-12);
  EXPECT_LE((n3(q) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);

  TriangleSoup open = cube_mm;
  open.triangles.pop_back();
  write_binary_stl(spec.file, open);
  try {
    make_surface(spec);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("surface.file: " + spec.file +
                                              ": expected a watertight mesh (every edge shared by "
                                              "exactly two triangles), found 3 open edges",
                                          0),
              0u)
        << e.what();
  }
  spec.file = dir.write("bad.stl", "solid x\nfacet 1\n");
  try {
    make_surface(spec);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "surface.file: " + spec.file +
                                         ":2: expected 'facet normal nx ny nz' or 'endsolid', "
                                         "found 'facet 1'");
  }
  spec.scale = 0.0;
  EXPECT_THROW(make_surface(spec), std::invalid_argument);
}

// a file-based surface is built once and shared while its spec and file stay the same
TEST(MeshStl, MakeSurfaceSharesAFileSurfaceUntilSpecOrFileChanges) {
  TempDir dir;
  SurfaceSpec spec;
  spec.type = "mesh";
  spec.file = dir.path("cube.stl");
  spec.solid = Solid::kInside;
  write_binary_stl(spec.file, box({0, 0, 0}, {0.1, 0.1, 0.1}));
  const auto first = make_surface(spec);
  EXPECT_EQ(make_surface(spec).get(), first.get());
  SurfaceSpec scaled = spec;
  scaled.scale = 2.0;
  EXPECT_NE(make_surface(scaled).get(), first.get());
  EXPECT_NEAR(query3(*make_surface(scaled), {0, 0, 0.3}).distance, -0.1, 1e-7);  // float32 coordinates in a binary STL
  SurfaceSpec creased = spec;
  creased.crease_angle = 60.0;
  EXPECT_NE(make_surface(creased).get(), first.get());
  EXPECT_EQ(make_surface(spec).get(), first.get());
  // the same size, other content, a later modification time: read again
  write_binary_stl(spec.file, box({1, 0, 0}, {0.1, 0.1, 0.1}));
  fs::last_write_time(spec.file, fs::last_write_time(spec.file) + std::chrono::seconds(1));
  const auto moved = make_surface(spec);
  EXPECT_NE(moved.get(), first.get());
  EXPECT_NEAR(query3(*moved, {1, 0, 0.3}).distance, -0.2, 1e-7);  // float32 coordinates in a binary STL
  EXPECT_NEAR(query3(*first, {0, 0, 0.3}).distance, -0.2, 1e-7);  // float32 coordinates in a binary STL  // the first is still valid
  // the cache keeps the last kSurfaceCacheSize: older ones are built again
  for (int i = 0; i < kSurfaceCacheSize; ++i) {
    SurfaceSpec other = spec;
    other.scale = 1.0 + 0.1 * (i + 1);
    make_surface(other);
  }
  EXPECT_NE(make_surface(spec).get(), moved.get());
}

}  // namespace
}  // namespace fuzzyforce
