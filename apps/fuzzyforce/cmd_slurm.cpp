// fuzzyforce sweep SWEEP --slurm: the batch scripts of a cluster sweep, written into --out and
// submitted with sbatch; a resubmission runs only the shards that are not complete
#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cmd_sweep.hpp"
#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/cluster.hpp"
#include "fuzzyforce/sweep/spec.hpp"

using namespace fuzzyforce;

namespace {

namespace fs = std::filesystem;

// runs a shell command, its stdout and stderr into `output`; returns the exit status
// (127 when the shell found no such command)
int run_command(const std::string& command, std::string& output) {
  output.clear();
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) output.append(buf, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// sbatch --parsable SCRIPT from `dir`: the job id (its output is "id" or "id;cluster"); other
// lines it prints (warnings) go to stderr
std::string sbatch(const std::string& dir, const std::string& script) {
  const std::string command =
      fmt::format("cd {} && sbatch --parsable {}", shell_quote(dir), shell_quote(script));
  std::string output;
  const int status = run_command(command, output);
  std::vector<std::string> lines = split_lines(output);
  if (status == 127) {
    throw std::runtime_error(fmt::format(
        "sbatch: not found on PATH; --slurm needs Slurm's client commands on this machine (the "
        "Debian package slurm-client); --dry-run prints the scripts without submitting"));
  }
  if (status != 0 || lines.empty()) {
    throw std::runtime_error(fmt::format("sbatch {}: failed (exit status {}): {}", script, status,
                                         lines.empty() ? std::string("no output") : lines.back()));
  }
  std::string id = lines.back().substr(0, lines.back().find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error(fmt::format(
        "sbatch {}: expected a job id (sbatch --parsable), found '{}'", script, lines.back()));
  }
  lines.pop_back();
  for (const std::string& l : lines) fmt::print(stderr, "{}\n", l);
  return id;
}

// jobs of `ids` that squeue still lists (pending or running); none when squeue is missing or
// no longer knows them
std::vector<std::string> active_jobs(const std::vector<std::string>& ids) {
  std::string list;
  for (const std::string& id : ids) {
    if (!id.empty()) list += (list.empty() ? "" : ",") + id;
  }
  if (list.empty()) return {};
  std::string output;
  if (run_command(fmt::format("squeue --noheader --format=%i --jobs={}", list), output) != 0) {
    return {};
  }
  return split_lines(output);
}

std::string absolute_path(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) p = fs::absolute(path).lexically_normal();
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// what --force starts over from: every file a cluster sweep writes into DIR
void remove_cluster_files(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(fs::path(dir) / "shards", ec);
  for (const char* f : {"slurm.json", "results.csv", "sweep.json"}) {
    fs::remove(fs::path(dir) / f, ec);
  }
}

}  // namespace

int run_slurm_sweep(const SweepCommands& o) {
  if (!o.shard.empty()) {
    throw std::invalid_argument("--shard: not with --slurm (array task K runs shard K)");
  }
  if (o.max_runs > 0) throw std::invalid_argument("--max-runs: not with --slurm");
  const SweepSpec spec = load_sweep(o.file);
  const std::string dir =
      absolute_path(o.out.empty() ? (fs::path("out") / fs::path(o.file).stem()).string() : o.out);
  const std::string record_path = (fs::path(dir) / "slurm.json").string();
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::invalid_argument(fmt::format("{}: --out: expected a folder, found a file", dir));
  }

  // an earlier submission into this folder: the same sweep and shard count, no job left
  std::optional<SlurmRecord> old;
  if (fs::exists(record_path, ec)) old = read_slurm_record(record_path);
  std::size_t shards = o.nodes > 0 ? o.nodes : o.array;
  if (old && !o.force) {
    if (old->fingerprint != spec.fingerprint || old->runs != spec.run_count()) {
      throw std::invalid_argument(fmt::format(
          "{}: --slurm: expected the sweep this folder holds ({}, fingerprint {}), found {} "
          "(fingerprint {}); use another --out, or --force to start over",
          dir, old->sweep, old->fingerprint, o.file, spec.fingerprint));
    }
    if (shards == 0) shards = old->shards;
    if (shards != old->shards) {
      throw std::invalid_argument(fmt::format(
          "{}: --{} {}: expected the folder's {} shards (its finished runs belong to them); "
          "use another --out, or --force to start over",
          dir, o.nodes > 0 ? "nodes" : "array", shards, old->shards));
    }
  }
  if (shards == 0) {
    throw std::invalid_argument(
        "--slurm: expected --array N or --nodes N (the number of array tasks, one shard each)");
  }
  if (shards > spec.run_count()) {
    throw std::invalid_argument(
        fmt::format("--{} {}: expected at most {} array tasks (one run each at least)",
                    o.nodes > 0 ? "nodes" : "array", shards, spec.run_count()));
  }
  if (old && !o.dry_run) {
    const std::vector<std::string> active = active_jobs({old->array_job, old->merge_job});
    if (!active.empty()) {
      throw std::runtime_error(fmt::format(
          "{}: job {} of the last submission is still queued or running (squeue); wait for it "
          "to end or scancel it, then submit again",
          dir, active.front()));
    }
  }

