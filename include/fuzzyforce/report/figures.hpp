#pragma once
/// \file figures.hpp
/// Figures of the reproduction, drawn by gnuplot run as a separate process (PNG via pngcairo and
/// SVG); gnuplot reads the runs' timeseries.csv files directly.

#include <string>
#include <vector>

#include "fuzzyforce/report/markdown.hpp"

namespace fuzzyforce {

/// Writes figures.gp into rd.out_dir, runs gnuplot there and returns the figure base names
/// (each exists as NAME.png and NAME.svg). Throws std::runtime_error when gnuplot fails.
std::vector<std::string> make_figures(const ReportData& rd);

/// Caption of a figure base name.
std::string figure_caption(const std::string& name);

}  // namespace fuzzyforce
