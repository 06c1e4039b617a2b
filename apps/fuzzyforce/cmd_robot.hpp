#pragma once
// fuzzyforce robot: the card of a URDF chain (model/card.hpp) as one JSON object, and --check,
// which exits 1 when a scenario on the chain would be refused.

#include <CLI/CLI.hpp>
#include <string>

/// The options of the subcommand, filled by CLI11.
struct RobotCommand {
  CLI::App* app = nullptr;
  std::string file;  ///< a URDF file
  std::string base, tip;
  bool check = false;
};

/// Adds `robot` to `app`, bound to `opts` (which must outlive the parse).
void add_robot_command(CLI::App& app, RobotCommand& opts);

/// Prints the card on stdout; returns 0, or with --check 1 when the card lists a refusal (each
/// also printed on stderr). Throws std::invalid_argument or SpecError (bad input, exit code 2
/// through report_current_exception) with a one-line message.
int run_robot(const RobotCommand& opts);