  SlurmJob job;
  job.binary = absolute_path(fs::read_symlink("/proc/self/exe", ec).string());
  job.sweep_file = absolute_path(o.file);
  job.dir = dir;
  job.name = "ff-" + fs::path(o.file).stem().string();
  job.shards = shards;
  job.whole_nodes = o.nodes > 0;
  job.cpus_per_task = o.jobs;
  job.partition = o.partition;
  job.time = o.time;
  job.plot = !o.no_plot;
  job.keep_timeseries = o.keep_timeseries;
  check_slurm_job(job);

  SlurmRecord record;
  record.sweep = job.sweep_file;
  record.fingerprint = spec.fingerprint;
  record.runs = spec.run_count();
  record.shards = shards;
  // --force starts over: every shard is to do (the dry run only says so)
  if (o.force && !o.dry_run) remove_cluster_files(dir);
  ClusterStatus status;
  if (o.force) {
    status.shard.resize(shards);
    for (std::size_t k = 0; k < shards; ++k) status.shard[k].shard = k;
  } else {
    status = cluster_status(dir, record);
  }
  std::vector<std::size_t> todo;
  for (const ShardProgress& p : status.shard) {
    if (!p.problem.empty()) {
      throw std::invalid_argument(
          fmt::format("{}: shard {}/{} {}; use another --out, or --force to start over",
                      shard_folder(dir, p.shard), p.shard, shards, p.problem));
    }
    if (!p.complete()) todo.push_back(p.shard);
  }
  if (todo.empty() && status.merged) {
    fmt::print(
        "{}: all {} runs of the {} shards are done and merged into {}/results.csv; "
        "nothing to submit\n",
        dir, record.runs, shards, dir);
    return 0;
  }

  const std::string array_script = (fs::path(dir) / "slurm-array.sh").string();
  const std::string merge_script = (fs::path(dir) / "slurm-merge.sh").string();
  if (o.dry_run) {
    fmt::print(
        "# --dry-run: nothing is written or submitted. fuzzyforce sweep --slurm would "
        "write these two files\n# and submit them from {}.\n",
        dir);
    if (!todo.empty()) {
      fmt::print("\n# ==== {} (sbatch --parsable slurm-array.sh)\n{}", array_script,
                 slurm_array_script(job, todo));
    }
    fmt::print("\n# ==== {} (sbatch --parsable slurm-merge.sh)\n{}", merge_script,
               slurm_merge_script(job, todo.empty() ? "" : "<array job id>"));
    return 0;
  }

  fs::create_directories(dir, ec);
  for (const std::size_t k : todo) fs::create_directories(shard_folder(dir, k), ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create folder ({})", dir, ec.message()));
  if (!todo.empty()) {
    write_file_atomic(array_script, slurm_array_script(job, todo));
    record.array_job = sbatch(dir, "slurm-array.sh");
    write_file_atomic(record_path, slurm_record_json(record));
    fmt::print("array job {}: shard{} {} of {} ({} of {} runs to do) into {}/shards/K/\n",
               record.array_job, todo.size() == 1 ? "" : "s", slurm_array_spec(todo), shards,
               record.runs - status.done(), record.runs, dir);
  }
  write_file_atomic(merge_script, slurm_merge_script(job, record.array_job));
  try {
    record.merge_job = sbatch(dir, "slurm-merge.sh");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format(
        "{} (the array job {} was submitted; submit the merge later with: cd {} && sbatch "
        "slurm-merge.sh)",
        e.what(), record.array_job, shell_quote(dir)));
  }
  write_file_atomic(record_path, slurm_record_json(record));
  if (record.array_job.empty()) {
    fmt::print("merge job {}: {}/results.csv (every shard is complete)\n", record.merge_job, dir);
  } else {
    fmt::print("merge job {}: {}/results.csv once job {} has ended (afterany)\n", record.merge_job,
               dir, record.array_job);
  }
  fmt::print("progress: fuzzyforce sweep {} --status\n", shell_quote(dir));
  return 0;
}
