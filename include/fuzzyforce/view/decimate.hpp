#pragma once
/// \file decimate.hpp
/// Fewer samples for display with the extremes kept: the rows of a long run are cut into
/// buckets of consecutive rows, and from each bucket the rows holding the minimum and the maximum
/// of every series are kept (with the first and the last row). A force dip of one sample is the
/// minimum of its bucket, so it is drawn at its own time and depth. Up to the point budget the
/// input is kept whole (exact).

#include <cstddef>
#include <vector>

namespace fuzzyforce::view {

/// The rows (indices into [0, n), ascending, unique) to plot for `series` (each of length n).
/// n <= max_points: every row. Otherwise max_points / (2 * series.size()) buckets (at least 1) of
/// consecutive rows, and in each the first row holding the minimum and the first holding the
/// maximum of each series (NaN is skipped), plus rows 0 and n - 1. The result then holds at most
/// max_points + 2 rows, and every series' global minimum and maximum row.
std::vector<std::size_t> extreme_rows(const std::vector<const std::vector<double>*>& series,
                                      std::size_t n, std::size_t max_points);

/// Up to `count` (>= 2) rows spread evenly over [0, n), first and last included, ascending and
/// unique; every row when n <= count. For the animation's frames.
std::vector<std::size_t> even_rows(std::size_t n, std::size_t count);

/// values[rows[k]] for every k.
std::vector<double> pick(const std::vector<double>& values, const std::vector<std::size_t>& rows);

}  // namespace fuzzyforce::view
