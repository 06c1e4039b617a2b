// report.html: the reproduction's figures as linked interactive plots
#include "fuzzyforce/report/report_html.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "fuzzyforce/report/reproduce.hpp"
#include "fuzzyforce/report/study.hpp"
#include "fuzzyforce/view/html.hpp"
#include "fuzzyforce/view/json.hpp"
#include "fuzzyforce/view/plot.hpp"
#include "fuzzyforce/view/run_view.hpp"

namespace fuzzyforce {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kFigurePoints = 6000;  // rows per figure (all environments together)

}  // namespace

void write_report_html(const ReportData& rd, const std::string& summary,
                       const std::vector<ReportRun>& runs) {
  namespace st = huang2003;
  const std::string dir = st::main_direction().key;
  const fs::path run_root = fs::path(rd.out_dir) / "runs";
  std::string figures = "[";
  std::string environments = "[";
  for (const auto& v : rd.variants) {
    if (environments.size() > 1) environments += ',';  // not `"," + string&&`: GCC 12 -Wrestrict
    environments += view::json_string(contact_title(v));
  }
  environments += "]";
  const auto lines = [](const Scenario& sc) {
    return std::vector<std::pair<std::string, double>>{
        {"f_dm", sc.force.desired}, {"f_max", sc.force.max}, {"f_min", sc.force.min}, {"0", 0.0}};
  };
  struct Fig {
    std::string id, title, unit, column, controller;
    bool force_lines;
  };
  const std::vector<Fig> figs{
      {"force_all_impedance", "Normal force under every environment, fixed impedance", "N", "fn",
       "impedance", true},
      {"force_all_fuzzy", "Normal force under every environment, fuzzy", "N", "fn", "fuzzy", true},
      {"dm_all_fuzzy", "Target damping d_m under every environment, fuzzy", "N s/m", "dm", "fuzzy",
       false},
  };
  std::vector<double> t;
  for (const Fig& f : figs) {
    std::vector<view::PlotSeries> series;
    for (const auto& v : rd.variants) {
      const std::string name = st::run_name(f.controller, v.key, dir);
      const view::RunTable ts = view::read_timeseries((run_root / name / "timeseries.csv").string());
      const auto* tc = ts.column("t");
      const auto* c = ts.column(f.column);
      if (tc == nullptr || c == nullptr) {
        throw std::invalid_argument(
            fmt::format("{}: no column t or {}", (run_root / name).string(), f.column));
      }
      // the runs share their sample times; a failed run stops early: pad with gaps
      if (t.size() < tc->size()) t = *tc;
      std::vector<double> values = *c;
      series.push_back({contact_title(v), std::move(values), ""});
    }
    for (auto& s : series) s.values.resize(t.size(), std::nan(""));
    if (figures.size() > 1) figures += ",";
    figures += view::plot_json(f.id, f.title, f.unit, t, series, kFigurePoints,
                               f.force_lines ? lines(rd.fuzzy)
                                             : std::vector<std::pair<std::string, double>>{});
  }
  figures += "]";
  std::string run_list = "[";
  for (const auto& r : runs) {
    if (run_list.size() > 1) run_list += ",";
    run_list += fmt::format(
        "{{\"name\":{},\"controller\":{},\"environment\":{},\"direction\":{},\"href\":{}}}",
        view::json_string(r.name), view::json_string(r.controller),
        view::json_string(r.environment), view::json_string(r.direction),
        view::json_string(r.has_view ? "runs/" + r.name + "/view.html" : ""));
  }
  run_list += "]";
  std::string pulse = "null";
  if (!rd.fuzzy.disturbances.empty()) {
    const auto& d = rd.fuzzy.disturbances[0];
    pulse = fmt::format("[{},{}]", view::json_number(d.start), view::json_number(d.start + d.duration));
  }
  const std::string title = "Reproduction of Huang, Ge, Lee (2003), Section 4";
  std::string json = "{";
  json += fmt::format("\"kind\":\"report\",\"title\":{},", view::json_string(title));
  json += fmt::format(
      "\"subtitle\":{},",
      view::json_string(fmt::format("{} environments, disturbance along the {}; the viewer pages "
                                    "of the runs are in the output folder of fuzzyforce "
                                    "reproduce (runs/NAME/view.html)",
                                    rd.variants.size(), st::main_direction().label)));
  json += "\"summary\":" + view::json_string(summary) + ",";
  json += "\"markdown\":\"report.md\",";
  json += "\"pulse\":" + pulse + ",";
  json += "\"environments\":" + environments + ",";
  json += "\"figures\":" + figures + ",";
  json += "\"runs\":" + run_list + "}";
  view::write_html_page((fs::path(rd.out_dir) / "report.html").string(), view::PageKind::kReport,
                        title, json);
}

}  // namespace fuzzyforce
