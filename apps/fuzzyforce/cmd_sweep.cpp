// fuzzyforce sweep and fuzzyforce merge
#include "cmd_sweep.hpp"
#include "exit_codes.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <csignal>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sweep/cluster.hpp"
#include "fuzzyforce/sweep/runner.hpp"
#include "fuzzyforce/sweep/spec.hpp"

using namespace fuzzyforce;

namespace {

// the first SIGINT (Ctrl-C) or SIGTERM (scancel, a time limit, a shutdown): stop starting runs;
// the handler then resets itself, so a second one kills. Exit status 128 + the signal.
std::atomic<bool> stop_requested{false};
std::atomic<int> stop_signal{0};

void on_stop_signal(int sig) {
  stop_requested.store(true);
  stop_signal.store(sig);
  static constexpr char kInt[] =
      "\ninterrupted: finishing the running runs and writing results.csv (Ctrl-C again to "
      "abort)\n";
  static constexpr char kTerm[] =
      "\nSIGTERM: finishing the running runs and writing results.csv\n";
  const char* message = sig == SIGINT ? kInt : kTerm;
  const std::size_t size = sig == SIGINT ? sizeof kInt - 1 : sizeof kTerm - 1;
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, message, size);
}

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void parse_shard(const std::string& text, std::size_t& k, std::size_t& n) {
  const std::size_t slash = text.find('/');
  const auto number = [](std::string_view s, std::size_t& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), k) ||
      !number(std::string_view(text).substr(slash + 1), n) || n == 0 || k >= n) {
    throw std::invalid_argument(
        fmt::format("--shard: expected K/N with 0 <= K < N (e.g. 0/4), found '{}'", text));
  }
}

int cmd_sweep(const SweepCommands& o) {
  if (o.status) {
    fmt::print("{}", format_cluster_status(cluster_status(o.file)));
    return 0;
  }
  if (o.slurm) return run_slurm_sweep(o);
  const SweepSpec spec = load_sweep(o.file);
  SweepOptions opt;
  opt.out_dir = o.out.empty()
                    ? (std::filesystem::path("out") / std::filesystem::path(o.file).stem()).string()
                    : o.out;
  opt.jobs = o.jobs;
  if (!o.shard.empty()) parse_shard(o.shard, opt.shard, opt.shards);
  opt.resume = o.resume;
  opt.force = o.force;
  opt.plot = !o.no_plot;
  opt.keep_timeseries = o.keep_timeseries;
  opt.max_runs = o.max_runs;
  opt.stop = &stop_requested;
  install_stop_signals();
  const SweepSummary s = run_sweep(spec, opt);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  for (const std::string& w : s.warnings) fmt::print(stderr, "warning: run rejected: {}\n", w);
  const double rate = s.wall_s > 0.0 ? static_cast<double>(s.done_now) / s.wall_s : 0.0;
  fmt::print("{}: {} of {} runs in {} ({} new in {:.1f} s, {:.1f} runs/s)\n", o.file,
             s.done_before + s.done_now, s.total, s.results, s.done_now, s.wall_s, rate);
  if (s.failed + s.invalid + s.not_bracketed > 0) {
    fmt::print("  failed {}, invalid {}, not bracketed {}\n", s.failed, s.invalid, s.not_bracketed);
  }
  for (const std::string& image : s.images) fmt::print("  figure {}/{}\n", opt.out_dir, image);
  if (stop_requested.load()) {
    fmt::print(stderr, "error: interrupted: {} of {} runs in {}; continue with --resume\n",
               s.done_before + s.done_now, s.total, s.results);
    return 128 + stop_signal.load();
  }
  if (s.interrupted) {
    fmt::print("  stopped after --max-runs {}; continue with --resume\n", o.max_runs);
  }
  return 0;
}

