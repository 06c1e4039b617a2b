// Replays every input the workpiece readers' fuzzers (fuzz/stl_fuzz.cpp, fuzz/heightfield_fuzz.cpp)
// kept, and the hand-written awkward ones (tests/fuzz_regressions/stl/, heightfield/): each reads
// and builds a surface, or is refused with one line.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fuzzyforce/geometry/heightfield.hpp"
#include "fuzzyforce/geometry/mesh.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

// each file of tests/fuzz_regressions/SUB through `build`; how many built
template <class Build>
int replay(const std::string& sub, const Build& build, int& replayed) {
  int built = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(FF_SOURCE_DIR) / "tests/fuzz_regressions" / sub)) {
    if (!entry.is_regular_file()) continue;
    try {
      build(entry.path().string());
      ++built;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << entry.path();
    }
    ++replayed;
  }
  return built;
}

TEST(ReaderFuzzRegressions, EveryKeptStlReadsOrIsRefusedInOneLine) {
  int replayed = 0;
  const int built = replay("stl", [](const std::string& path) {
    const auto mesh = make_mesh(read_stl(path), Solid::kInside);
    SurfaceQuery q = make_surface_query(3);
    mesh->query(VectorX::Constant(3, 0.01), q);
    EXPECT_TRUE(std::isfinite(q.distance)) << path;
  }, replayed);
  EXPECT_GE(replayed, 2);
  EXPECT_GE(built, 1);  // the closed tetrahedron
}

TEST(ReaderFuzzRegressions, EveryKeptHeightCsvReadsOrIsRefusedInOneLine) {
  int replayed = 0;
  const int built = replay("heightfield", [](const std::string& path) {
    const auto surface = make_heightfield(read_height_csv(path), Eigen::Vector3d::Zero(),
                                          Eigen::Vector2d(0.01, 0.01), Solid::kInside);
    SurfaceQuery q = make_surface_query(3);
    surface->query(VectorX::Constant(3, 0.005), q);
    EXPECT_TRUE(std::isfinite(q.distance)) << path;
  }, replayed);
  EXPECT_GE(replayed, 2);
  EXPECT_GE(built, 1);  // the 2 x 2 grid
}

}  // namespace
}  // namespace fuzzyforce
