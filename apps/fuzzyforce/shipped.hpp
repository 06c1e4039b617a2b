#pragma once
/// \file shipped.hpp
/// Where the command line finds what ships with it (the scenario files, the arena's tuned
/// gains), from any working folder: in a source tree, next to an installed binary, or where the
/// user says.

#include <string>

namespace fuzzyforce::cli {

/// The shipped scenarios: `given` (--scenarios), else $FUZZYFORCE_SCENARIOS, else ./scenarios,
/// else the installed copy next to this binary (BIN/../share/fuzzyforce/scenarios), else the
/// source tree this binary was built from.
std::string find_scenario_dir(const std::string& given);

/// The arena's released tuned gains (TYPE.yaml fragments of `fuzzyforce tune`): `given`
/// (--tuned), else docs/arena/tuned beside the scenario folder in use (a source tree), else the
/// installed copy next to this binary (BIN/../share/fuzzyforce/arena/tuned), else the source
/// tree this binary was built from. Empty when none exists (every entry then runs at its
/// defaults, and the arena says so).
std::string find_tuned_dir(const std::string& given, const std::string& scenario_dir);

}  // namespace fuzzyforce::cli
