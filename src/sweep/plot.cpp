// the sweep's figure: plotted columns out of results.csv, a gnuplot script, gnuplot run
#include "fuzzyforce/sweep/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/detail.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;
using Point = std::array<double, 3>;

double parse_value(const std::string& s) {
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : std::nan("");
}

std::size_t column(const std::vector<std::string>& header, const std::string& name,
                   const std::string& path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    throw std::runtime_error(fmt::format("{}: no column '{}' to plot", path, name));
  }
  return static_cast<std::size_t>(it - header.begin());
}

// a label usable in a file name
std::string file_label(const std::string& label) {
  std::string out;
  for (char c : label) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() ? std::string("all") : out;
}

// a gnuplot single-quoted string
std::string gp_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string number(double v) { return std::isfinite(v) ? format_number(v) : std::string("NaN"); }

// one output of each terminal: the body after `set output`
std::string both_terminals(const std::string& base, const std::string& body) {
  return fmt::format(
      "{2}set output '{0}.png'\n{1}\n{3}set output '{0}.svg'\nreplot\nunset output\n", base, body,
      gnuplot_terminal("pngcairo", "size 900,600"), gnuplot_terminal("svg", "size 900,600"));
}

}  // namespace

void require_sweep_gnuplot() { require_gnuplot("--no-plot"); }

std::vector<std::string> plot_sweep(const PlotSpec& plot, const std::string& out_dir) {
  if (plot.kind == PlotSpec::Kind::kNone) return {};
  const std::string csv = (fs::path(out_dir) / "results.csv").string();
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) {
    throw std::runtime_error(fmt::format("{}: cannot read", csv));
  }
  const std::vector<std::string> header = sweep_detail::csv_split(line);
  const std::size_t cx = column(header, plot.x, csv);
  const std::size_t cm = column(header, plot.metric, csv);
  const std::size_t cy = plot.y.empty() ? 0 : column(header, plot.y, csv);
  std::vector<std::size_t> cs;
  for (const std::string& s : plot.series) cs.push_back(column(header, s, csv));

  // plotted columns per series label, in the order labels first appear
  std::vector<std::string> labels;
  std::map<std::string, std::vector<Point>> groups;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = sweep_detail::csv_split(line);
    if (f.size() != header.size()) continue;
    std::string label;
    for (std::size_t k = 0; k < cs.size(); ++k) label += (k ? " / " : "") + f[cs[k]];
    if (!groups.count(label)) labels.push_back(label);
    const double y = plot.y.empty() ? 0.0 : parse_value(f[cy]);
    groups[label].push_back({parse_value(f[cx]), y, parse_value(f[cm])});
  }

  const fs::path data_dir = fs::path(out_dir) / "plot";
  fs::create_directories(data_dir);
  std::string script = fmt::format(
      "# written by fuzzyforce sweep from results.csv; rerun with: gnuplot plot.gp\n"
      "set datafile missing 'NaN'\nset grid\nset key outside right top\n");
  std::vector<std::string> images;
  const bool heatmap = plot.kind == PlotSpec::Kind::kHeatmap;
  std::string plots;
  for (const std::string& label : labels) {
    std::vector<Point>& pts = groups[label];
    std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) {
      return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1];
    });
    std::string text;
    for (const Point& p : pts) {
      text += heatmap ? fmt::format("{} {} {}\n", number(p[0]), number(p[1]), number(p[2]))
                      : fmt::format("{} {}\n", number(p[0]), number(p[2]));
    }
    const std::string data = "plot/" + file_label(label) + ".dat";
    write_file_atomic((fs::path(out_dir) / data).string(), text);
    const std::string title = label.empty() ? plot.metric : label;
    if (!heatmap) {
      const char* style = plot.kind == PlotSpec::Kind::kLine ? "linespoints" : "points pt 7 ps 0.5";
      plots += fmt::format("{}{} using 1:2 with {} title {}", plots.empty() ? "" : ", ",
                           gp_string(data), style, gp_string(title));
      continue;
    }
    const std::string ux = plot.log_x ? "(log10($1))" : "1";
    const std::string uy = plot.log_y ? "(log10($2))" : "2";
    const std::string base =
        label.empty() ? std::string("heatmap") : fmt::format("heatmap-{}", file_label(label));
    script += both_terminals(
        base, fmt::format("unset logscale\nset xlabel {}\nset ylabel {}\nset cblabel {}\n"
                          "set title {}\nset palette rgb 33,13,10\n"
                          "plot {} using {}:{}:3 with image notitle",
                          gp_string(plot.log_x ? "log10 " + plot.x : plot.x),
                          gp_string(plot.log_y ? "log10 " + plot.y : plot.y), gp_string(plot.label),
                          gp_string(title), gp_string(data), ux, uy));
    images.push_back(base + ".png");
    images.push_back(base + ".svg");
  }
  if (!heatmap) {
    if (plots.empty()) return {};
    script += both_terminals(
        "plot", fmt::format("{}set xlabel {}\nset ylabel {}\nset title {}\nplot {}",
                            plot.log_x ? "set logscale x\n" : "", gp_string(plot.x),
                            gp_string(plot.label), gp_string(plot.label + " vs " + plot.x), plots));
    images = {"plot.png", "plot.svg"};
  }
  const GnuplotRun run = run_gnuplot(out_dir, "plot.gp", script, "plot.log");
  if (!run.ok) throw std::runtime_error(run.message);
  return images;
}

}  // namespace fuzzyforce
