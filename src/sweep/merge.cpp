// fuzzyforce merge: the shard folders of one sweep joined into the file an unsharded run writes
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/html.hpp"
#include "fuzzyforce/sweep/cluster.hpp"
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
  MergeSummary summary;
  std::vector<SweepInfo> infos;
  std::vector<std::string> inputs, dirs;
  for (const std::string& dir : opt.shard_dirs) {
    if (same_path(dir) == same_path(opt.out_dir)) {
      throw std::invalid_argument(
          fmt::format("merge: {}: expected OUT to be another folder than the shards", dir));
    }
    const std::string info = (fs::path(dir) / "sweep.json").string();
    const std::string csv = (fs::path(dir) / "results.csv").string();
    std::error_code ec;
    if (!fs::is_regular_file(info, ec) || !fs::is_regular_file(csv, ec)) {
      if (opt.allow_partial) {
        summary.missing.push_back(fmt::format("{}: no sweep folder (not started?)", dir));
        continue;
      }
      throw std::invalid_argument(fmt::format(
          "merge: {}: expected a sweep folder (sweep.json and results.csv), found none", dir));
    }
    infos.push_back(read_sweep_info(info));
    inputs.push_back(csv);
    dirs.push_back(dir);
  }
  if (infos.empty()) {
    throw std::invalid_argument(
        "merge: expected at least one sweep folder among the shard folders, found none");
  }
  const SweepInfo& first = infos.front();
  std::vector<char> seen(first.shards, 0);
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const SweepInfo& s = infos[i];
    if (s.fingerprint != first.fingerprint || s.shards != first.shards || s.runs != first.runs) {
      throw std::invalid_argument(fmt::format(
          "merge: {}: expected a shard of the same sweep as {} ({}, fingerprint {}, {} shards), "
          "found a shard of {} (fingerprint {}, {} shards)",
          dirs[i], dirs[0], first.sweep, first.fingerprint, first.shards, s.sweep,
          s.fingerprint, s.shards));
    }
    if (seen[s.shard]) {
      throw std::invalid_argument(
          fmt::format("merge: {}: expected each shard once, found shard "
                      "{}/{} again",
                      dirs[i], s.shard, s.shards));
    }
    seen[s.shard] = 1;
  }
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (seen[k]) continue;
    const std::size_t runs = shard_run_count(first.runs, k, first.shards);
    if (!opt.allow_partial) {
      throw std::invalid_argument(fmt::format(
          "merge: expected all {} shards of the sweep, found shard {}/{} missing ({} runs); "
          "pass --allow-partial to merge the others",
          first.shards, k, first.shards, runs));
    }
    summary.missing.push_back(fmt::format("shard {}/{}: missing (0 of {} runs)", k,
                                          first.shards, runs));
  }
  // every shard complete (a task that died leaves its shard short)
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const SweepInfo& s = infos[i];
    const std::size_t runs = shard_run_count(s.runs, s.shard, s.shards);
    const std::size_t done = count_done_runs(inputs[i], s.header, s.runs, s.shard, s.shards);
    if (done >= runs) continue;
    if (!opt.allow_partial) {
      throw std::invalid_argument(fmt::format(
          "merge: {}: expected the {} runs of shard {}/{}, found {} ({} missing); finish it with "
          "fuzzyforce sweep {} --shard {}/{} --out {} --resume, or pass --allow-partial",
          dirs[i], runs, s.shard, s.shards, done, runs - done, shell_quote(s.sweep), s.shard,
          s.shards, shell_quote(dirs[i])));
    }
    summary.missing.push_back(
        fmt::format("shard {}/{}: {} of {} runs ({})", s.shard, s.shards, done, runs, dirs[i]));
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
  summary.results = results;
  summary.runs = first.runs;
  summary.rows = merge_results(inputs, first.header, results);
  if (summary.rows != first.runs && !opt.allow_partial) {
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
  if (write_sweep_html(first.plot, opt.out_dir,
                       std::filesystem::path(opt.out_dir).filename().string())) {
    summary.images.push_back("sweep.html");
  }
  return summary;
}

}  // namespace fuzzyforce
