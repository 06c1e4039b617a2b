#pragma once
/// \file results.hpp
/// results.csv and sweep.json of a sweep folder. results.csv is a header and one complete line
/// per run; lines are only ever appended whole and then fsync'ed, so an interrupted sweep leaves
/// every finished run and never a half line. At the end of every sweep (and of a merge) the rows
/// are put in run-index order, so the file depends only on the sweep file.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce {

/// Appends complete lines to an existing file and fsyncs them.
class ResultsAppender {
 public:
  /// Throws std::runtime_error naming the file when it cannot be opened.
  explicit ResultsAppender(std::string path);
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;

  /// Write `lines` (whole lines, each ending in '\n') and fsync. Throws std::runtime_error.
  void append(std::string_view lines);

 private:
  std::string path_;
  int fd_ = -1;
};

/// Which runs results.csv already holds, for --resume: checks that its header is `header`
/// (std::invalid_argument otherwise), cuts a trailing line without '\n' (left by a crash) and
/// returns a flag per run index below `run_count`. Throws std::invalid_argument for a line that
/// is not a row of this sweep.
std::vector<char> read_done_runs(const std::string& path, const std::string& header,
                                 std::size_t run_count);

/// Distinct runs of shard `shard` of `shards` (indices below `runs`) that have a whole row in the
/// results file `path`; 0 when its header is not `header` or the file cannot be read. Read only:
/// a last line without its '\n' (still being written) is not counted.
std::size_t count_done_runs(const std::string& path, const std::string& header, std::size_t runs,
                            std::size_t shard, std::size_t shards);

/// Puts the rows of results.csv in run-index order (a streaming merge of its increasing
/// stretches, written under a temporary name and renamed); a row index seen twice keeps the first.
/// Does nothing when the rows are in order already. Throws std::runtime_error.
void sort_results(const std::string& path);

/// Merges results files that are each in run-index order and share `header` into `out`
/// (atomically); returns the number of rows. Throws std::invalid_argument for a different header
/// or a run index found in two files.
std::size_t merge_results(const std::vector<std::string>& inputs, const std::string& header,
                          const std::string& out);

/// sweep.json: what `fuzzyforce merge` and --resume need to know about a sweep folder.
struct SweepInfo {
  std::string sweep;        ///< the sweep file
  std::string fingerprint;  ///< SweepSpec::fingerprint
  std::size_t runs = 0;     ///< runs of the whole sweep (all shards)
  std::size_t shard = 0;    ///< this folder holds the runs with index % shards == shard
  std::size_t shards = 1;
  std::string header;  ///< the results.csv header line (without '\n')
  PlotSpec plot;
};

SweepInfo sweep_info(const SweepSpec& spec, std::size_t shard, std::size_t shards);
/// sweep.json text.
std::string sweep_info_json(const SweepInfo& info);
/// Reads sweep.json; throws ScenarioError naming the file for anything malformed.
SweepInfo read_sweep_info(const std::string& path);

/// The header line of results.csv (without '\n').
std::string results_header(const SweepSpec& spec);

}  // namespace fuzzyforce
