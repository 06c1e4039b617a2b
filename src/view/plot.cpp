// one plot of a page: decimated rows shared by its series, constant lines
#include "fuzzyforce/view/plot.hpp"

#include <fmt/format.h>

#include "fuzzyforce/view/decimate.hpp"
#include "fuzzyforce/view/json.hpp"

namespace fuzzyforce::view {

std::string plot_json(const std::string& id, const std::string& title, const std::string& unit,
                      const std::vector<double>& t, const std::vector<PlotSeries>& series, std::size_t max_points,
                      const std::vector<std::pair<std::string, double>>& lines) {
  std::vector<const std::vector<double>*> ptrs;
  for (const auto& s : series) ptrs.push_back(&s.values);
  const auto rows = extreme_rows(ptrs, t.size(), max_points);
  std::string out = fmt::format("{{\"id\":{},\"title\":{},\"unit\":{},\"t\":{},\"series\":[",
                                json_string(id), json_string(title), json_string(unit),
                                json_numbers(pick(t, rows)));
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (i > 0) out += ',';
    out += fmt::format("{{\"label\":{},\"scale\":{},\"values\":{}}}", json_string(series[i].label),
                       json_string(series[i].scale), json_numbers(pick(series[i].values, rows)));
  }
  out += "],\"lines\":[";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += ',';
    out += fmt::format("{{\"label\":{},\"value\":{}}}", json_string(lines[i].first),
                       json_number(lines[i].second));
  }
  return out + "]}";
}

}  // namespace fuzzyforce::view
