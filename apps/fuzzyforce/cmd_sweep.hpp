#pragma once
// fuzzyforce sweep / fuzzyforce merge: parameter sweeps, Monte Carlo, margins, shard merging
// (docs/sweeps.md). main() adds the two subcommands and hands over when one of them was given.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

/// The options of both subcommands, filled by CLI11.
struct SweepCommands {
  CLI::App* sweep = nullptr;
  CLI::App* merge = nullptr;
  // sweep
  std::string file;
  std::string out;
  std::string shard;  ///< "K/N"
  int jobs = 0;
  std::size_t max_runs = 0;
  bool resume = false;
  bool force = false;
  bool no_plot = false;
  bool keep_timeseries = false;
  // sweep --slurm (cmd_slurm.cpp) and sweep DIR --status
  bool slurm = false;
  bool dry_run = false;
  bool status = false;
  std::size_t nodes = 0;  ///< --nodes N: N array tasks, each a whole node
  std::size_t array = 0;  ///< --array N: N array tasks of --jobs CPUs each
  std::string partition;
  std::string time;
  // merge
  std::string merge_out;
  std::vector<std::string> merge_dirs;
  bool merge_force = false;
  bool merge_no_plot = false;
  bool merge_allow_partial = false;
};

/// Adds `sweep` and `merge` to `app`, bound to `opts` (which must outlive the parse).
void add_sweep_commands(CLI::App& app, SweepCommands& opts);

/// Runs the subcommand that was parsed and sets `handled`; returns the exit code (0 ok,
/// 1 failure, 2 bad input, 130 interrupted by Ctrl-C, 143 stopped by SIGTERM). Prints its own "error: ..." lines.
/// Leaves `handled` false (and returns 0) when neither subcommand was given.
int run_sweep_commands(const SweepCommands& opts, bool& handled);

/// `fuzzyforce sweep SWEEP --slurm`: writes the batch scripts of a cluster sweep into --out and
/// submits them with sbatch (or prints them with --dry-run); resubmission runs only the
/// incomplete shards. Throws like the other commands (exit_codes.hpp). In cmd_slurm.cpp.
int run_slurm_sweep(const SweepCommands& opts);
