#pragma once
// `fuzzyforce study unidirectional` (docs/controllers.md, section unidirectional)
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

struct StudyCommands {
  CLI::App* study = nullptr;
  CLI::App* unidirectional = nullptr;
  std::string scenario = "scenarios/huang2003-fuzzy.yaml";
  std::string out_dir = "out/unidirectional-study";
  std::string candidate = "controller={type: unidirectional}";
  std::vector<std::string> sets, only;
  int jobs = 0;
  double torque_limit = 10.0;
};

void add_study_commands(CLI::App& app, StudyCommands& c);
/// Runs the parsed command; `handled` false when `study` was not given.
int run_study_commands(const StudyCommands& c, bool& handled);
