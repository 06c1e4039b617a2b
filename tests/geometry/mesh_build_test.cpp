/// \file mesh_build_test.cpp
/// Building a mesh: the refusal of meshes that are not watertight, welding, an inside-out mesh
/// turned over.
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

}  // namespace
}  // namespace fuzzyforce::mesh_test
