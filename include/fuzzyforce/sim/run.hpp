#pragma once
/// \file run.hpp
/// One whole run of a scenario: simulate, accumulate metrics, optionally record
/// timeseries.csv and metrics.json into a folder.

#include <memory>
#include <string>

#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sim/spec.hpp"
#include "fuzzyforce/sim/timeseries.hpp"

namespace fuzzyforce {

/// The one step loop under every run (run_scenario, the margin search, the arena's and the
/// studies' runs, the real-arms report): steps `sim` while its step index is below `until`
/// (clamped to its total steps); after each successful step it adds the sample to `acc` (when
/// not null), then calls `each(sim)`, which returns false to stop there. Returns the status of
/// the step that failed (sim.failure() says why), else Status::kOk. The loop allocates nothing
/// and throws nothing itself; what `each` does is the caller's.
template <class Each>
Status step_until(Simulator& sim, long until, MetricsAccumulator* acc, Each&& each) {
  const long n = until < sim.total_steps() ? until : sim.total_steps();
  while (sim.step_index() < n) {
    const Status st = sim.step();
    if (st != Status::kOk) return st;
    if (acc != nullptr) acc->add(sim.sample(), sim.dt());
    if (!each(static_cast<const Simulator&>(sim))) break;
  }
  return Status::kOk;
}

/// step_until without an observer.
inline Status step_until(Simulator& sim, long until, MetricsAccumulator* acc) noexcept {
  return step_until(sim, until, acc, [](const Simulator&) noexcept { return true; });
}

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

/// The task supervisor's end of a run that did not fail numerically (status safety_stop with
/// safety_stop_reason, or no_contact with failure and a warning); nothing without a supervisor
/// or when it let the task run.
void add_supervisor_outcome(const Simulator& sim, Metrics& m);

/// Same with a controller of the caller's in place of the scenario's (Simulator's two-argument
/// constructor; null: the scenario's own).
Metrics run_scenario(const Scenario& scenario, const RunOptions& options,
                     std::unique_ptr<Controller> controller);

}  // namespace fuzzyforce
