// make_surface's errors for a surface read from a file: a SpecError whose subject is
// surface.file, the reader's message (naming the file) or the factory's (the file in its place)
#include "fuzzyforce/geometry/build.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/geometry/mesh.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("ff_build_" + std::to_string(::getpid()) + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

SpecError refusal(const SurfaceSpec& spec) {
  try {
    make_surface(spec);
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no SpecError";
  return SpecError("", "");
}

SurfaceSpec heightfield(const std::string& file) {
  SurfaceSpec s;
  s.type = "heightfield";
  s.file = file;
  s.origin = {0.0, 0.0, 0.0};
  s.spacing = {0.01, 0.01};
  return s;
}

TEST(MakeSurfaceFile, AReadersMessageNamesTheFileItself) {
  const std::string file = write_temp("ragged.csv", "0,0,0\n0,0.001\n");
  const SpecError e = refusal(heightfield(file));
  EXPECT_EQ(e.subject(), "surface.file");
  EXPECT_EQ(e.message(), file +
                             ":2: expected 3 comma-separated heights (as many as the first row, "
                             "line 1), found 2");
  EXPECT_EQ(std::string(e.what()), "surface.file: " + e.message());
  fs::remove(file);
}

TEST(MakeSurfaceFile, AFactorysMessageHasTheFileForTheFactorysName) {
  // a tetrahedron with one face missing (and one twice): read, then refused by make_mesh
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  TriangleSoup open;
  open.triangles = {{o, y, x}, {o, x, z}, {x, y, z}, {x, y, z}};
  const std::string file = write_temp("open.stl", "");
  write_binary_stl(file, open);
  SurfaceSpec s;
  s.type = "mesh";
  s.file = file;
  s.origin = {0.0, 0.0, 0.0};
  try {
    make_mesh(read_stl(file), Solid::kInside);
    ADD_FAILURE() << "make_mesh took an open mesh";
  } catch (const SpecError& factory) {
    EXPECT_EQ(factory.subject(), "make_mesh");
    const SpecError e = refusal(s);
    EXPECT_EQ(e.subject(), "surface.file");
    EXPECT_EQ(e.message(), file + ": " + factory.message());
  }
  fs::remove(file);
}

TEST(MakeSurfaceFile, AnEmptyPathIsSurfaceFilesError) {
  const SpecError e = refusal(heightfield(""));
  EXPECT_EQ(e.subject(), "surface.file");
  EXPECT_STREQ(e.what(), "surface.file: expected a file path, got an empty string");
}

}  // namespace
}  // namespace fuzzyforce
