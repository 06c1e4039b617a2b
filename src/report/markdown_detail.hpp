#pragma once
// markdown.cpp, markdown_setup.cpp and claims_outlook.cpp: the look-ups of ReportData they share
// (margins, runs, the slope study's cases) and the small text helpers of report.md. Private to
// ff_report.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <string>
#include <vector>

#include "fuzzyforce/report/markdown.hpp"
#include "fuzzyforce/report/study.hpp"

namespace fuzzyforce::report_detail {

namespace st = huang2003;

inline const MarginResult* find_margin(const ReportData& rd, const std::string& ctrl,
                                const std::string& variant, const std::string& study,
                                double value) {
  const auto it = rd.margins.find(st::margin_key(ctrl, variant, study, value));
  return it == rd.margins.end() ? nullptr : &it->second;
}

inline std::string margin_cell(const ReportData& rd, const std::string& ctrl, const std::string& variant,
                        const std::string& study, double value) {
  const MarginResult* r = find_margin(rd, ctrl, variant, study, value);
  return r ? format_margin(*r) : "-";
}

inline bool usable(const MarginResult* r) {
  return r && r->bracketed && std::isfinite(r->margin) && !r->opens_without_disturbance;
}

inline const Metrics& metrics_of(const ReportData& rd, const std::string& run) {
  static const Metrics empty;
  const auto it = rd.metrics.find(run);
  return it == rd.metrics.end() ? empty : it->second;
}

// the m_m of each controller's main margins: the shipped value, first of the inertia grid
inline double main_mm(const ReportData& rd, const std::string& ctrl) {
  return ctrl == "impedance" ? rd.impedance.controller.inertia : rd.fuzzy.controller.inertia;
}

// "a, b and c"
inline std::string and_list(const std::vector<std::string>& items) {
  if (items.empty()) return "";
  if (items.size() == 1) return items[0];
  std::vector<std::string> head(items.begin(), items.end() - 1);
  return fmt::format("{} and {}", fmt::join(head, ", "), items.back());
}

inline std::string joined(const std::vector<double>& v) { return fmt::format("{}", fmt::join(v, ", ")); }

// k_p = k_n as one number when they are equal, else "k_p / k_n"
inline std::string slopes(double k_p, double k_n) {
  return k_p == k_n ? fmt::format("{}", k_p) : fmt::format("{} / {}", k_p, k_n);
}

// the fuzzy runs of the membership-slope study: (label, run folder, margin study, margin value);
// the shipped slopes first, then the grid
struct SlopeCase {
  std::string label;
  std::string run;
  std::string study;
  double value;
};

inline std::vector<SlopeCase> slope_cases(const ReportData& rd, const std::string& variant) {
  const auto& z = rd.fuzzy.controller.fuzzy;
  std::vector<SlopeCase> out;
  out.push_back({slopes(z.k_p, z.k_n), st::run_name("fuzzy", variant, st::main_direction().key),
                 "m_m", main_mm(rd, "fuzzy")});
  for (double k : st::kSlopes) {
    out.push_back({fmt::format("{}", k), st::slope_run_name(k, variant), "k_p", k});
  }
  return out;
}

inline std::vector<std::string> slope_labels(const ReportData& rd) {
  std::vector<std::string> out;
  for (const auto& c : slope_cases(rd, "")) out.push_back(c.label);
  return out;
}

/// The set-up table of report.md: the paper's Section 4 against what was run (markdown_setup.cpp).
std::string setup_table(const ReportData& rd);

}  // namespace fuzzyforce::report_detail
