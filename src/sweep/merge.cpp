// fuzzyforce merge: the shard folders of one sweep joined into the file an unsharded run writes
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/plot.hpp"
#include "fuzzyforce/sweep/results.hpp"
#include "fuzzyforce/sweep/runner.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;

std::string same_path(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::path(p).lexically_normal().string() : c.string();
}

}  // namespace

MergeSummary merge_sweep(const MergeOptions& opt) {
  if (opt.shard_dirs.empty()) {
    throw std::invalid_argument("merge: expected at least one shard folder, found none");
  }
  const fs::path out(opt.out_dir);
  std::vector<SweepInfo> infos;
  std::vector<std::string> inputs;
  for (const std::string& dir : opt.shard_dirs) {
    if (same_path(dir) == same_path(opt.out_dir)) {
      throw std::invalid_argument(
          fmt::format("merge: {}: expected OUT to be another folder than the shards", dir));
    }
    const std::string info = (fs::path(dir) / "sweep.json").string();
    const std::string csv = (fs::path(dir) / "results.csv").string();
    std::error_code ec;
    if (!fs::is_regular_file(info, ec) || !fs::is_regular_file(csv, ec)) {
      throw std::invalid_argument(fmt::format(
          "merge: {}: expected a sweep folder (sweep.json and results.csv), found none", dir));
    }
    infos.push_back(read_sweep_info(info));
    inputs.push_back(csv);
  }
  const SweepInfo& first = infos.front();
  std::vector<char> seen(first.shards, 0);
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const SweepInfo& s = infos[i];
    if (s.fingerprint != first.fingerprint || s.shards != first.shards || s.runs != first.runs) {
      throw std::invalid_argument(fmt::format(
          "merge: {}: expected a shard of the same sweep as {} ({}, {} shards), found a shard of "
          "{} ({} shards)",
          opt.shard_dirs[i], opt.shard_dirs[0], first.sweep, first.shards, s.sweep, s.shards));
    }
    if (seen[s.shard]) {
      throw std::invalid_argument(
          fmt::format("merge: {}: expected each shard once, found shard "
                      "{}/{} again",
                      opt.shard_dirs[i], s.shard, s.shards));
    }
    seen[s.shard] = 1;
  }
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (!seen[k]) {
      throw std::invalid_argument(
          fmt::format("merge: expected all {} shards of the sweep, found shard {}/{} missing",
                      first.shards, k, first.shards));
    }
  }
  std::error_code ec;
  const std::string results = (out / "results.csv").string();
  if (fs::exists(results, ec) && !opt.force) {
    throw std::invalid_argument(
        fmt::format("{}: OUT: the folder already holds results.csv; pass --force to overwrite it",
                    opt.out_dir));
  }
  const bool plotting = opt.plot && first.plot.kind != PlotSpec::Kind::kNone;
  if (plotting) require_sweep_gnuplot();
  fs::create_directories(out, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("{}: cannot create folder ({})", opt.out_dir, ec.message()));
  }
  MergeSummary summary;
  summary.results = results;
  summary.rows = merge_results(inputs, first.header, results);
  if (summary.rows != first.runs) {
    std::remove(results.c_str());
    throw std::invalid_argument(
        fmt::format("merge: expected {} runs, found {} ({} missing); finish the shards with "
                    "fuzzyforce sweep ... --shard K/N --resume",
                    first.runs, summary.rows, first.runs - std::min(first.runs, summary.rows)));
  }
  SweepInfo merged = first;
  merged.shard = 0;
  merged.shards = 1;
  write_file_atomic((out / "sweep.json").string(), sweep_info_json(merged));
  if (plotting) summary.images = plot_sweep(first.plot, opt.out_dir);
  return summary;
}

}  // namespace fuzzyforce
