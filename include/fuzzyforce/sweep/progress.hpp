#pragma once
/// \file progress.hpp
/// Progress of a sweep on a stream (stderr): a self-overwriting bar on a terminal, plain lines
/// every few seconds otherwise; both show done/total, runs/s and the time left.

#include <chrono>
#include <cstddef>
#include <cstdio>

#include "fuzzyforce/sweep/runner.hpp"

namespace fuzzyforce {

class SweepProgress {
 public:
  /// \param[in] total runs of this sweep (or shard); \param[in] before already done (resume).
  SweepProgress(std::FILE* out, ProgressStyle style, std::size_t total, std::size_t before);
  /// Called often (a few times a second); prints when due.
  void update(std::size_t done_now);
  /// The last report and, for the bar, the end of its line.
  void finish(std::size_t done_now);

 private:
  void print(std::size_t done_now, bool last);

  std::FILE* out_;
  ProgressStyle style_;
  std::size_t total_, before_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace fuzzyforce
