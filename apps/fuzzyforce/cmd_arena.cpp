// `fuzzyforce tune SCENARIO --controller TYPE` and `fuzzyforce arena`
#include "cmd_arena.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "exit_codes.hpp"
#include "shipped.hpp"
#include "fuzzyforce/arena/arena.hpp"
#include "fuzzyforce/arena/tune.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/spec.hpp"

namespace fs = std::filesystem;
using namespace fuzzyforce;

void add_arena_commands(CLI::App& app, ArenaCommands& c) {
  c.tune = app.add_subcommand(
      "tune", "tune a controller type's gains by the arena's bounded search (docs/arena/README.md)");
  c.tune->add_option("scenario", c.tune_scenario, "scenario YAML file (arm, surface, path)")
      ->required();
  c.tune->add_option("--controller", c.tune_type, "controller type to tune")->required();
  c.tune->add_option("--out", c.tune_out, "write the tuned controller fragment here (YAML)");
  c.tune->add_option("--set", c.tune_sets, "override a scenario key: key.path=value (repeatable)");
  c.tune->add_option("--jobs", c.tune_jobs, "worker threads (0: all cores)");
  c.tune->add_option("--budget", c.tune_budget, "cost evaluations in all (>= 1)")
      ->capture_default_str();
  c.tune->add_option("--seed", c.tune_seed, "seed of the random stage")->capture_default_str();

  c.arena = app.add_subcommand(
      "arena", "every controller x contact model x condition, side by side (docs/arena/README.md)");
  c.arena->add_option("--out", c.arena_out, "output folder (resumed when it holds this grid)")
      ->capture_default_str();
  c.arena->add_option("--jobs", c.arena_jobs, "worker threads (0: all cores)");
  c.arena->add_flag("--quick", c.arena_quick,
                    "the reduced grid: the paper's arm, rigid unilateral and Kelvin-Voigt 1e4");
  c.arena->add_flag("--no-panda", c.arena_no_panda, "leave out the Panda cells");
  c.arena->add_option("--scenarios", c.arena_scenarios, "folder with the shipped scenario files");
  c.arena->add_option("--tuned", c.arena_tuned,
                      "folder with the tuned fragments TYPE.yaml (default: docs/arena/tuned)");
}

namespace {

int run_tune(const ArenaCommands& c) {
  arena::TuneOptions o;
  o.scenario = c.tune_scenario;
  o.type = c.tune_type;
  for (const auto& s : c.tune_sets) o.sets.push_back(parse_override(s));
  o.search.budget = c.tune_budget;
  o.search.seed = c.tune_seed;
  o.search.jobs = c.tune_jobs;
  o.search.progress = isatty(fileno(stderr)) != 0;
  if (c.tune_budget == 0) throw std::invalid_argument("--budget: expected >= 1, found 0");
  const arena::TuneResult r = arena::tune(o);
  fmt::print(stderr, "{}: {} evaluations, cost {} (defaults {})\n", c.tune_type,
             r.search.evaluations, format_number(r.search.cost), format_number(r.default_cost));
  if (c.tune_out.empty()) {
    fmt::print("{}", r.fragment);
  } else {
    const fs::path p(c.tune_out);
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    write_file_atomic(c.tune_out, r.fragment);
    fmt::print("wrote {}\n", c.tune_out);
  }
  return 0;
}

int run_arena_cmd(const ArenaCommands& c) {
  arena::ArenaOptions o;
  o.out_dir = c.arena_out;
  o.jobs = c.arena_jobs;
  o.quick = c.arena_quick;
  o.panda = !c.arena_no_panda;
  o.scenario_dir = cli::find_scenario_dir(c.arena_scenarios);
  if (!c.arena_tuned.empty() && !fs::is_directory(c.arena_tuned)) {
    throw std::invalid_argument(
        fmt::format("{}: --tuned: expected a folder of tuned fragments, found none", c.arena_tuned));
  }
  o.tuned_dir = cli::find_tuned_dir(c.arena_tuned, o.scenario_dir);
  o.progress = isatty(fileno(stderr)) != 0 && isatty(fileno(stdout)) != 0;
  const arena::ArenaRun r = arena::run_arena(o);
  // the tables on a terminal; the warnings and the one-line summary always
  if (isatty(fileno(stdout)) != 0) fmt::print("{}", r.table);
  for (const std::string& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
  fmt::print("{}", r.summary);
  return 0;
}

}  // namespace

int run_arena_commands(const ArenaCommands& c, bool& handled) {
  handled = (c.tune != nullptr && *c.tune) || (c.arena != nullptr && *c.arena);
  if (!handled) return 0;
  try {
    if (*c.tune) return run_tune(c);
    return run_arena_cmd(c);
  } catch (...) {
    return report_current_exception();
  }
}
