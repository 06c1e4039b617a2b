// scenario surfaces of a 3-D task: plane, sphere, cylinder, heightfield and mesh through a
// scenario in a folder of its own (files relative to it), the shipped workpieces, --set, and every
// new key's one-line errors
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

// a folder with the scenario and, under parts/, copies of the shipped workpieces and bad files;
// removed at the end of the test
class Folder {
 public:
  Folder() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("ff_surface3d_loader_" + std::to_string(rd()));
    fs::create_directories(path_ / "parts" / "a_folder.csv");
    for (const char* part : {"plate.csv", "part.stl"}) {
      fs::copy_file(fs::path(FF_SOURCE_DIR) / "workpieces" / part, path_ / "parts" / part);
    }
    write("parts/ragged.csv", "0,0,0\n0,0.001\n");
    write("parts/word.csv", "0,0\n0,high\n");
    write("parts/bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n");
    // a tetrahedron with one face missing
    write("parts/open.stl",
          "solid open\n"
          "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\n"
          "endfacet\n"
          "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\n"
          "endfacet\n"
          "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\n"
          "endfacet\n"
          "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\n"
          "endfacet\n"
          "endsolid open\n");
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string dir() const { return path_.string(); }
  std::string scenario() const { return (path_ / "scenario.yaml").string(); }

 private:
  fs::path path_;
};

constexpr int kSurfaceLine = 9;  // `surface:` in scenario_text; its first key is on the next line

// a planar scenario whose surface block is `surface` (the loader reads the surface whatever the
// task; the simulator is the one to require task dim == surface dim)
std::string scenario_text(const std::string& surface) {
  return R"(name: surface test
robot:
  type: planar_2link
  link_lengths: [0.6, 0.6]
  masses: [0.1, 0.1]
  com: [0.3, 0.3]
  inertias: [0.3, 0.3]
  gravity: [0.0, -9.81]
surface:
)" + surface +
         R"(contact: {model: kelvin_voigt, stiffness: 1.0e4}
trajectory: {type: hold, point: [0.8, -0.1, 0.1]}
force: {desired: 10.0, max: 12.0, min: 1.0}
controller: {type: impedance, inertia: 1.2, damping: 15.0, stiffness: 60.0}
simulation: {duration: 1.0, dt: 1.0e-4}
)";
}

const char* const kPlane =
    "  type: plane\n  point: [0.5, 0.0, 0.1]\n  normal: [0, 0, 1]\n  solid: inside\n";
const char* const kSphere =
    "  type: sphere\n  center: [0.5, 0.0, 0.1]\n  radius: 0.2\n  solid: outside\n";
const char* const kCylinder =
    "  type: cylinder\n  point: [0.5, 0.0, 0.1]\n  axis: [0, 1, 0]\n  radius: 0.05\n  solid: "
    "inside\n";
const char* const kHeightfield =
    "  type: heightfield\n  file: parts/plate.csv\n  origin: [0.3, -0.2, 0.1]\n"
    "  spacing: [0.005, 0.005]\n  solid: inside\n";
const char* const kMesh =
    "  type: mesh\n  file: parts/part.stl\n  scale: 1.0\n  origin: [0.5, 0.0, 0.0]\n  solid: "
    "inside\n";

Scenario load(const Folder& folder, const std::string& surface,
              const std::vector<Override>& overrides = {}) {
  folder.write("scenario.yaml", scenario_text(surface));
  return load_scenario(folder.scenario(), overrides);
}

std::string error_of(const Folder& folder, const std::string& surface,
                     const std::vector<Override>& overrides = {}) {
  folder.write("scenario.yaml", scenario_text(surface));
  try {
    load_scenario(folder.scenario(), overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception type) ") + e.what();
  }
  return "(no error)";
}

std::string replace_once(std::string text, const std::string& find, const std::string& with) {
  const std::size_t pos = text.find(find);
  EXPECT_NE(pos, std::string::npos) << find;
  if (pos != std::string::npos) text.replace(pos, find.size(), with);
  return text;
}

std::string with_dir(std::string s, const std::string& dir) {
  for (std::size_t pos = s.find("{dir}"); pos != std::string::npos; pos = s.find("{dir}")) {
    s.replace(pos, 5, dir);
  }
  return s;
}

// ---- each type loads and builds ----------------------------------------------------------------

