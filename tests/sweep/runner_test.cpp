#include "fuzzyforce/sweep/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/results.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

const std::string kFuzzy = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
const std::string kImpedance = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";

std::string tmp_dir(const std::string& name) {
  const fs::path p = fs::path(FF_BINARY_DIR) / "test-sweep" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// 2 controllers x 2 stiffnesses x 3 random pulses = 12 short runs
SweepSpec small_sweep() {
  return load_sweep_from_string(
      "base: " + kFuzzy + "\n" +
          "set: {simulation.duration: 2.5}\n"
          "axes:\n"
          "  - key: controller.type\n"
          "    values: [impedance, fuzzy_unidirectional]\n"
          "    with: {impedance: {base: " +
          kImpedance +
          "}}\n"
          "  - {key: contact.stiffness, values: [1e4, 3e4]}\n"
          "random:\n"
          "  count: 3\n"
          "  seed: 11\n"
          "  draws:\n"
          "    - {key: 'disturbances[0].start', uniform: [1.0, 1.5]}\n"
          "    - {key: 'disturbances[0].magnitude', uniform: [0.0, 3.0]}\n",
      "small.yaml");
}

SweepOptions quiet(const std::string& out, int jobs) {
  SweepOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.plot = false;
  o.progress = ProgressStyle::kNone;
  return o;
}

TEST(SweepRun, SameFileForAnyNumberOfJobs) {
  const SweepSpec s = small_sweep();
  const std::string a = tmp_dir("jobs1"), b = tmp_dir("jobs2"), c = tmp_dir("jobs3");
  const SweepSummary r1 = run_sweep(s, quiet(a, 1));
  run_sweep(s, quiet(b, 2));
  run_sweep(s, quiet(c, 3));
  EXPECT_EQ(r1.done_now, 12u);
  EXPECT_FALSE(r1.interrupted);
  const std::string one = read(a + "/results.csv");
  EXPECT_EQ(one, read(b + "/results.csv"));
  EXPECT_EQ(one, read(c + "/results.csv"));
  const std::vector<std::string> rows = lines(one);
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0], results_header(s));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = sweep_detail::csv_split(rows[i]);
    ASSERT_EQ(f.size(), s.columns().size());
    EXPECT_EQ(f[0], std::to_string(i - 1));
    EXPECT_EQ(f.back(), "ok") << rows[i];
  }
  // the big pulses open the contact, the small ones do not
  std::size_t separated = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    separated += sweep_detail::csv_split(rows[i])[9] != "0";
  }
  EXPECT_GT(separated, 0u);
  EXPECT_LT(separated, 12u);
}

TEST(SweepRun, ResumeAfterLimitTruncationOrGapGivesTheSameFile) {
  const SweepSpec s = small_sweep();
  const std::string full = tmp_dir("full");
  run_sweep(s, quiet(full, 2));
  const std::string expected = read(full + "/results.csv");

  // stopped by max_runs, then resumed
  const std::string part = tmp_dir("part");
  SweepOptions o = quiet(part, 2);
  o.max_runs = 5;
  const SweepSummary first = run_sweep(s, o);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(lines(read(part + "/results.csv")).size(), 6u);
  EXPECT_THROW(run_sweep(s, quiet(part, 2)), std::invalid_argument);  // neither resume nor force
  o.max_runs = 0;
  o.resume = true;
  const SweepSummary second = run_sweep(s, o);
  EXPECT_EQ(second.done_before, 5u);
  EXPECT_EQ(second.done_now, 7u);
  EXPECT_EQ(read(part + "/results.csv"), expected);

  // a crash mid-write: a half line at the end, and a row lost in the middle
  const std::vector<std::string> rows = lines(expected);
  std::string cut;
  for (std::size_t i = 0; i < 9; ++i) {
    if (i != 4) cut += rows[i] + "\n";
  }
  cut += rows[9].substr(0, rows[9].size() / 2);
  write(part + "/results.csv", cut);
  const SweepSummary third = run_sweep(s, o);
  EXPECT_EQ(third.done_before, 7u);
  EXPECT_EQ(third.done_now, 5u);
  EXPECT_EQ(read(part + "/results.csv"), expected);

  // a stop request before anything runs keeps the file valid
  const std::string stopped = tmp_dir("stopped");
  std::atomic<bool> stop{true};
  SweepOptions so = quiet(stopped, 2);
  so.stop = &stop;
  const SweepSummary none = run_sweep(s, so);
  EXPECT_TRUE(none.interrupted);
  EXPECT_EQ(none.done_now, 0u);
  EXPECT_EQ(read(stopped + "/results.csv"), rows[0] + "\n");
  stop = false;
  so.resume = true;
  run_sweep(s, so);
  EXPECT_EQ(read(stopped + "/results.csv"), expected);
}

