#pragma once
/// \file run.hpp
/// One whole run of a scenario: simulate, accumulate metrics, optionally record
/// timeseries.csv and metrics.json into a folder.

#include <memory>
#include <string>

#include "fuzzyforce/sim/spec.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/timeseries.hpp"

namespace fuzzyforce {

struct RunOptions {
  std::string out_dir;  ///< empty: no files
  /// Stop at the first separation counted by the metrics (margin searches need only a yes/no).
  bool stop_on_separation = false;
  /// Non-null: also keep the rows of timeseries.csv in memory here (the same rows, sampled the
  /// same way, whether or not out_dir is set); sized before the run, so the loop does not
  /// allocate.
  TimeseriesTable* table = nullptr;
};

/// Run to the end or to the first failing step. A failed run still returns metrics (over what
/// was simulated) with status "failed" and the reason, and what was recorded stays a valid CSV.
/// Throws ScenarioError for a scenario that cannot be built and std::runtime_error for I/O.
Metrics run_scenario(const Scenario& scenario, const RunOptions& options = {});

/// Same with a controller of the caller's in place of the scenario's (Simulator's two-argument
/// constructor; null: the scenario's own).
Metrics run_scenario(const Scenario& scenario, const RunOptions& options,
                     std::unique_ptr<Controller> controller);

}  // namespace fuzzyforce