TEST(Surface3dLoader, EachTypeLoadsWithItsKeys) {
  const Folder folder;
  {
    const Scenario s = load(folder, kPlane);
    EXPECT_EQ(s.surface.type, "plane");
    EXPECT_EQ(s.surface.point, (std::vector<double>{0.5, 0.0, 0.1}));
    EXPECT_EQ(s.surface.normal, (std::vector<double>{0.0, 0.0, 1.0}));
    EXPECT_EQ(s.surface.solid, Solid::kInside);
    EXPECT_EQ(make_surface(s.surface)->dim(), 3);
  }
  {
    const Scenario s = load(folder, kSphere);
    EXPECT_EQ(s.surface.type, "sphere");
    EXPECT_EQ(s.surface.center, (std::vector<double>{0.5, 0.0, 0.1}));
    EXPECT_EQ(s.surface.radius, 0.2);
    EXPECT_EQ(s.surface.solid, Solid::kOutside);
  }
  {
    const Scenario s = load(folder, kCylinder);
    EXPECT_EQ(s.surface.type, "cylinder");
    EXPECT_EQ(s.surface.axis, (std::vector<double>{0.0, 1.0, 0.0}));
    EXPECT_EQ(s.surface.radius, 0.05);
  }
  {
    const Scenario s = load(folder, kHeightfield);
    EXPECT_EQ(s.surface.type, "heightfield");
    EXPECT_EQ(s.surface.file, (fs::path(folder.dir()) / "parts" / "plate.csv").string());
    EXPECT_EQ(s.surface.origin, (std::vector<double>{0.3, -0.2, 0.1}));
    EXPECT_EQ(s.surface.spacing, (std::vector<double>{0.005, 0.005}));
    EXPECT_STREQ(make_surface(s.surface)->type_name(), "heightfield");
  }
  {
    const Scenario s = load(folder, kMesh);
    EXPECT_EQ(s.surface.type, "mesh");
    EXPECT_EQ(s.surface.file, (fs::path(folder.dir()) / "parts" / "part.stl").string());
    EXPECT_EQ(s.surface.scale, 1.0);
    EXPECT_EQ(s.surface.origin, (std::vector<double>{0.5, 0.0, 0.0}));
    EXPECT_STREQ(make_surface(s.surface)->type_name(), "mesh");
  }
}