TEST(SweepRun, ResumeRefusesAnotherSweep) {
  const std::string out = tmp_dir("other");
  SweepOptions o = quiet(out, 1);
  o.max_runs = 1;
  run_sweep(small_sweep(), o);
  const SweepSpec other =
      load_sweep_from_string("base: " + kFuzzy + "\nset: {simulation.duration: 2.5}\n" +
                                 "axes:\n  - {key: contact.stiffness, values: [1e4, 3e4]}\n",
                             "other.yaml");
  o.resume = true;
  EXPECT_THROW(run_sweep(other, o), std::invalid_argument);
  o.force = true;
  EXPECT_EQ(run_sweep(other, o).done_now, 1u);
}

TEST(SweepRun, ShardsMergeToTheUnshardedFile) {
  const SweepSpec s = small_sweep();
  const std::string whole = tmp_dir("whole");
  run_sweep(s, quiet(whole, 2));
  MergeOptions m;
  m.out_dir = tmp_dir("merged");
  m.plot = false;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string dir = tmp_dir("shard" + std::to_string(k));
    SweepOptions o = quiet(dir, 1);
    o.shard = k;
    o.shards = 3;
    const SweepSummary r = run_sweep(s, o);
    EXPECT_EQ(r.total, 4u);
    for (const std::string& row : lines(read(dir + "/results.csv"))) {
      std::size_t index = 0;
      if (sweep_detail::csv_run_index(row, index)) EXPECT_EQ(index % 3, k);
    }
    m.shard_dirs.push_back(dir);
  }
  // shards in any order
  std::swap(m.shard_dirs[0], m.shard_dirs[2]);
  const MergeSummary r = merge_sweep(m);
  EXPECT_EQ(r.rows, 12u);
  EXPECT_EQ(read(m.out_dir + "/results.csv"), read(whole + "/results.csv"));

  MergeOptions missing = m;
  missing.out_dir = tmp_dir("merged-missing");
  missing.shard_dirs.pop_back();
  EXPECT_THROW(merge_sweep(missing), std::invalid_argument);
  MergeOptions twice = m;
  twice.out_dir = tmp_dir("merged-twice");
  twice.shard_dirs[1] = twice.shard_dirs[0];
  EXPECT_THROW(merge_sweep(twice), std::invalid_argument);
  EXPECT_THROW(merge_sweep(m), std::invalid_argument);  // OUT holds results, no force
}

// a synthetic condition with a known turn: steps = duration / dt reaches 5000 at 0.5 s
TEST(SweepBisect, FindsAKnownThresholdToTheAbsoluteTolerance) {
  const SweepSpec s = load_sweep_from_string(
      "base: " + kImpedance + "\n" +
          "set: {metrics.from: 0.0, disturbances: []}\n"
          "axes:\n"
          "  - key: simulation.duration\n"
          "    bisect: {low: 0.01, high: 0.9, tolerance: 0.002, until: 'steps >= 5000'}\n",
      "steps.yaml");
  const std::optional<SweepRow> row = sweep_row(s, 0);
  ASSERT_TRUE(row);
  const std::vector<std::string> f =
      sweep_detail::csv_split(row->line.substr(0, row->line.size() - 1));
  const double found = std::stod(f[2]), below = std::stod(f[3]);
  EXPECT_EQ(row->status, "ok");
  EXPECT_LE(found - below, 0.002);
  EXPECT_GT(found, below);
  EXPECT_GE(found, 0.5 - 1e-4);
  EXPECT_LT(below, 0.5);
  // runs: both ends, then halvings of 0.89 down to 0.002
  EXPECT_EQ(std::stoi(f[4]), 2 + static_cast<int>(std::ceil(std::log2(0.89 / 0.002))));

  // the condition never turns, or holds already at low
  const SweepSpec never = load_sweep_from_string(
      "base: " + kImpedance + "\nset: {metrics.from: 0.0, disturbances: []}\n" +
          "axes:\n  - key: simulation.duration\n"
          "    bisect: {low: 0.01, high: 0.2, tolerance: 0.01, until: 'steps >= 5000'}\n",
      "never.yaml");
  const std::optional<SweepRow> n = sweep_row(never, 0);
  EXPECT_EQ(n->status, "not_bracketed");
  EXPECT_EQ(sweep_detail::csv_split(n->line)[2], "");
  const SweepSpec always = load_sweep_from_string(
      "base: " + kImpedance + "\nset: {metrics.from: 0.0, disturbances: []}\n" +
          "axes:\n  - key: simulation.duration\n"
          "    bisect: {low: 0.6, high: 0.9, tolerance: 0.01, until: 'steps >= 5000'}\n",
      "always.yaml");
  const std::optional<SweepRow> a = sweep_row(always, 0);
  EXPECT_EQ(a->status, "true_at_low");
  EXPECT_EQ(sweep_detail::csv_split(a->line)[2], "0.6");
}

