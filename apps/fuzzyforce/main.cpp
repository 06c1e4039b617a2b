// fuzzyforce: command-line front end. Every failure is one line on stderr, "error: ...", and a
// non-zero exit: 2 for bad input (scenario, arguments), 1 for a failed run or an I/O problem.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <unistd.h>
#include <string>
#include <vector>

#include "fuzzyforce/report/reproduce.hpp"
#include "fuzzyforce/report/robustness.hpp"
#include "cmd_arena.hpp"
#include "cmd_dynamics.hpp"
#include "cmd_robot.hpp"
#include "cmd_study.hpp"
#include "cmd_sweep.hpp"
#include "exit_codes.hpp"
#include "shipped.hpp"
#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/contact/registry.hpp"
#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/fuzzy/fll.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/sim/mujoco.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/view/run_view.hpp"
#include "fuzzyforce/sweep/progress.hpp"

namespace fs = std::filesystem;
using namespace fuzzyforce;

namespace {

void print_summary(const Scenario& sc, const Metrics& m) {
  fmt::print(
      "{}: {} controller, {} contact, {} steps in {:.3f} s ({:.1f}x real time)\n", sc.name,
      controller_name(sc.controller), contact_name(sc.contact), m.steps, m.wall_time_s,
      m.wall_time_s > 0 ? static_cast<double>(m.steps) * sc.simulation.dt / m.wall_time_s : 0.0);
  // the whole run first: the window below leaves out the start, where the landing peak is
  fmt::print("  whole run: peak normal force {:.4g} N at t = {:.4g} s{}\n", m.peak_force_N,
             m.peak_force_t_s,
             m.peak_force_N >= sc.force.max && m.peak_force_t_s < m.metrics_from_s
                 ? fmt::format(" (above force.max {:.4g} N, before the window)", sc.force.max)
                 : std::string());
  fmt::print("  over t >= {:.4g} s (metrics.from) to {:.4g} s:\n", m.metrics_from_s,
             sc.simulation.duration);
  for (const auto& [k, v] : m.numeric()) {
    if (k == "steps" || k == "wall_time_s" || k == "peak_force_N" || k == "peak_force_t_s" ||
        k == "metrics_from_s") {
      continue;
    }
    fmt::print("    {:<38} {:.6g}\n", k, v);
  }
  if (m.phases) {
    std::string phases;
    for (int i = 1; i < kPhaseCount; ++i) {
      const double t = m.phase_s[static_cast<std::size_t>(i)];
      if (t > 0.0) phases += fmt::format("{}{} {:.4g}", phases.empty() ? "" : ", ",
                                         kPhaseNames[static_cast<std::size_t>(i)], t);
    }
    fmt::print("  {:<40} {}\n", "phase_s", phases);
  }
  fmt::print("  {:<40} {}\n", "status", m.status);
  if (!m.safety_stop_reason.empty()) {
    fmt::print("  {:<40} {}\n", "safety_stop_reason", m.safety_stop_reason);
  }
  if (!m.ok && !m.failure.empty()) fmt::print("  {:<40} {}\n", "failure", m.failure);
  for (const auto& w : m.warnings) {
    if (w.rfind("no contact", 0) == 0) fmt::print("  {:<40} {}\n", "warning", w);
  }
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
    // what `fuzzyforce view` reads besides the results: the scenario as written and the --set
    view::write_run_provenance(out, path, sets);
  }
  const Metrics m = run_scenario(sc, opt);
  for (const auto& w : m.warnings) fmt::print(stderr, "warning: {}\n", w);
  print_summary(sc, m);
  if (!out.empty()) fmt::print("wrote {}/timeseries.csv and {}/metrics.json\n", out, out);
  if (m.status == "safety_stop") {
    fmt::print(stderr, "error: {}: safety stop: {}\n", path, m.safety_stop_reason);
    return kExitSafetyStop;
  }
  if (m.status == "no_contact") {
    fmt::print(stderr, "error: {}: no contact: {}\n", path, m.failure);
    return kExitNoContact;
  }
  if (!m.ok) {
    fmt::print(stderr, "error: {}: run failed: {}\n", path, m.failure);
    return kExitFailed;
  }
  return 0;
}

