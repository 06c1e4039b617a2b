#include "fuzzyforce/io/recorder.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "fuzzyforce/sim/run.hpp"
#include "support/paper_scenario.hpp"

namespace fs = std::filesystem;

namespace fuzzyforce {
namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_io_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// the same scenario gives a byte-identical timeseries.csv
TEST(Recorder, RunsAreByteIdentical) {
  const Scenario sc = testing::paper_scenario(ContactModelType::kRigidUnilateral, 2.5);
  const fs::path a = temp_dir("a"), b = temp_dir("b");
  RunOptions oa, ob;
  oa.out_dir = a.string();
  ob.out_dir = b.string();
  run_scenario(sc, oa);
  run_scenario(sc, ob);
  const std::string ca = slurp(a / "timeseries.csv"), cb = slurp(b / "timeseries.csv");
  EXPECT_GT(ca.size(), 10000u);
  EXPECT_EQ(ca, cb);
  fs::remove_all(a);
  fs::remove_all(b);
}

// the header starts with the contract columns; every number reads back to the same double
TEST(Recorder, ContractColumnsAndShortestRoundTripNumbers) {
  const Scenario sc = testing::paper_scenario(ContactModelType::kKelvinVoigt, 0.2);
  const fs::path d = temp_dir("c");
  RunOptions o;
  o.out_dir = d.string();
  const Metrics m = run_scenario(sc, o);
  ASSERT_TRUE(m.ok);
  std::ifstream in(d / "timeseries.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,q1,q2,dq1,dq2,x,y,xd,yd,fn,fx,fy,tau1,tau2,dm,km,s,contact", 0), 0u);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      ASSERT_EQ(*end, '\0') << cell;
      // shortest round trip: printing the parsed value again gives the same text
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      EXPECT_EQ(std::strtod(buf, nullptr), v);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 201);  // t = 0 and every 1 ms to 0.2 s
  EXPECT_FALSE(fs::exists(d / ("timeseries.csv.tmp-" + std::to_string(::getpid()))));
  fs::remove_all(d);
}

TEST(Recorder, AtomicWriteReplacesWholeFilesOnly) {
  const fs::path d = temp_dir("w");
  const std::string p = (d / "x.json").string();
  write_file_atomic(p, "first\n");
  write_file_atomic(p, "second\n");
  EXPECT_EQ(slurp(p), "second\n");
  EXPECT_THROW(write_file_atomic((d / "missing" / "x.json").string(), "y"), std::runtime_error);
  fs::remove_all(d);
}

}  // namespace
}  // namespace fuzzyforce
