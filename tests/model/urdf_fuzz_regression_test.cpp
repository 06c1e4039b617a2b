// Replays every input the URDF fuzzer (fuzz/urdf_fuzz.cpp) kept, and the hand-written awkward
// ones (tests/fuzz_regressions/urdf/: "BASE TIP" on the first line, then the URDF text): each
// builds a chain whose dynamics are finite at q = dq = 0.3, or is refused with one line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"

namespace fuzzyforce {
namespace {

TEST(UrdfFuzzRegressions, EveryKeptInputBuildsOrIsRefusedInOneLine) {
  const std::filesystem::path dir =
      std::filesystem::path(FF_SOURCE_DIR) / "tests/fuzz_regressions/urdf";
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const std::size_t eol = text.find('\n');
    ASSERT_NE(eol, std::string::npos) << entry.path();
    std::istringstream first(text.substr(0, eol));
    UrdfChainOptions options;
    first >> options.base >> options.tip;
    options.task = TaskKind::kPose;
    try {
      const SerialChain arm(parse_urdf_chain(text.substr(eol + 1), "fuzz.urdf", options));
      const VectorQ q = VectorQ::Constant(arm.dof(), 0.3);
      RobotData d = make_data(arm);
      arm.compute(q, q, d);
      EXPECT_TRUE(d.M.allFinite() && d.c.allFinite() && d.g.allFinite()) << entry.path();
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << entry.path();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 2);
}

}  // namespace
}  // namespace fuzzyforce
