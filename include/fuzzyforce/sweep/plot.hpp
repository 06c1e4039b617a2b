#pragma once
/// \file plot.hpp
/// The figure of a sweep, drawn by gnuplot run as a separate process from results.csv: a line
/// per value of the categorical axes (e.g. controller.type) for one numeric axis, a scatter for
/// random draws, a heatmap (one per categorical value) for two numeric axes.

#include <string>
#include <vector>

#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce {

/// require_gnuplot("--no-plot") (io/process.hpp): throws std::runtime_error naming the Debian
/// package gnuplot-nox when gnuplot is not on PATH.
void require_sweep_gnuplot();

/// Reads `out_dir`/results.csv, writes the plotted columns to `out_dir`/plot/*.dat and the
/// script `out_dir`/plot.gp, runs gnuplot there and returns the image files written (PNG and
/// SVG; none for PlotSpec::Kind::kNone). The plotted points are held in memory (three numbers a
/// row). Throws std::runtime_error when gnuplot fails (its output is in `out_dir`/plot.log).
std::vector<std::string> plot_sweep(const PlotSpec& plot, const std::string& out_dir);

}  // namespace fuzzyforce