// the contact-retention margin of the paper's impedance scenario, against contact_margin
TEST(SweepBisect, MarginAgreesWithContactMargin) {
  const SweepSpec s = load_sweep_from_string(
      "base: " + kImpedance + "\n" +
          "set: {simulation.duration: 4.06}\n"
          "axes:\n"
          "  - key: disturbances[0].magnitude\n"
          "    bisect: {low: 0.0, high: 64.0, tolerance: 0.02, until: 'separations > 0'}\n",
      "margin.yaml");
  const std::optional<SweepRow> row = sweep_row(s, 0);
  ASSERT_TRUE(row);
  ASSERT_EQ(row->status, "ok");
  const std::vector<std::string> f = sweep_detail::csv_split(row->line);
  const double found = std::stod(f[2]);
  const Scenario sc = load_scenario(kImpedance, {{"simulation.duration", "4.06"}});
  MarginOptions mo;
  mo.rel_tol = 0.005;
  const MarginResult m = contact_margin(sc, mo);
  ASSERT_TRUE(m.bracketed);
  // both brackets hold the threshold: [found - 0.02, found] and [m.low, m.high]
  EXPECT_LE(found - 0.02, m.high + 1e-12);
  EXPECT_GE(found, m.low - 1e-12);
  EXPECT_NEAR(found, m.margin, 0.02 + 0.005 * m.margin);
  EXPECT_GT(found, 1.0);
}

TEST(SweepRun, KeepTimeseriesWritesEachRun) {
  const SweepSpec s =
      load_sweep_from_string("base: " + kFuzzy + "\n" + "set: {simulation.duration: 1.0}\n" +
                                 "axes:\n  - {key: contact.stiffness, values: [1e4, 3e4]}\n",
                             "ts.yaml");
  const std::string out = tmp_dir("timeseries");
  SweepOptions o = quiet(out, 2);
  o.keep_timeseries = true;
  run_sweep(s, o);
  for (const char* run : {"0", "1"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / "runs" / run / "timeseries.csv")) << run;
    EXPECT_TRUE(fs::exists(fs::path(out) / "runs" / run / "metrics.json")) << run;
  }
}

// a value the scenario rejects (a normal draw below 0 N) makes one invalid row, not an abort
TEST(SweepRun, RejectedDrawIsAnInvalidRow) {
  const SweepSpec s = load_sweep_from_string(
      "base: " + kFuzzy + "\n" + "set: {simulation.duration: 0.6, metrics.from: 0.0}\n" +
          "random: {count: 8, seed: 5, draws: [{key: 'disturbances[0].magnitude', "
          "normal: [0.5, 2.0]}]}\n",
      "draws.yaml");
  const std::string out = tmp_dir("invalid");
  const SweepSummary r = run_sweep(s, quiet(out, 2));
  EXPECT_GT(r.invalid, 0u);
  EXPECT_LT(r.invalid, 8u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("disturbances[0].magnitude"), std::string::npos);
  std::size_t invalid_rows = 0;
  for (const std::string& row : lines(read(out + "/results.csv"))) {
    invalid_rows += row.size() > 8 && row.substr(row.size() - 8) == ",invalid";
  }
  EXPECT_EQ(invalid_rows, r.invalid);
}

TEST(SweepResults, SweepInfoRoundTrips) {
  const SweepSpec s = small_sweep();
  const SweepInfo info = sweep_info(s, 1, 3);
  const std::string path = tmp_dir("info") + "/sweep.json";
  write(path, sweep_info_json(info));
  const SweepInfo back = read_sweep_info(path);
  EXPECT_EQ(back.fingerprint, info.fingerprint);
  EXPECT_EQ(back.header, info.header);
  EXPECT_EQ(back.runs, 12u);
  EXPECT_EQ(back.shard, 1u);
  EXPECT_EQ(back.shards, 3u);
  EXPECT_EQ(back.plot.kind, PlotSpec::Kind::kScatter);
  EXPECT_EQ(back.plot.series, info.plot.series);
  EXPECT_EQ(back.plot.label, info.plot.label);
}

}  // namespace
}  // namespace fuzzyforce
