#pragma once
/// \file detail.hpp
/// Internal to the sweep: helpers shared by the sweep sources and their tests (range values,
/// YAML flow text, loader messages, results.csv lines).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/schema/tree.hpp"
#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce::sweep_detail {

/// `count` values from `start` to `stop` (both included, exactly), evenly spaced, or evenly
/// spaced in log10 when `log` (start, stop > 0).
std::vector<double> range_values(double start, double stop, std::size_t count, bool log);

/// The node as one line of YAML flow text that parses back to the same node
/// (`[1, 0]`, `{type: hold, point: [0.8, -0.1]}`, a quoted string stays quoted).
std::string to_flow(const schema::TreeNode& node);

/// The loader's rejection of `base` as the sweep reads it: the error's parts when it is about
/// `base` and its key path is a plain one (letters, digits, _ - . [ ]: what an override can
/// name); else no line, no path and the whole message as detail.
ErrorParts rejection_parts(const ScenarioError& error, std::string_view base);

/// The message for the sweep file when the loader rejects `base` with override `cause`:
/// `expected X for PATH, found Y` (with where in the base and which override, when they differ).
std::string reword_rejection(const ErrorParts& rejection, std::string_view base,
                             const Override& cause);

/// The columns a figure can use: numeric grid axes of more than one value, draws, categorical
/// grid axes of more than one value (one line or heatmap per value), and which are log-spaced.
struct PlotColumns {
  std::vector<std::string> grid, draws, series, log;
};
PlotColumns plot_columns(const SweepSpec& spec);

/// Chooses the figure for the sweep's shape: draws give a scatter, one numeric grid axis a line
/// plot, two a heatmap, more none (unless x and y pick two). `metric`, `x`, `y` may be empty
/// (defaults: the bisect key, else min_normal_force_after_disturbance_N) and are already checked.
PlotSpec plan_plot(const SweepSpec& spec, const std::string& metric, const std::string& x,
                   const std::string& y);

/// FNV-1a 64 of everything that decides the rows (the base files' contents, not their paths),
/// as 16 hex digits.
std::string fingerprint(const SweepSpec& spec);

/// A results.csv field: quoted (RFC 4180) when it holds a comma, a quote or a space at an end.
std::string csv_field(std::string_view text);
/// Splits one results.csv line into fields (quotes removed).
std::vector<std::string> csv_split(std::string_view line);
/// The run index at the start of a results.csv data line; false when there is none.
bool csv_run_index(std::string_view line, std::size_t& index);

}  // namespace fuzzyforce::sweep_detail
