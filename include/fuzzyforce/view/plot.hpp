#pragma once
/// \file plot.hpp
/// One plot of a page as JSON (what viewer/src/plots.js draws): t (or any ascending x), the
/// series sharing it, and constant lines (f_dm, f_max, ...). The rows are decimated together
/// with the extremes of every series kept (view/decimate.hpp), so the series stay aligned.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace fuzzyforce::view {

/// A series of a plot: its label, one value per row of t, and its y scale (empty: the plot's
/// own; a name: a second axis on the right, as d_m and k_m share a plot).
struct PlotSeries {
  std::string label;
  std::vector<double> values;
  std::string scale;
};

/// {"id","title","unit","t","series":[{"label","scale","values"}],"lines":[{"label","value"}]}
/// with at most about max_points rows (view/decimate.hpp: extreme_rows).
std::string plot_json(const std::string& id, const std::string& title, const std::string& unit,
                      const std::vector<double>& t, const std::vector<PlotSeries>& series,
                      std::size_t max_points,
                      const std::vector<std::pair<std::string, double>>& lines);

}  // namespace fuzzyforce::view
