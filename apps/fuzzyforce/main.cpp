// fuzzyforce: command-line front end. Every failure is one line on stderr, "error: ...", and a
// non-zero exit: 2 for bad input (scenario, arguments), 1 for a failed run or an I/O problem.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"

namespace fs = std::filesystem;
using namespace fuzzyforce;

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailed = 1;

void print_summary(const Scenario& sc, const Metrics& m) {
  fmt::print("{}: {} controller, {} contact, {} steps in {:.3f} s ({:.1f}x real time)\n", sc.name,
             sc.controller.type, sc.contact.model == ContactModelType::kKelvinVoigt ? "kelvin_voigt"
             : sc.contact.model == ContactModelType::kHuntCrossley                 ? "hunt_crossley"
             : sc.contact.model == ContactModelType::kRigidBilateral               ? "rigid_bilateral"
                                                                                   : "rigid_unilateral",
             m.steps, m.wall_time_s,
             m.wall_time_s > 0 ? static_cast<double>(m.steps) * sc.simulation.dt / m.wall_time_s : 0.0);
  for (const auto& [k, v] : m.numeric()) {
    if (k == "steps" || k == "wall_time_s") continue;
    fmt::print("  {:<40} {:.6g}\n", k, v);
  }
  fmt::print("  {:<40} {}\n", "status", m.status);
  if (!m.ok) fmt::print("  {:<40} {}\n", "failure", m.failure);
}

// refuse to overwrite earlier results unless --force; create the folder
void prepare_out_dir(const std::string& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::runtime_error(fmt::format("{}: --out: expected a folder, found a file", dir));
  }
  if (!force && (fs::exists(fs::path(dir) / "timeseries.csv", ec) ||
                 fs::exists(fs::path(dir) / "metrics.json", ec))) {
    throw std::invalid_argument(fmt::format(
        "{}: --out: the folder already holds results; pass --force to overwrite them", dir));
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create folder ({})", dir, ec.message()));
}

int cmd_run(const std::string& path, const std::string& out, const std::vector<std::string>& sets,
            bool force) {
  std::vector<Override> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  const Scenario sc = load_scenario(path, overrides);
  RunOptions opt;
  if (!out.empty()) {
    prepare_out_dir(out, force);
    opt.out_dir = out;
  }
  const Metrics m = run_scenario(sc, opt);
  print_summary(sc, m);
  if (!out.empty()) fmt::print("wrote {}/timeseries.csv and {}/metrics.json\n", out, out);
  if (!m.ok) {
    fmt::print(stderr, "error: {}: run failed: {}\n", path, m.failure);
    return kExitFailed;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fuzzyforce: unidirectional force control of constrained robot manipulators"};
  app.require_subcommand(1);

  std::string run_path, run_out;
  std::vector<std::string> run_sets;
  bool run_force = false;
  auto* run = app.add_subcommand("run", "simulate one scenario file");
  run->add_option("scenario", run_path, "scenario YAML file")->required();
  run->add_option("--out", run_out, "folder for timeseries.csv and metrics.json");
  run->add_option("--set", run_sets, "override a scenario key: key.path=value (repeatable)");
  run->add_flag("--force", run_force, "overwrite results already in --out");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }

  try {
    if (*run) return cmd_run(run_path, run_out, run_sets, run_force);
  } catch (const ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitFailed;
  }
  return 0;
}
