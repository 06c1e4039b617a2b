// cluster sweep folders: progress from the shard folders, slurm.json, the Slurm batch scripts
#include "fuzzyforce/sweep/cluster.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "fuzzyforce/io/json.hpp"
#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/schema/tree.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/results.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// a Slurm job name: letters, digits, '-', '_', '.'
std::string job_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() ? std::string("fuzzyforce") : out;
}

// the #SBATCH lines both jobs share: partition and time limit
std::string common_directives(const SlurmJob& job) {
  std::string out;
  if (!job.partition.empty()) out += fmt::format("#SBATCH --partition={}\n", job.partition);
  if (!job.time.empty()) out += fmt::format("#SBATCH --time={}\n", job.time);
  return out;
}

// each character of `value` a digit, a letter when `letters`, or one of `allowed`
void check_chars(std::string_view value, std::string_view option, bool letters,
                 std::string_view allowed, std::string_view what) {
  for (char c : value) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool ok =
        (c >= '0' && c <= '9') || (letters && letter) || allowed.find(c) != std::string_view::npos;
    if (!ok) {
      throw std::invalid_argument(
          fmt::format("{}: expected {}, found '{}'", option, what, std::string(value)));
    }
  }
}

// an --output value: the folder quoted by sbatch_path, then `pattern` whose '%' are Slurm's
std::string sbatch_output(const std::string& dir, std::string_view pattern) {
  const std::string quoted = sbatch_path(dir);
  return fmt::format("{}/{}\"", quoted.substr(0, quoted.size() - 1), pattern);
}

}  // namespace

std::size_t shard_run_count(std::size_t runs, std::size_t shard, std::size_t shards) {
  return shards == 0 || shard >= runs ? 0 : (runs - shard - 1) / shards + 1;
}

std::string shard_folder(const std::string& dir, std::size_t shard) {
  return (fs::path(dir) / "shards" / fmt::format("{}", shard)).string();
}

std::size_t ClusterStatus::done() const {
  if (merged) return runs;
  std::size_t n = 0;
  for (const ShardProgress& s : shard) n += s.problem.empty() ? s.done : 0;
  return n;
}

ClusterStatus cluster_status(const std::string& dir, const SlurmRecord& record) {
  ClusterStatus st;
  st.dir = dir;
  st.cluster = true;
  st.sweep = record.sweep;
  st.fingerprint = record.fingerprint;
  st.runs = record.runs;
  st.shards = record.shards;
  st.array_job = record.array_job;
  st.merge_job = record.merge_job;
  for (std::size_t k = 0; k < st.shards; ++k) {
    ShardProgress p;
    p.shard = k;
    p.total = shard_run_count(st.runs, k, st.shards);
    const fs::path folder(shard_folder(dir, k));
    if (is_file(folder / "sweep.json") && is_file(folder / "results.csv")) {
      p.started = true;
      const SweepInfo i = read_sweep_info((folder / "sweep.json").string());
      if (i.fingerprint != st.fingerprint || i.shard != k || i.shards != st.shards) {
        p.problem = fmt::format("holds shard {}/{} of {} (fingerprint {}), not of this sweep",
                                i.shard, i.shards, i.sweep, i.fingerprint);
      } else {
        p.done =
            count_done_runs((folder / "results.csv").string(), i.header, st.runs, k, st.shards);
      }
    }
    st.shard.push_back(p);
  }
  // merged: DIR/results.csv of this sweep, unsharded, with every run
  const fs::path root(dir);
  if (is_file(root / "sweep.json") && is_file(root / "results.csv")) {
    const SweepInfo i = read_sweep_info((root / "sweep.json").string());
    if (i.fingerprint == st.fingerprint && i.shards == 1) {
      st.merged =
          count_done_runs((root / "results.csv").string(), i.header, i.runs, 0, 1) == st.runs;
    }
  }
  return st;
}

