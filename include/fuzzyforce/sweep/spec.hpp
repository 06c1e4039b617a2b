#pragma once
/// \file spec.hpp
/// A sweep file (docs/sweeps.md): a base scenario, axes over scenario key paths (a grid of
/// lists and linear or log ranges, plus at most one bisect axis) and seeded random draws. It is
/// read and validated once, like a scenario: every problem is one ScenarioError whose what() is
/// `FILE:LINE: key.path: expected ..., found ...`, and every value an axis or draw can take is
/// checked against the scenario loader before anything runs.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/metrics.hpp"

namespace fuzzyforce {

/// `<metric> <op> <number>`, e.g. `separations > 0`: the condition of a bisect axis.
struct Condition {
  enum class Op { kGt, kGe, kLt, kLe, kEq, kNe };
  std::string metric;  ///< a key of Metrics::numeric() (not wall_time_s) or `failed`
  Op op = Op::kGt;
  double threshold = 0.0;
  std::string text;  ///< as written

  /// Evaluate on the metrics of one run (`failed` is 1 for a failed run, else 0).
  bool holds(const Metrics& m) const;
  /// True when the condition turns true at the first separation and stays true (separations
  /// > c with c < 1, >= c with c <= 1, != 0): a trial may then stop at the first separation.
  bool decided_by_first_separation() const;
};

/// Parse a condition; throws std::invalid_argument with the `expected ..., found ...` part of
/// the message (the caller adds the file, line and key path).
Condition parse_condition(const std::string& text);

/// The metric columns of results.csv: Metrics::numeric() without wall_time_s (not
/// reproducible), in contract order.
const std::vector<std::string>& sweep_metric_keys();

enum class AxisKind { kValues, kRange, kLogRange, kBisect };

/// bisect: the smallest value in [low, high] at which `until` holds.
struct BisectSpec {
  double low = 0.0;
  double high = 0.0;
  double tolerance = 0.0;  ///< absolute, in the key's unit: stop when found - below <= tolerance
  Condition until;
};

/// One axis. For the grid kinds `values` holds the override text of every value (YAML flow)
/// and `labels` its results.csv text.
struct SweepAxis {
  std::string key;
  AxisKind kind = AxisKind::kValues;
  std::vector<std::string> values;
  std::vector<std::string> labels;
  /// per value (same index): extra overrides applied after the axis's own, from `with:`
  std::vector<std::vector<Override>> with;
  /// per value: index into SweepSpec::bases (0: the sweep's base), from `with: {v: {base: f}}`
  std::vector<std::size_t> base;
  bool numeric = true;  ///< every value is a number
  BisectSpec bisect;
  int line = 0;
};

enum class DrawKind { kUniform, kNormal, kLogUniform };

/// random.draws[i]: one number drawn per sample.
struct SweepDraw {
  std::string key;
  DrawKind kind = DrawKind::kUniform;
  double a = 0.0;  ///< uniform, log_uniform: low; normal: mean
  double b = 0.0;  ///< uniform, log_uniform: high; normal: standard deviation
  int line = 0;
};

struct RandomSpec {
  bool given = false;
  std::size_t count = 1;  ///< samples per grid point
  std::uint64_t seed = 0;
  std::vector<SweepDraw> draws;
};

/// The figure drawn after a sweep (kind kNone: no figure for this shape of sweep).
struct PlotSpec {
  enum class Kind { kNone, kLine, kScatter, kHeatmap };
  Kind kind = Kind::kNone;
  std::string metric;  ///< plotted value: a metric column or the bisect key
  std::string label;   ///< its axis label
  std::string x, y;    ///< results.csv columns of the plot axes (y: heatmap only)
  bool log_x = false, log_y = false;
  std::vector<std::string> series;  ///< categorical columns: one line (or heatmap) per value
};

/// A scenario file the runs start from, read once.
struct SweepBase {
  std::string path;
  std::string text;
};

/// A whole validated sweep.
struct SweepSpec {
  std::string source;  ///< the sweep file (for messages)
  std::vector<SweepBase> bases;
  std::vector<Override> set;  ///< fixed overrides of every run (`set:`)
  std::vector<SweepAxis> axes;
  RandomSpec random;
  PlotSpec plot;
  std::string fingerprint;  ///< hash of everything that decides the results (hex)

  /// Index into axes of the bisect axis, or axes.size() when there is none.
  std::size_t bisect_axis() const;
  /// Points of the grid (the product of the sizes of the non-bisect axes).
  std::size_t grid_points() const;
  /// Rows of results.csv: grid points x random samples.
  std::size_t run_count() const;
  /// The results.csv header fields.
  std::vector<std::string> columns() const;
};

/// The definition of one run (one row).
struct RunDefinition {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::size_t base = 0;              ///< index into SweepSpec::bases
  std::vector<Override> overrides;   ///< set, then per axis its value and `with`, then draws
  std::vector<std::string> labels;   ///< results.csv text of each grid axis and draw, in order
  std::vector<std::string> columns;  ///< their column names
};

/// Run `index` (0 <= index < run_count()): the grid point is index / random.count with the
/// last axis varying fastest, the sample is index % random.count; the seed is
/// sample_seed(random.seed, sample), so every grid point sees the same draws (common random
/// numbers) and nothing depends on the order runs are done in. The bisect axis is left out.
RunDefinition run_definition(const SweepSpec& spec, std::size_t index);

/// Read and validate a sweep file. Throws ScenarioError.
SweepSpec load_sweep(const std::string& path);

/// Same from text; `source` names it and relative base paths are taken from its folder.
SweepSpec load_sweep_from_string(const std::string& text, const std::string& source);

/// Shortest text that reads back to the same double ("nan", "inf" for non-finite values).
std::string format_number(double v);

}  // namespace fuzzyforce
