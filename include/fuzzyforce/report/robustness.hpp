#pragma once
/// \file robustness.hpp
/// `fuzzyforce robustness`: how the fixed impedance and the fuzzy controller degrade under a real
/// robot's imperfections (sensor noise and delay, sampled control, model error, torque limits) on
/// the paper scenario, as contact-retention margins and minimum normal forces, written to
/// robustness.md. Every number comes from runs made by the command.

#include <string>

#include "fuzzyforce/report/reproduce.hpp"

namespace fuzzyforce {

struct RobustnessOptions {
  std::string out_file;      ///< the markdown file to write
  std::string scenario_dir;  ///< folder with huang2003-impedance.yaml and huang2003-fuzzy.yaml
  int jobs = 0;
  StudyProgress progress;    ///< empty: quiet
};

/// Runs the study and writes the report; returns a short plain-text table for the terminal.
std::string robustness_study(const RobustnessOptions& options);

}  // namespace fuzzyforce
