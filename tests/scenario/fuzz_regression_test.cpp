// Replays every input the fuzzer ever found troublesome (tests/fuzz_regressions/): each must
// load or raise ScenarioError, nothing else.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

TEST(FuzzRegressions, EveryKeptInputLoadsOrFailsCleanly) {
  const std::filesystem::path dir = std::filesystem::path(FF_SOURCE_DIR) / "tests/fuzz_regressions";
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      (void)load_scenario_from_string(ss.str(), entry.path().filename().string());
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << entry.path();
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": unexpected exception " << e.what();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

}  // namespace
}  // namespace fuzzyforce
