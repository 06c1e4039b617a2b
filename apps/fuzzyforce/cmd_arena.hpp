#pragma once
// `fuzzyforce tune` and `fuzzyforce arena` (docs/arena/README.md)
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

struct ArenaCommands {
  CLI::App* tune = nullptr;
  std::string tune_scenario, tune_type, tune_out;
  std::vector<std::string> tune_sets;
  int tune_jobs = 0;
  std::size_t tune_budget = 48;
  std::uint64_t tune_seed = 1;

  CLI::App* arena = nullptr;
  std::string arena_out = "out/arena", arena_scenarios, arena_tuned;
  int arena_jobs = 0;
  bool arena_quick = false, arena_no_panda = false;
};

void add_arena_commands(CLI::App& app, ArenaCommands& c);
/// Runs the parsed command; `handled` false when neither was given.
int run_arena_commands(const ArenaCommands& c, bool& handled);
