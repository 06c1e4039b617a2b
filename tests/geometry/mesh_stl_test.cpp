/// \file mesh_stl_test.cpp
/// STL reading and writing, its one-line errors, the shipped part, make_surface with scale,
/// origin and a shared file surface.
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
#include "support/temp_dir.hpp"
#include "geometry/check3d.hpp"
#include "geometry/meshes.hpp"

namespace fuzzyforce::mesh_test {
namespace {

// ---- STL ---------------------------------------------------------------------------------------

using fuzzyforce::testing::TempDir;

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
}  // namespace fuzzyforce::mesh_test
