#pragma once
/// \file runner.hpp
/// Running a sweep: every run is one task on a oneTBB arena of `jobs` threads, each building
/// its own scenario (no shared mutable state but the results queue); rows are appended to
/// results.csv as they finish and sorted by run index at the end, so the file does not depend
/// on `jobs`. Bisect rows and merging shard folders live here too.

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fuzzyforce/sweep/results.hpp"
#include "fuzzyforce/sweep/spec.hpp"
#include "fuzzyforce/sweep/table.hpp"

namespace fuzzyforce {

enum class ProgressStyle {
  kAuto,   ///< a bar when the stream is a terminal, else lines
  kBar,    ///< one self-overwriting line: done/total, runs/s, ETA
  kLines,  ///< a plain line every few seconds
  kNone,
};

struct SweepOptions {
  std::string out_dir;    ///< results.csv, sweep.json, plot files, runs/<index>/
  int jobs = 0;           ///< threads (0: all cores)
  std::size_t shard = 0;  ///< run the runs with index % shards == shard
  std::size_t shards = 1;
  bool resume = false;           ///< keep the rows of results.csv and run only the missing ones
  bool force = false;            ///< start over when results.csv exists
  bool plot = true;              ///< draw the figure (unsharded sweeps that finish)
  bool keep_timeseries = false;  ///< runs/<index>/timeseries.csv and metrics.json
  std::size_t max_runs = 0;      ///< stop after this many new runs (0: no limit)
  /// Checked between runs (and between the trials of a bisect row): when it becomes true no
  /// new run starts, running ones finish, and what finished is written.
  const std::atomic<bool>* stop = nullptr;
  ProgressStyle progress = ProgressStyle::kAuto;
  std::FILE* progress_stream = stderr;
  double flush_interval_s = 1.0;  ///< rows are appended and fsync'ed at least this often
  /// run_sweep: when set, also every row this call ran, as its cells (the columns of
  /// results.csv), in run-index order (for a caller that takes them without reading the file).
  std::vector<std::vector<SweepCell>>* rows = nullptr;
};

struct SweepSummary {
  std::size_t total = 0;        ///< runs of this shard
  std::size_t done_before = 0;  ///< rows already in results.csv (--resume)
  std::size_t done_now = 0;     ///< rows written by this call
  std::size_t failed = 0;       ///< rows with status failed
  std::size_t invalid = 0;      ///< rows whose drawn values the scenario rejected
  std::size_t not_bracketed = 0;
  bool interrupted = false;  ///< stopped by `stop` or max_runs before the end
  std::string results;       ///< path of results.csv
  std::vector<std::string> images;
  std::vector<std::string> warnings;  ///< the first rejections of drawn values
  double wall_s = 0.0;
};

/// Run a sweep. Throws std::invalid_argument for an --out folder that holds results (without
/// resume or force) or belongs to another sweep, std::runtime_error for I/O and gnuplot.
SweepSummary run_sweep(const SweepSpec& spec, const SweepOptions& options);

/// One row of results.csv.
struct SweepRow {
  std::string line;     ///< with '\n'
  std::string status;   ///< ok | failed | not_bracketed | true_at_low | invalid
  std::string message;  ///< invalid: the loader's message; failed: the failure
  std::vector<SweepCell> cells;  ///< the values `line` writes, one per results.csv column
};

/// The row of run `index`, or nullopt when `stop` turned true before it was complete.
/// `timeseries_dir` non-empty: the run (for a bisect row, a rerun at the found value) records
/// timeseries.csv and metrics.json there. Throws std::runtime_error for I/O.
std::optional<SweepRow> sweep_row(const SweepSpec& spec, std::size_t index,
                                  const std::string& timeseries_dir = {},
                                  const std::atomic<bool>* stop = nullptr);

/// Rows that are not runs of a sweep file but are computed and stored the same way (the arena's
/// cells, the tuner's candidates): `info` names them (sweep.json: the source, a fingerprint of
/// everything that decides the rows, their count and the results.csv header; plot kind none) and
/// `row(index, stop)` computes row `index` (its line starts with the index, as results.csv's do),
/// or returns nullopt when `stop` turned true first. Called from several threads at once.
struct RowJob {
  SweepInfo info;
  std::function<std::optional<SweepRow>(std::size_t index, const std::atomic<bool>* stop)> row;
};

/// Runs a RowJob as run_sweep runs a sweep: the same oneTBB arena of `jobs` workers, results.csv
/// and sweep.json in `out_dir` (append + fsync, --resume by the fingerprint, sorted at the end),
/// the same progress. With an empty `out_dir` nothing is written and the rows (without '\n', in
/// index order) go to `lines`. keep_timeseries and plot are ignored (the row function decides).
SweepSummary run_rows(const RowJob& job, const SweepOptions& options,
                      std::vector<std::string>* lines = nullptr);

struct MergeOptions {
  std::string out_dir;
  std::vector<std::string> shard_dirs;
  bool force = false;
  bool plot = true;
  /// Merge what exists: shard folders that are missing (or hold no sweep folder yet) and rows
  /// that are missing are listed in MergeSummary::missing instead of being an error. The
  /// result is a sweep folder of the unsharded sweep that `--resume` can complete.
  bool allow_partial = false;
};

struct MergeSummary {
  std::size_t rows = 0;
  std::size_t runs = 0;  ///< runs of the whole sweep
  std::string results;
  std::vector<std::string> images;
  /// allow_partial: what is missing, one entry per shard ("shard 2/4: 31 of 50 runs", "shard
  /// 3/4: no sweep folder at DIR"); empty when everything was there.
  std::vector<std::string> missing;
};

/// Joins the results.csv of shard folders (each with its sweep.json) into out_dir, the same
/// file an unsharded sweep writes. Throws std::invalid_argument (one line) when a folder holds
/// a shard of another sweep (fingerprint) or the same shard twice, and, unless allow_partial,
/// when a shard is missing or incomplete (naming it and how many of its runs are missing).
MergeSummary merge_sweep(const MergeOptions& options);

}  // namespace fuzzyforce
