#pragma once
/// \file meshes.hpp
/// The meshes of the mesh tests (mesh_*_test.cpp): solids with a closed form (a box, a
/// tessellated sphere and torus, an L-shaped prism), an independent brute-force distance, random
/// points about a mesh and the shipped part's implicit equation.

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
#include "geometry/check3d.hpp"

namespace fuzzyforce::mesh_test {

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
inline TriangleSoup box(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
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
inline TriangleSoup uv_sphere(const Eigen::Vector3d& c, double r, int rings, int segments) {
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

inline TriangleSoup torus(double major, double minor, int nu, int nv) {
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
inline TriangleSoup l_prism(double s, double h) {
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

inline bool in_l_prism(const Eigen::Vector3d& p, double s, double h) {
  const double x = p.x() / s, y = p.y() / s;
  const bool in_l = (x > 0 && x < 2 && y > 0 && y < 1) || (x > 0 && x < 1 && y > 0 && y < 2);
  return in_l && p.z() > 0 && p.z() < h;
}

inline double signed_volume(const TriangleSoup& s) {
  double v = 0.0;
  for (const Tri& t : s.triangles) v += t[0].dot(t[1].cross(t[2])) / 6.0;
  return v;
}

// ---- an independent closest point: the plane's foot if inside, else the nearest edge ----------

inline Eigen::Vector3d on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return a + t * e;
}

inline Eigen::Vector3d brute_closest_on_triangle(const Eigen::Vector3d& p, const Tri& t) {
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

inline double brute_distance(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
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
inline Eigen::Vector3d in_box(std::mt19937_64& rng, const TriangleMesh& mesh, double grow) {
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

inline std::string shipped_part() { return std::string(FF_SOURCE_DIR) + "/workpieces/part.stl"; }

/// The shipped part's implicit equation (workpieces/make_part.py): < 0 inside.
inline double part_implicit(const Eigen::Vector3d& x) {
  const double a = 0.1, b = 0.075, c = 0.04;
  return std::pow(std::abs(x.x() / a), 4) + std::pow(std::abs(x.y() / b), 4) +
         std::pow(std::abs((x.z() - c) / c), 4) - 1.0;
}

}  // namespace fuzzyforce::mesh_test