int cmd_merge(const SweepCommands& o) {
  MergeOptions opt;
  opt.out_dir = o.merge_out;
  opt.shard_dirs = o.merge_dirs;
  opt.force = o.merge_force;
  opt.plot = !o.merge_no_plot;
  opt.allow_partial = o.merge_allow_partial;
  const MergeSummary s = merge_sweep(opt);
  fmt::print("merged {} shard folders: {} runs in {}\n", o.merge_dirs.size(), s.rows, s.results);
  if (!s.missing.empty()) {
    std::string list;
    for (const std::string& m : s.missing) list += (list.empty() ? "" : "; ") + m;
    fmt::print(stderr, "warning: --allow-partial: {} of {} runs merged, missing: {}\n", s.rows,
               s.runs, list);
  }
  for (const std::string& image : s.images) fmt::print("  figure {}/{}\n", opt.out_dir, image);
  return 0;
}

}  // namespace

void add_sweep_commands(CLI::App& app, SweepCommands& o) {
  o.sweep = app.add_subcommand("sweep", "run a parameter sweep, Monte Carlo or margin search");
  o.sweep->add_option("sweep", o.file,
                      "sweep YAML file (docs/sweeps.md); with --status a sweep folder")
      ->required();
  o.sweep->add_option("--out", o.out, "output folder (default: out/<sweep file name>)");
  o.sweep->add_option("--jobs", o.jobs, "worker threads (0: all cores)")->capture_default_str();
  o.sweep->add_option("--shard", o.shard, "run only every N-th run starting at K: K/N");
  o.sweep->add_flag("--resume", o.resume, "keep the rows of results.csv, run the missing ones");
  o.sweep->add_flag("--force", o.force, "start over when --out holds results");
  o.sweep->add_flag("--no-plot", o.no_plot, "skip the gnuplot figure");
  o.sweep->add_flag("--keep-timeseries", o.keep_timeseries,
                    "write each run's timeseries.csv and metrics.json to OUT/runs/<run>/");
  o.sweep->add_option("--max-runs", o.max_runs, "stop after this many new runs (0: no limit)");
  CLI::Option* status = o.sweep->add_flag(
      "--status", o.status, "report the progress of the sweep folder SWEEP (a --slurm --out folder)");
  CLI::Option* slurm = o.sweep->add_flag(
      "--slurm", o.slurm,
      "write and submit a Slurm job array (task K: shard K of N into OUT/shards/K/) and a merge "
      "job; --jobs is the CPUs of each task");
  slurm->excludes(status);
  CLI::Option* nodes =
      o.sweep->add_option("--nodes", o.nodes, "with --slurm: N array tasks, each a whole node")
          ->needs(slurm);
  o.sweep->add_option("--array", o.array, "with --slurm: N array tasks of --jobs CPUs each")
      ->needs(slurm)
      ->excludes(nodes);
  o.sweep->add_option("--partition", o.partition, "with --slurm: sbatch --partition")
      ->needs(slurm);
  o.sweep->add_option("--time", o.time, "with --slurm: sbatch --time of each job (e.g. 2:00:00)")
      ->needs(slurm);
  o.sweep->add_flag("--dry-run", o.dry_run,
                    "with --slurm: print the batch scripts, write and submit nothing")
      ->needs(slurm);

  o.merge = app.add_subcommand("merge", "join the shard folders of a sweep into one");
  o.merge->add_option("out", o.merge_out, "output folder for the merged results.csv")->required();
  o.merge->add_option("shard_dirs", o.merge_dirs, "the shard folders (--out of each shard)")
      ->required();
  o.merge->add_flag("--force", o.merge_force, "overwrite results.csv in OUT");
  o.merge->add_flag("--no-plot", o.merge_no_plot, "skip the gnuplot figure");
  o.merge->add_flag("--allow-partial", o.merge_allow_partial,
                    "merge the shards and runs that exist and say what is missing");
}

int run_sweep_commands(const SweepCommands& o, bool& handled) {
  handled = (o.sweep != nullptr && o.sweep->parsed()) || (o.merge != nullptr && o.merge->parsed());
  if (!handled) return 0;
  try {
    return o.sweep->parsed() ? cmd_sweep(o) : cmd_merge(o);
  } catch (...) {
    return report_current_exception();
  }
}