ClusterStatus cluster_status(const std::string& dir) {
  const fs::path root(dir);
  const fs::path record = root / "slurm.json";
  if (is_file(record)) return cluster_status(dir, read_slurm_record(record.string()));
  std::error_code ec;
  if (fs::is_directory(root / "shards", ec)) {
    // a cluster folder run by hand (no record): the first shard that started names the sweep
    for (const auto& entry : fs::directory_iterator(root / "shards", ec)) {
      const fs::path info = entry.path() / "sweep.json";
      if (!is_file(info)) continue;
      const SweepInfo i = read_sweep_info(info.string());
      SlurmRecord r;
      r.sweep = i.sweep;
      r.fingerprint = i.fingerprint;
      r.runs = i.runs;
      r.shards = i.shards;
      return cluster_status(dir, r);
    }
  } else if (is_file(root / "sweep.json")) {
    // a plain sweep folder (or one shard's): itself the only "shard"
    const SweepInfo i = read_sweep_info((root / "sweep.json").string());
    ClusterStatus st;
    st.dir = dir;
    st.sweep = i.sweep;
    st.fingerprint = i.fingerprint;
    st.runs = i.runs;
    st.shards = i.shards;
    ShardProgress p;
    p.shard = i.shard;
    p.total = shard_run_count(i.runs, i.shard, i.shards);
    p.started = is_file(root / "results.csv");
    if (p.started) {
      p.done =
          count_done_runs((root / "results.csv").string(), i.header, i.runs, i.shard, i.shards);
    }
    st.shard.push_back(p);
    return st;
  }
  throw std::invalid_argument(fmt::format(
      "{}: --status: expected a sweep folder (slurm.json, shards/K/sweep.json or sweep.json), "
      "found none",
      dir));
}

std::string format_cluster_status(const ClusterStatus& st) {
  const std::size_t done = st.done();
  const double percent =
      st.runs > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(st.runs) : 100.0;
  std::string out;
  if (!st.cluster) {
    const ShardProgress& p = st.shard.front();
    out += fmt::format(
        "{}: {} of {} runs done ({:.0f}%) of {}", st.dir, p.done, p.total,
        p.total > 0 ? 100.0 * static_cast<double>(p.done) / static_cast<double>(p.total) : 100.0,
        st.sweep);
    if (st.shards > 1) out += fmt::format(", shard {}/{}", p.shard, st.shards);
    out += p.done == p.total ? "; complete\n" : "; continue with fuzzyforce sweep ... --resume\n";
    return out;
  }
  out += fmt::format(
      "{}: {} of {} runs done ({:.0f}%) in {} shards of {}; {}\n", st.dir, done, st.runs, percent,
      st.shards, st.sweep,
      st.merged ? fmt::format("merged into {}", (fs::path(st.dir) / "results.csv").string())
                : std::string("not merged"));
  std::vector<std::string> incomplete;
  for (const ShardProgress& p : st.shard) {
    std::string what;
    if (!p.problem.empty()) {
      what = p.problem;
    } else if (!p.started) {
      what = fmt::format("not started ({} runs)", p.total);
    } else if (p.complete()) {
      what = fmt::format("complete ({} runs)", p.total);
    } else {
      what = fmt::format("{}/{} runs", p.done, p.total);
    }
    out += fmt::format("  shard {}/{}: {}\n", p.shard, st.shards, what);
    if (!p.complete()) incomplete.push_back(fmt::format("{}", p.shard));
  }
  if (!st.array_job.empty() || !st.merge_job.empty()) {
    out += fmt::format("  last submission: array job {}, merge job {}\n",
                       st.array_job.empty() ? "-" : st.array_job,
                       st.merge_job.empty() ? "-" : st.merge_job);
  }
  if (!incomplete.empty()) {
    std::string list;
    for (const std::string& k : incomplete) list += (list.empty() ? "" : ", ") + k;
    if (st.array_job.empty() && st.merge_job.empty()) {
      // shards run by hand (no --slurm submission recorded)
      out += fmt::format(
          "  incomplete: shard{} {}; continue each with fuzzyforce sweep {} --shard K/{} --out "
          "{} --resume\n",
          incomplete.size() == 1 ? "" : "s", list, shell_quote(st.sweep), st.shards,
          shell_quote((fs::path(st.dir) / "shards").string()) + "/K");
    } else {
      out += fmt::format(
          "  incomplete: shard{} {}; the same fuzzyforce sweep --slurm command resubmits {} "
          "(when no job of it is still queued or running)\n",
          incomplete.size() == 1 ? "" : "s", list, incomplete.size() == 1 ? "it" : "them");
    }
  } else if (!st.merged) {
    out +=
        "  every shard is complete; the merge job (or the same fuzzyforce sweep --slurm "
        "command) writes results.csv\n";
  }
  return out;
}

