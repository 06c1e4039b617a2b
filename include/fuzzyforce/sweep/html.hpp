#pragma once
/// \file html.hpp
/// sweep.html: the results table of a sweep folder (sortable by any column) and the sweep's
/// figure as an interactive plot (line and scatter figures: one series per value of the series
/// columns, zoom; heatmaps: the table only). One self-contained page (view/html.hpp).

#include <string>

#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce {

/// Writes OUT_DIR/sweep.html from OUT_DIR/results.csv. Returns false (and writes nothing) when
/// the viewer bundle is missing; throws std::runtime_error for I/O.
bool write_sweep_html(const PlotSpec& plot, const std::string& out_dir, const std::string& title);

}  // namespace fuzzyforce