// the progress of reproduce and robustness: sweep's bar on stderr, one per phase, when stdout and
// stderr are terminals; nothing in a pipe or a file
StudyProgress terminal_progress(const std::string& command) {
  if (::isatty(STDOUT_FILENO) == 0 || ::isatty(STDERR_FILENO) == 0) return {};
  struct State {
    std::string phase;
    std::unique_ptr<SweepProgress> bar;
    std::size_t done = 0;
    ~State() {
      if (bar) bar->finish(done);
    }
  };
  auto state = std::make_shared<State>();
  return [state, command](const std::string& phase, std::size_t done, std::size_t total) {
    if (phase != state->phase || !state->bar) {
      if (state->bar) state->bar->finish(state->done);
      state->phase = phase;
      fmt::print(stderr, "{}: {}\n", command, phase);
      state->bar = std::make_unique<SweepProgress>(stderr, ProgressStyle::kBar, total, 0);
    }
    state->done = done;
    if (done == total) {
      state->bar->finish(done);
      state->bar.reset();
    } else {
      state->bar->update(done);
    }
  };
}

int cmd_reproduce(const std::string& study, const std::string& out, const std::string& scenarios,
                  int jobs, bool no_figures, bool no_html, bool force, bool no_real_arms) {
  if (study != "huang2003") {
    throw std::invalid_argument(
        fmt::format("reproduce: unknown study '{}', expected huang2003", study));
  }
  std::error_code ec;
  if (!force && fs::exists(fs::path(out) / "report.md", ec)) {
    throw std::invalid_argument(fmt::format(
        "{}: --out: the folder already holds a report; pass --force to overwrite it", out));
  }
  ReproduceOptions opt;
  opt.out_dir = out;
  opt.scenario_dir = cli::find_scenario_dir(scenarios);
  opt.jobs = jobs;
  opt.figures = !no_figures;
  opt.real_arms = !no_real_arms;
  opt.html = !no_html;
  opt.progress = terminal_progress("reproduce");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string table = reproduce_huang2003(opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}\n", table);
  fmt::print("report: {}/report.md{} ({:.1f} s)\n", out,
             opt.html ? fmt::format(" and {}/report.html", out) : "", wall);
  return 0;
}

int cmd_view(const std::string& dir, const std::string& out) {
  const std::string written = view::view_run_folder(dir, out);
  std::error_code ec;
  const auto bytes = fs::file_size(written, ec);
  fmt::print("wrote {} ({:.1f} MB)\n", written, ec ? 0.0 : static_cast<double>(bytes) / 1e6);
  return 0;
}

// every controller kind of the registry (control/registry.hpp): name, what it is, its own keys
int cmd_controllers() {
  for (const ControllerKind& k : controller_kinds()) {
    std::string keys;
    if (k.inertia) keys = "inertia";
    for (const std::string& key : k.keys) keys += (keys.empty() ? "" : ", ") + key;
    fmt::print("{}\n  {}\n  keys: {}{}\n", k.name, k.doc, keys.empty() ? "-" : keys,
               k.tunables.empty() ? "  (not tuned by the arena)" : "");
  }
  return 0;
}

int cmd_fll(const std::string& path) {
  const Scenario sc = load_scenario(path);
  fuzzy::RuleBase rb = [&] {
    try {
      return make_rule_base(sc.controller);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(fmt::format("{}: {}", path, e.what()));
    }
  }();
  fmt::print("{}", fuzzy::to_fll(rb, sc.name));
  return 0;
}

// the MuJoCo model the scenario's plant runs on with plant.engine: mujoco (docs/plants.md)
int cmd_mjcf(const std::string& path, const std::string& out, const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  write_file_atomic(out, mujoco_scene(load_scenario(path, overrides)));
  fmt::print("mjcf: {}\n", out);
  return 0;
}