std::string slurm_record_json(const SlurmRecord& r) {
  return fmt::format(
      "{{\n  \"sweep\": {},\n  \"fingerprint\": {},\n  \"runs\": {},\n  \"shards\": {},\n"
      "  \"array_job\": {},\n  \"merge_job\": {}\n}}\n",
      json_literal(r.sweep), json_literal(r.fingerprint), r.runs, r.shards, json_literal(r.array_job),
      json_literal(r.merge_job));
}

SlurmRecord read_slurm_record(const std::string& path) {
  const schema::TreeNode root = schema::parse_document(schema::read_scenario_file(path), path);
  const schema::Reader r(path);
  const schema::Field top{&root, "", root.where};
  r.require_map(top, "a map");
  r.check_keys(top, {"sweep", "fingerprint", "runs", "shards", "array_job", "merge_job"});
  const auto text = [&](const char* key) {
    const schema::Field f = r.child(top, key);
    if (f.node == nullptr || f.node->kind != schema::TreeNode::Kind::kScalar) {
      r.expected(f, "a string");
    }
    return f.node->text;
  };
  SlurmRecord rec;
  rec.sweep = text("sweep");
  rec.fingerprint = text("fingerprint");
  rec.runs = static_cast<std::size_t>(r.unsigned_integer(r.child(top, "runs"), "a run count"));
  rec.shards =
      static_cast<std::size_t>(r.unsigned_integer(r.child(top, "shards"), "a shard count"));
  if (rec.shards == 0) r.expected(r.child(top, "shards"), "a shard count >= 1");
  rec.array_job = text("array_job");
  rec.merge_job = text("merge_job");
  return rec;
}

void check_slurm_job(const SlurmJob& job) {
  if (job.shards == 0) {
    throw std::invalid_argument("--array: expected at least one array task, found 0");
  }
  for (const auto& [what, path] : {std::pair<const char*, const std::string&>{"--out", job.dir},
                                   {"the sweep file", job.sweep_file},
                                   {"the fuzzyforce binary", job.binary}}) {
    if (!fs::path(path).is_absolute()) {
      throw std::invalid_argument(
          fmt::format("{}: expected an absolute path, found '{}'", what, path));
    }
    if (path.find_first_of("\n\r") != std::string::npos) {
      throw std::invalid_argument(fmt::format(
          "{}: expected a path without a line break (a batch script line cannot hold it)", what));
    }
  }
  // the only path on an #SBATCH line: the logs under --out
  sbatch_path(job.dir);
  check_chars(job.partition, "--partition", true, "_-.,",
              "a Slurm partition name (letters, digits, _-.,)");
  if (job.time != "UNLIMITED" && job.time != "INFINITE") {
    check_chars(job.time, "--time", false, ":-",
                "a Slurm time limit such as 30, 2:00:00, 1-12:00:00 or UNLIMITED");
  }
  if (job.cpus_per_task < 0) {
    throw std::invalid_argument(
        fmt::format("--jobs: expected CPUs per array task >= 0, found {}", job.cpus_per_task));
  }
}

std::string slurm_array_spec(const std::vector<std::size_t>& shards) {
  std::string out;
  for (std::size_t i = 0; i < shards.size();) {
    std::size_t j = i;
    while (j + 1 < shards.size() && shards[j + 1] == shards[j] + 1) ++j;
    out += out.empty() ? "" : ",";
    out += j == i ? fmt::format("{}", shards[i]) : fmt::format("{}-{}", shards[i], shards[j]);
    i = j + 1;
  }
  return out;
}

std::string sbatch_path(std::string_view path) {
  if (path.find_first_of("\n\r\\") != std::string_view::npos) {
    throw std::invalid_argument(fmt::format(
        "--out: expected a folder name without a backslash or line break (Slurm's --output "
        "cannot name it), found '{}'",
        std::string(path)));
  }
  std::string out = "\"";
  for (char c : path) {
    if (c == '"')
      out += "\\\"";
    else if (c == '%')
      out += "%%";
    else
      out += c;
  }
  return out + "\"";
}

