/// \file mesh_test.cpp
/// The triangle mesh: distance against brute force over all triangles, sign and distance against
/// closed-form solids (a cube exactly, a tessellated sphere and torus within their tessellation
/// error, the shipped part against its implicit equation), derivatives against central
/// differences, the refusal of meshes that are not watertight, STL reading and writing, no
/// allocation, make_surface with scale and origin. This file: distance and sign; the smooth normal, building
/// and STL in mesh_{normal,build,stl}_test.cpp.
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
#include "geometry/allocations.hpp"
#include "geometry/check3d.hpp"
#include "geometry/meshes.hpp"
#include "support/sanitizers.hpp"

namespace fuzzyforce::mesh_test {
namespace {

// ---- distance and sign
// ---------------------------------------------------------------------------

TEST(MeshDistance, MatchesBruteForceOverAllTriangles) {
  const TriangleMesh ring(torus(0.1, 0.03, 48, 24), Solid::kInside);
  const TriangleMesh part(read_stl(shipped_part()), Solid::kInside);
  for (const TriangleMesh* mesh : {&ring, &part}) {
    std::mt19937_64 rng(kSeed);
    int inside = 0;
    // the part has 76800 triangles: fewer points keep the brute force short
    // (a quarter of them under the sanitizers: tests/support/sanitizers.hpp)
    const int samples = (mesh == &part ? 400 : 1500) / (test::kUnderSanitizers ? 4 : 1);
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

}  // namespace
}  // namespace fuzzyforce::mesh_test
