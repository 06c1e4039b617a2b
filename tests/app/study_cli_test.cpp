// `fuzzyforce study unidirectional` end to end: the files it writes, stdout as study.md, one dot
// per cell on stderr, bad input as one error line and exit 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "support/temp_dir.hpp"
#include "support/sanitizers.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string out, err;
};

Result study(const std::string& args, const fs::path& err_file) {
  const std::string cmd = std::string(FF_BINARY_DIR) + "/fuzzyforce study unidirectional " +
                          args + " 2>'" + err_file.string() + "'";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  std::ifstream in(err_file);
  std::stringstream err;
  err << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, err.str()};
}

TEST(StudyCli, UnidirectionalWritesTheCsvAndTheMarkdownItPrints) {
  const fs::path dir = fs::temp_directory_path() / "ff_study_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scenario = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  // the quickest table, on runs of 2.5 s (1 s under the sanitizers: tests/support/sanitizers.hpp)
  const std::string duration = fuzzyforce::test::kUnderSanitizers ? "1.0" : "2.5";
  const Result r = study("--scenario " + scenario + " --only spontaneous --set simulation.duration=" +
                             duration + " --jobs 2 --out '" +
                             (dir / "out").string() + "'",
                         dir / "stderr.txt");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = fuzzyforce::testing::read_text(dir / "out" / "study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 72);  // header + 6 x 6 x 2 cells
  EXPECT_EQ(fuzzyforce::testing::read_text(dir / "out" / "study.md"), r.out);
  EXPECT_NE(r.out.find("one imperfection at a time"), std::string::npos);
  EXPECT_EQ(r.err, std::string(72, '.') + "\n");
  fs::remove_all(dir);
}

TEST(StudyCli, BadOverrideIsOneErrorLineAndExitTwo) {
  const fs::path dir = fs::temp_directory_path() / "ff_study_cli_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Result r = study("--set nonsense --out '" + (dir / "out").string() + "'",
                         dir / "stderr.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(StudyCli, StudyNeedsAStudyName) {
  const fs::path dir = fs::temp_directory_path() / "ff_study_cli_none";
  fs::create_directories(dir);
  const std::string cmd = std::string(FF_BINARY_DIR) + "/fuzzyforce study > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_NE(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0);
  fs::remove_all(dir);
}

}  // namespace