std::string slurm_array_script(const SlurmJob& job, const std::vector<std::size_t>& shards) {
  check_slurm_job(job);
  std::string resources;
  if (job.whole_nodes) resources += "#SBATCH --nodes=1\n#SBATCH --exclusive\n";
  resources += "#SBATCH --ntasks=1\n";
  if (job.cpus_per_task > 0)
    resources += fmt::format("#SBATCH --cpus-per-task={}\n", job.cpus_per_task);
  const std::string output = sbatch_output(job.dir, "shards/%a/slurm-%A_%a.out");
  return fmt::format(
      "#!/bin/bash\n"
      "# Written by fuzzyforce sweep --slurm (docs/sweeps.md). Task K of this job array runs\n"
      "# shard K of {shards} of the sweep into shards/K/ of the sweep folder, continuing what an\n"
      "# earlier task of that shard finished (--resume). To resume after a failure, run the\n"
      "# same fuzzyforce sweep --slurm command again: it submits the incomplete shards only.\n"
      "#SBATCH --job-name={name}\n"
      "#SBATCH --array={array}\n"
      "{resources}"
      "{common}"
      "#SBATCH --output={output}\n"
      "set -euo pipefail\n"
      "dir={dir}\n"
      "shard=\"${{SLURM_ARRAY_TASK_ID:?expected to run as a task of a Slurm job array}}\"\n"
      "jobs=\"${{SLURM_CPUS_PER_TASK:-${{SLURM_CPUS_ON_NODE:-1}}}}\"\n"
      "cd \"$dir\"\n"
      "exec {binary} sweep {sweep} --shard \"$shard/{shards}\" --out \"$dir/shards/$shard\" \\\n"
      "  --jobs \"$jobs\" --resume --no-plot{keep}\n",
      fmt::arg("shards", job.shards), fmt::arg("name", job_name(job.name)),
      fmt::arg("array", slurm_array_spec(shards)), fmt::arg("resources", resources),
      fmt::arg("common", common_directives(job)), fmt::arg("output", output),
      fmt::arg("dir", shell_quote(job.dir)), fmt::arg("binary", shell_quote(job.binary)),
      fmt::arg("sweep", shell_quote(job.sweep_file)),
      fmt::arg("keep", job.keep_timeseries ? " --keep-timeseries" : ""));
}

std::string slurm_merge_script(const SlurmJob& job, const std::string& after_job) {
  check_slurm_job(job);
  const std::string output = sbatch_output(job.dir, "slurm-merge-%j.out");
  const std::string dependency = after_job.empty()
                                     ? std::string()
                                     : fmt::format("#SBATCH --dependency=afterany:{}\n", after_job);
  const std::string plot = job.plot ? "plot=()\n"
                                      "if ! command -v gnuplot > /dev/null 2>&1; then\n"
                                      "  echo \"gnuplot not found on ${HOSTNAME:-this node}: "
                                      "merging without the figure\" >&2\n"
                                      "  plot=(--no-plot)\n"
                                      "fi\n"
                                    : "plot=(--no-plot)\n";
  return fmt::format(
      "#!/bin/bash\n"
      "# Written by fuzzyforce sweep --slurm (docs/sweeps.md). Merges the {shards} shard folders\n"
      "# into results.csv of the sweep folder once the array job has ended. afterany, not\n"
      "# afterok: it runs however the tasks ended, and then either writes results.csv or fails\n"
      "# naming the incomplete shards (see slurm-merge-<job>.out).\n"
      "#SBATCH --job-name={name}-merge\n"
      "{dependency}"
      "#SBATCH --ntasks=1\n"
      "{common}"
      "#SBATCH --output={output}\n"
      "set -euo pipefail\n"
      "dir={dir}\n"
      "{plot}"
      "shards=()\n"
      "for ((k = 0; k < {shards}; ++k)); do shards+=(\"$dir/shards/$k\"); done\n"
      "cd \"$dir\"\n"
      "status=0\n"
      "{binary} merge \"$dir\" \"${{shards[@]}}\" --force ${{plot[@]+\"${{plot[@]}}\"}} || "
      "status=$?\n"
      "if [ \"$status\" != 0 ]; then\n"
      "  echo {hint} >&2\n"
      "fi\n"
      "exit \"$status\"\n",
      fmt::arg("shards", job.shards), fmt::arg("name", job_name(job.name)),
      fmt::arg("dependency", dependency), fmt::arg("common", common_directives(job)),
      fmt::arg("output", output), fmt::arg("dir", shell_quote(job.dir)), fmt::arg("plot", plot),
      fmt::arg("binary", shell_quote(job.binary)),
      fmt::arg("hint", shell_quote(fmt::format(
                           "not merged: submit the same fuzzyforce sweep --slurm command again "
                           "to run the incomplete shards (fuzzyforce sweep {} --status lists "
                           "them)",
                           shell_quote(job.dir)))));
}

}  // namespace fuzzyforce
