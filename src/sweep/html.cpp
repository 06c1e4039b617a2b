// sweep.html: sortable results and the interactive figure
#include "fuzzyforce/sweep/html.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/view/html.hpp"
#include "fuzzyforce/view/json.hpp"
#include "fuzzyforce/view/plot.hpp"

namespace fuzzyforce {

namespace {


double number(const std::string& s) {
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : std::nan("");
}

}  // namespace

bool write_sweep_html(const PlotSpec& plot, const std::string& out_dir, const std::string& title) {
  namespace fs = std::filesystem;
  try {
    view::viewer_bundle_path();
  } catch (const std::runtime_error&) {
    return false;
  }
  const fs::path results = fs::path(out_dir) / "results.csv";
  std::ifstream in(results);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", results.string()));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (header.empty()) {
      header = sweep_detail::csv_split(line);
    } else {
      auto f = sweep_detail::csv_split(line);
      f.resize(header.size());
      rows.push_back(std::move(f));
    }
  }
  const auto col = [&](const std::string& name) -> long {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<long>(it - header.begin());
  };
  std::string figures = "[";
  const long cx = col(plot.x), cy = col(plot.metric);
  if ((plot.kind == PlotSpec::Kind::kLine || plot.kind == PlotSpec::Kind::kScatter) && cx >= 0 &&
      cy >= 0) {
    // the x values of every series together (aligned), each series NaN where it has no run
    std::vector<double> xs;
    std::map<std::string, std::map<double, double>> groups;
    for (const auto& r : rows) {
      const double x = number(r[static_cast<std::size_t>(cx)]);
      const double y = number(r[static_cast<std::size_t>(cy)]);
      if (!std::isfinite(x)) continue;
      std::string key;
      for (const auto& s : plot.series) {
        const long c = col(s);
        if (c >= 0) key += (key.empty() ? "" : ", ") + s + " = " + r[static_cast<std::size_t>(c)];
      }
      groups[key.empty() ? plot.label : key][x] = y;
      xs.push_back(x);
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<view::PlotSeries> series;
    for (const auto& [key, points] : groups) {
      view::PlotSeries s{key, {}, ""};
      for (const double x : xs) {
        const auto it = points.find(x);
        s.values.push_back(it == points.end() ? std::nan("") : it->second);
      }
      series.push_back(std::move(s));
    }
    std::string fig = view::plot_json("sweep", plot.label.empty() ? plot.metric : plot.label, "",
                                      xs, series, 20000, {});
    // the x axis is the swept column, not t; logarithmic as in the static figure (x > 0 only)
    const bool log_x = plot.log_x && !xs.empty() && xs.front() > 0.0;
    fig.insert(fig.size() - 1, fmt::format(",\"x_label\":{},\"sync\":\"sweep\",\"log_x\":{}",
                                           view::json_string(plot.x), log_x));
    figures += fig;
  }
  figures += "]";
  std::string json = "{\"kind\":\"sweep\",\"title\":" + view::json_string(title) + ",";
  json += "\"subtitle\":" + view::json_string(fmt::format("{} runs from {}", rows.size(), results.string())) + ",";
  json += "\"figures\":" + figures + ",\"header\":";
  // a comma, then the string, appended one at a time (`"," + std::string&&` trips GCC 12's
  // -Wrestrict, a false positive)
  const auto strings = [&json](const std::vector<std::string>& list) {
    json += '[';
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i > 0) json += ',';
      json += view::json_string(list[i]);
    }
    json += ']';
  };
  strings(header);
  json += ",\"rows\":[";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r > 0) json += ',';
    strings(rows[r]);
  }
  json += "]}";
  view::write_html_page((fs::path(out_dir) / "sweep.html").string(), view::PageKind::kSweep, title,
                        json);
  return true;
}

}  // namespace fuzzyforce
