#pragma once
/// \file tune.hpp
/// `fuzzyforce tune`: the one bounded search every controller type of the arena is tuned with
/// (docs/arena/README.md). A box of gains per type (log-uniform around the type's defaults, or
/// linear for gains whose default is 0), a seeded random search over the box followed by a
/// pattern search (compass search) from the best point, every batch of candidates evaluated on
/// the sweep engine's workers (sweep/runner.hpp, run_rows). Deterministic for a fixed seed and
/// budget, whatever the number of threads.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/metrics.hpp"

namespace fuzzyforce::arena {

/// One searched gain of a controller kind's box (control/registry.hpp, TunableGain).
using TuneParameter = TunableGain;

/// Options of the search.
struct MinimiseOptions {
  std::uint64_t seed = 1;
  /// cost evaluations in all (>= 1); the first budget/2 (at least 1) are the random stage: the
  /// start point and budget/2 - 1 uniform draws in the (log) box
  std::size_t budget = 48;
  int jobs = 0;          ///< worker threads (0: all cores)
  bool progress = false; ///< the sweep's progress on stderr (a bar on a terminal)
};

struct MinimiseResult {
  std::vector<double> best;     ///< the best point found (inside the box)
  double cost = 0.0;            ///< its cost
  std::size_t evaluations = 0;  ///< <= budget
  /// every evaluated point and its cost, in evaluation order (for tests and the log)
  std::vector<std::vector<double>> points;
  std::vector<double> costs;
};

/// Minimises `cost` over the box of `params`: the random stage, then a compass search from the
/// best point (steps of a quarter of each (log) range, trying +- a step on every gain in one
/// batch, moving to the best candidate when it improves, halving the steps when none does) until
/// the budget is spent or every step is below 1e-3 of its range. Ties keep the earlier point.
/// `cost` is called from several threads at once and must be a function of its argument only;
/// a non-finite cost counts as +inf. Throws std::invalid_argument for an empty or bad box.
MinimiseResult minimise(const std::vector<TuneParameter>& params,
                        const std::function<double(const std::vector<double>&)>& cost,
                        const MinimiseOptions& options);

/// The tuning cost of one run (N): RMS(f_n - f_dm) over t >= metrics.from + 5 N per separation
/// + 50 N/s x time out of contact + 20 N/s x time at or above f_max + 1000 N for a failed
/// (faulted: diverged, penetrated, non-finite) run.
double tuning_cost(const Metrics& m) noexcept;

/// The controller kinds the arena compares: every kind of the registry with a tuning box, in the
/// registry's order; `fuzzy_rule_base` is not one (its rules are the user's, there is no fixed
/// law to tune).
std::vector<std::string> arena_controller_types();

/// The search box of `type`, its registry row's (docs/arena/README.md lists them). Throws
/// std::invalid_argument naming the type and the known ones for any other.
std::vector<TuneParameter> tune_parameters(const std::string& type);

/// The controller block that selects `type` with its default gains on the paper's scenario:
/// YAML flow text for `controller=` (its row's tune_start: the paper's m_m, d_m, k_m where the
/// type needs them).
std::string default_controller(const std::string& type);

/// The controller block for `type` at gains `values` (one per tune_parameters(type) entry).
std::string controller_at(const std::string& type, const std::vector<double>& values);

/// The tuning runs of `scenario`: the overrides of each (the tuning scenario is the evaluation
/// scenario made different: Kelvin-Voigt 3e4 N/m, 4 s, a 4 N pulse at t = 2 s, under the ideal
/// and the realistic conditions), for a 2-D or a 3-D scenario alike.
std::vector<std::vector<Override>> tuning_runs(const Scenario& scenario);

struct TuneOptions {
  std::string scenario;   ///< the scenario file (its arm, surface, path and force targets)
  std::string type;       ///< controller type
  std::vector<Override> sets;  ///< extra overrides of every tuning run
  MinimiseOptions search;
};

struct TuneResult {
  std::string type;
  std::vector<TuneParameter> params;
  MinimiseResult search;
  double default_cost = 0.0;  ///< the cost of the start point (the defaults)
  std::string controller;     ///< controller_at(type, best): the `controller=` override text
  std::string fragment;       ///< the scenario fragment (YAML), loadable with --set / a merge
};

/// Tunes one type. Throws ScenarioError for a bad scenario, std::invalid_argument for an unknown
/// type.
TuneResult tune(const TuneOptions& options);

/// The `controller:` block of a tuned fragment file (as `controller=` override text). Throws
/// ScenarioError naming the file when it cannot be read or has no controller block.
std::string read_fragment_controller(const std::string& path);

}  // namespace fuzzyforce::arena