TEST(Surface3dLoader, MeshScaleAndOriginAreOptional) {
  const Folder folder;
  const Scenario s = load(folder, "  type: mesh\n  file: parts/part.stl\n  solid: outside\n");
  EXPECT_EQ(s.surface.scale, 1.0);
  EXPECT_EQ(s.surface.crease_angle, 30.0);
  EXPECT_EQ(load(folder, "  type: mesh\n  file: parts/part.stl\n  solid: inside\n  crease_angle: 180\n")
                .surface.crease_angle,
            180.0);
  EXPECT_EQ(s.surface.origin, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(s.surface.solid, Solid::kOutside);
}

TEST(Surface3dLoader, FilesFromSetAreRelativeToTheScenarioToo) {
  const Folder folder;
  const Scenario s = load(folder, kMesh,
                          {parse_override("surface.file=parts/../parts/part.stl"),
                           parse_override("surface.scale=0.5")});
  EXPECT_EQ(s.surface.file, (fs::path(folder.dir()) / "parts" / "part.stl").string());
  EXPECT_EQ(s.surface.scale, 0.5);
  const std::string abs = (fs::path(folder.dir()) / "parts" / "plate.csv").string();
  EXPECT_EQ(load(folder, kHeightfield, {parse_override("surface.file=" + abs)}).surface.file, abs);
  // a 2-D scenario's surface is untouched
  const Scenario circle =
      load(folder, "  type: circle\n  center: [0.8, -0.4]\n  radius: 0.3\n  solid: inside\n",
           {parse_override("trajectory.point=[0.8, -0.1]")});
  EXPECT_EQ(circle.surface.type, "circle");
  EXPECT_EQ(circle.surface.center, (std::vector<double>{0.8, -0.4}));
  EXPECT_TRUE(circle.surface.file.empty());
}

// ---- bad input: one line, FILE:LINE: key: expected ..., found ...
// --------------------------------

struct Bad {
  const char* name;
  const char* block;    // the surface block the edit applies to
  const char* find;     // replaced once in it
  const char* replace;  // "" deletes; {dir} is the folder
  int line;             // of the message, from the line of `surface:` (1: its first key)
  const char* message;  // the whole line after "SCENARIO:LINE: "; {dir} is the folder
};

const Bad kBad[] = {
    // type
    {"type_typo", kSphere, "type: sphere", "type: spere", 1,
     "surface.type: expected one of circle, line, ellipse, plane, sphere, cylinder, heightfield, "
     "mesh, found 'spere' (did you mean 'sphere'?)"},
    {"sphere_with_axis", kSphere, "  radius: 0.2\n", "  radius: 0.2\n  axis: [0, 0, 1]\n", 4,
     "surface.axis: unknown key, expected one of type, center, radius, solid ('axis' applies to "
     "type cylinder, not sphere)"},
    {"mesh_with_spacing", kMesh, "  scale: 1.0\n", "  spacing: [1, 1]\n", 3,
     "surface.spacing: unknown key, expected one of type, file, scale, origin, solid, crease_angle "
     "('spacing' applies to type heightfield, not mesh)"},
    // plane
    {"plane_point_planar", kPlane, "[0.5, 0.0, 0.1]", "[0.5, 0.0]", 2,
     "surface.point: expected a list of 3 numbers (m), found a list of 2 items"},
    {"plane_point_nan", kPlane, "[0.5, 0.0, 0.1]", "[0.5, .nan, 0.1]", 2,
     "surface.point[1]: expected a finite number (m), found .nan"},
    {"plane_point_missing", kPlane, "  point: [0.5, 0.0, 0.1]\n", "", 1,
     "surface.point: expected a list of 3 numbers (m), found nothing (missing key)"},
    {"plane_normal_zero", kPlane, "[0, 0, 1]", "[0, 0, 0]", 3,
     "surface.normal: expected a nonzero vector [x, y, z], found [0, 0, 0]"},
    {"plane_normal_long", kPlane, "[0, 0, 1]", "[0, 0, 1, 0]", 3,
     "surface.normal: expected a list of 3 numbers, found a list of 4 items"},
    {"plane_normal_missing", kPlane, "  normal: [0, 0, 1]\n", "", 1,
     "surface.normal: expected a list of 3 numbers, found nothing (missing key)"},
    {"plane_solid_missing", kPlane, "  solid: inside\n", "", 1,
     "surface.solid: expected one of inside, outside, found nothing (missing key)"},
    // sphere
    {"sphere_center_planar", kSphere, "[0.5, 0.0, 0.1]", "[0.5, 0.0]", 2,
     "surface.center: expected a list of 3 numbers (m), found a list of 2 items"},
    {"sphere_radius_zero", kSphere, "radius: 0.2", "radius: 0", 3,
     "surface.radius: expected a number > 0 (m), found 0"},
    {"sphere_radius_negative", kSphere, "radius: 0.2", "radius: -0.2", 3,
     "surface.radius: expected a number > 0 (m), found -0.2"},
    {"sphere_radius_missing", kSphere, "  radius: 0.2\n", "", 1,
     "surface.radius: expected a number > 0 (m), found nothing (missing key)"},
    // cylinder
    {"cylinder_axis_zero", kCylinder, "[0, 1, 0]", "[0, 0.0, 0]", 3,
     "surface.axis: expected a nonzero vector [x, y, z], found [0, 0, 0]"},
    {"cylinder_axis_missing", kCylinder, "  axis: [0, 1, 0]\n", "", 1,
     "surface.axis: expected a list of 3 numbers, found nothing (missing key)"},
    {"cylinder_axis_string", kCylinder, "[0, 1, 0]", "up", 3,
     "surface.axis: expected a list of 3 numbers, found 'up'"},
    {"cylinder_radius_inf", kCylinder, "radius: 0.05", "radius: .inf", 4,
     "surface.radius: expected a finite number > 0 (m), found .inf"},
    {"cylinder_point_string", kCylinder, "[0.5, 0.0, 0.1]", "here", 2,
     "surface.point: expected a list of 3 numbers (m), found 'here'"},
    // heightfield
    {"heightfield_file_missing", kHeightfield, "  file: parts/plate.csv\n", "", 1,
     "surface.file: expected the path of a CSV grid of heights (relative to the scenario file's "
     "folder), found nothing (missing key)"},
    {"heightfield_file_no_such", kHeightfield, "parts/plate.csv", "parts/nope.csv", 2,
     "surface.file: expected a CSV grid of heights, found no such file '{dir}/parts/nope.csv'"},
    {"heightfield_file_folder", kHeightfield, "parts/plate.csv", "parts/a_folder.csv", 2,
     "surface.file: expected a CSV grid of heights, found a directory '{dir}/parts/a_folder.csv'"},
    {"heightfield_file_device", kHeightfield, "parts/plate.csv", "/dev/zero", 2,
     "surface.file: expected a CSV grid of heights, found '/dev/zero', which is not a regular "
     "file"},
    {"heightfield_file_list", kHeightfield, "parts/plate.csv", "[a, b]", 2,
     "surface.file: expected the path of a CSV grid of heights (relative to the scenario file's "
     "folder), found a list of 2 items"},
    {"heightfield_file_ragged", kHeightfield, "parts/plate.csv", "parts/ragged.csv", 2,
     "surface.file: {dir}/parts/ragged.csv:2: expected 3 comma-separated heights (as many as the "
     "first row, line 1), found 2"},
    {"heightfield_file_word", kHeightfield, "parts/plate.csv", "parts/word.csv", 2,
     "surface.file: {dir}/parts/word.csv:2: column 2: expected a finite number (a height in m), "
     "found 'high'"},
    {"heightfield_file_stl", kHeightfield, "parts/plate.csv", "parts/bad.stl", 2,
     "surface.file: {dir}/parts/bad.stl:1: column 1: expected a finite number (a height in m), "
     "found 'solid x'"},
    {"heightfield_origin_planar", kHeightfield, "[0.3, -0.2, 0.1]", "[0.3, -0.2]", 3,
     "surface.origin: expected a list of 3 numbers (m), found a list of 2 items"},
    {"heightfield_origin_missing", kHeightfield, "  origin: [0.3, -0.2, 0.1]\n", "", 1,
     "surface.origin: expected a list of 3 numbers (m), found nothing (missing key)"},
    {"heightfield_spacing_one", kHeightfield, "[0.005, 0.005]", "[0.005]", 4,
     "surface.spacing: expected a list of 2 numbers > 0 (m), found a list of 1 item"},
    {"heightfield_spacing_zero", kHeightfield, "[0.005, 0.005]", "[0.005, 0]", 4,
     "surface.spacing[1]: expected a number > 0 (m), found 0"},
    {"heightfield_spacing_negative", kHeightfield, "[0.005, 0.005]", "[-0.005, 0.005]", 4,
     "surface.spacing[0]: expected a number > 0 (m), found -0.005"},
    {"heightfield_spacing_missing", kHeightfield, "  spacing: [0.005, 0.005]\n", "", 1,
     "surface.spacing: expected a list of 2 numbers > 0 (m), found nothing (missing key)"},
    // mesh
    {"mesh_file_missing", kMesh, "  file: parts/part.stl\n", "", 1,
     "surface.file: expected the path of an STL file (relative to the scenario file's folder), "
     "found nothing (missing key)"},
    {"mesh_file_no_such", kMesh, "parts/part.stl", "parts/nope.stl", 2,
     "surface.file: expected an STL file, found no such file '{dir}/parts/nope.stl'"},
    {"mesh_file_bad", kMesh, "parts/part.stl", "parts/bad.stl", 2,
     "surface.file: {dir}/parts/bad.stl:4: expected 'vertex x y z', found 'vertex 0 0'"},
    {"mesh_file_csv", kMesh, "parts/part.stl", "parts/plate.csv", 2,
     "surface.file: {dir}/parts/plate.csv: expected an STL file (binary: 84 + 50 n bytes for its n "
     "triangles; ASCII: starting with 'solid'), found "},
    {"mesh_file_open", kMesh, "parts/part.stl", "parts/open.stl", 2,
     "surface.file: {dir}/parts/open.stl: expected a watertight mesh (every edge shared by "
     "exactly two triangles), found the edge from (0, 1, 0) to (1, 0, 0) shared by 3 triangles "
     "(1, 3, 4)"},
    {"mesh_scale_zero", kMesh, "scale: 1.0", "scale: 0", 3,
     "surface.scale: expected a number > 0 (m per file unit), found 0"},
    {"mesh_scale_string", kMesh, "scale: 1.0", "scale: mm", 3,
     "surface.scale: expected a number > 0 (m per file unit), found 'mm'"},
    {"mesh_crease_zero", kMesh, "scale: 1.0", "scale: 1.0\n  crease_angle: 0", 4,
     "surface.crease_angle: expected a number in (0, 180] (deg), found 0"},
    {"mesh_crease_too_big", kMesh, "scale: 1.0", "scale: 1.0\n  crease_angle: 190", 4,
     "surface.crease_angle: expected a number in (0, 180] (deg), found 190"},
    {"mesh_origin_planar", kMesh, "[0.5, 0.0, 0.0]", "[0.5, 0.0]", 4,
     "surface.origin: expected a list of 3 numbers (m), found a list of 2 items"},
    {"mesh_solid_bad", kMesh, "solid: inside", "solid: hollow", 5,
     "surface.solid: expected one of inside, outside, found 'hollow'"},
};

class Surface3dBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(Surface3dBadInput, IsOneLineAtItsKey) {
  const Bad& b = GetParam();
  const Folder folder;
  const std::string block = replace_once(b.block, b.find, with_dir(b.replace, folder.dir()));
  const std::string error = error_of(folder, block);
  const std::string expected = fmt::format("{}:{}: {}", folder.scenario(), kSurfaceLine + b.line,
                                           with_dir(b.message, folder.dir()));
  // mesh_file_csv: the byte count depends on the shipped file; the rest of the line is exact
  EXPECT_EQ(error.substr(0, expected.size()), expected);
  if (std::string(b.name) != "mesh_file_csv") EXPECT_EQ(error, expected);
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(Keys, Surface3dBadInput, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fuzzyforce
