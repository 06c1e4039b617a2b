#pragma once
/// \file report_html.hpp
/// report.html of `reproduce huang2003`: the report's figures as interactive plots (every
/// environment on one plot, toggled from the legend, a zoom into the pulse), the claims table as
/// text, the runs with links to their viewer pages (runs/NAME/view.html, fuzzyforce view).

#include <string>
#include <vector>

#include "fuzzyforce/report/markdown.hpp"

namespace fuzzyforce {

/// A run of the report: its folder name under runs/ and what it is.
struct ReportRun {
  std::string name, controller, environment, direction;
  bool has_view = false;  ///< runs/NAME/view.html was written
};

/// Writes rd.out_dir/report.html from the runs in rd.out_dir/runs/. `summary`: the claims table
/// as text. Throws std::runtime_error (viewer bundle missing, I/O), std::invalid_argument (a
/// run's timeseries.csv unreadable).
void write_report_html(const ReportData& rd, const std::string& summary,
                       const std::vector<ReportRun>& runs);

}  // namespace fuzzyforce