int cmd_robustness(const std::string& out, const std::string& scenarios, int jobs) {
  RobustnessOptions opt;
  opt.out_file = out;
  opt.scenario_dir = cli::find_scenario_dir(scenarios);
  opt.jobs = jobs;
  opt.progress = terminal_progress("robustness");
  fmt::print("{}", robustness_study(opt));
  fmt::print("report: {}\n", out);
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

  std::string rep_study, rep_out = "out/huang2003", rep_scen;
  int rep_jobs = 0;
  bool rep_nofig = false, rep_nohtml = false, rep_force = false, rep_noarms = false;
  auto* rep = app.add_subcommand("reproduce", "reproduce a paper's study (huang2003)");
  rep->add_option("study", rep_study, "study name: huang2003")->required();
  rep->add_option("--out", rep_out, "output folder")->capture_default_str();
  rep->add_option("--scenarios", rep_scen, "folder with the shipped scenario files");
  rep->add_option("--jobs", rep_jobs, "worker threads (0: all cores)")->capture_default_str();
  rep->add_flag("--no-figures", rep_nofig, "skip gnuplot");
  rep->add_flag("--no-html", rep_nohtml, "skip report.html and the runs' viewer pages");
  rep->add_flag("--force", rep_force, "overwrite a report already in --out");
  rep->add_flag("--no-real-arms", rep_noarms, "skip the section On real arms (the 3-D scenarios)");

  std::string rob_out = "out/robustness.md", rob_scen;
  int rob_jobs = 0;
  auto* rob = app.add_subcommand("robustness", "margins under sensor, sampling, model and actuator imperfections");
  rob->add_option("--out", rob_out, "markdown file to write")->capture_default_str();
  rob->add_option("--scenarios", rob_scen, "folder with the shipped scenario files");
  rob->add_option("--jobs", rob_jobs, "worker threads (0: all cores)")->capture_default_str();

  std::string view_dir, view_out;
  auto* view = app.add_subcommand(
      "view", "write one self-contained HTML page (animation, plots, metrics) of a run folder");
  view->add_option("run_dir", view_dir, "a folder written by `fuzzyforce run SCENARIO --out DIR`")
      ->required();
  view->add_option("--out", view_out, "the HTML file to write (default: RUN_DIR/view.html)");

  auto* ctrls = app.add_subcommand(
      "controllers", "list the controller kinds (controller.type), each with its own keys");

  std::string fll_path;
  auto* fll = app.add_subcommand("fll", "print the scenario's rule base in fuzzylite's FLL format");
  fll->add_option("scenario", fll_path, "scenario YAML file with a fuzzy controller")->required();

  std::string mjcf_path, mjcf_out;
  std::vector<std::string> mjcf_sets;
  auto* mjcf = app.add_subcommand(
      "mjcf", "write the MuJoCo model (MJCF) the scenario's plant runs on plant.engine: mujoco");
  mjcf->add_option("scenario", mjcf_path, "scenario YAML file")->required();
  mjcf->add_option("--out", mjcf_out, "the MJCF file to write")->required();
  mjcf->add_option("--set", mjcf_sets, "override a scenario key: key.path=value (repeatable)");

  DynamicsCommand dyn;
  add_dynamics_command(app, dyn);
  RobotCommand robot_opts;
  add_robot_command(app, robot_opts);

  SweepCommands sweep_opts;
  add_sweep_commands(app, sweep_opts);

  ArenaCommands arena_opts;
  add_arena_commands(app, arena_opts);

  StudyCommands study_opts;
  add_study_commands(app, study_opts);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }

  bool handled = false;
  const int sweep_code = run_sweep_commands(sweep_opts, handled);
  if (handled) return sweep_code;
  const int arena_code = run_arena_commands(arena_opts, handled);
  if (handled) return arena_code;
  const int study_code = run_study_commands(study_opts, handled);
  if (handled) return study_code;

  try {
    if (*run) return cmd_run(run_path, run_out, run_sets, run_force);
    if (*rep) {
      return cmd_reproduce(rep_study, rep_out, rep_scen, rep_jobs, rep_nofig, rep_nohtml, rep_force,
                           rep_noarms);
    }
    if (*rob) return cmd_robustness(rob_out, rob_scen, rob_jobs);
    if (*fll) return cmd_fll(fll_path);
    if (*mjcf) return cmd_mjcf(mjcf_path, mjcf_out, mjcf_sets);
    if (*ctrls) return cmd_controllers();
    if (*view) return cmd_view(view_dir, view_out);
    if (*dyn.app) return run_dynamics(dyn);
    if (*robot_opts.app) return run_robot(robot_opts);
  } catch (...) {
    return report_current_exception();
  }
  return 0;
}
