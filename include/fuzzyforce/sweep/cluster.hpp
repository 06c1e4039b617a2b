#pragma once
/// \file cluster.hpp
/// Sweeps on a cluster (docs/sweeps.md, "On a Slurm cluster"): the layout of a cluster sweep
/// folder, its progress read from the shard folders, and the batch scripts that
/// `fuzzyforce sweep SWEEP --slurm` writes and submits. Nothing here talks to the scheduler;
/// the command line runs `sbatch` and `squeue`.
///
/// A cluster sweep folder DIR holds
/// - `slurm.json`: the sweep, its fingerprint, the run and shard counts, the last job ids;
/// - `slurm-array.sh`: the job array, task K runs shard K of N into `shards/K/` (`--resume`);
/// - `slurm-merge.sh`: the job that merges the shards into `DIR/results.csv` (and the figure);
/// - `shards/K/`: one sweep folder per shard (results.csv, sweep.json, the task's Slurm log);
/// - once merged, `results.csv`, `sweep.json` and the figure, as an unsharded sweep writes them.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzyforce {

/// Runs of shard `shard` of `shards` (run indices shard, shard + shards, ... below `runs`).
std::size_t shard_run_count(std::size_t runs, std::size_t shard, std::size_t shards);

/// `dir`/shards/`shard`: where task `shard` of a cluster sweep writes.
std::string shard_folder(const std::string& dir, std::size_t shard);

/// Progress of one shard folder, from its files.
struct ShardProgress {
  std::size_t shard = 0;
  std::size_t total = 0;  ///< runs of the shard
  std::size_t done = 0;   ///< distinct runs with a complete row in its results.csv
  bool started = false;   ///< the folder holds sweep.json and results.csv
  /// Non-empty when the folder holds another sweep or another shard: what it holds.
  std::string problem;
  bool complete() const { return started && problem.empty() && done == total; }
};

/// Progress of a sweep folder (a cluster folder with shards/, or a plain sweep folder), read
/// from its files only: nothing asks the scheduler.
struct ClusterStatus {
  std::string dir;
  std::string sweep;        ///< the sweep file, as the record or the shards name it
  std::string fingerprint;  ///< SweepSpec::fingerprint
  std::size_t runs = 0;     ///< runs of the whole sweep
  std::size_t shards = 1;
  bool cluster = false;  ///< the folder has shards/ (else a plain sweep folder: one "shard")
  std::vector<ShardProgress> shard;  ///< every shard 0..shards-1, started or not
  bool merged = false;               ///< DIR/results.csv holds every run of this sweep
  std::string array_job;             ///< the last submission's job ids (slurm.json), or empty
  std::string merge_job;

  std::size_t done() const;  ///< runs done over all shards (or merged)
};

/// Reads the progress of `dir`: the shard count and fingerprint from `dir`/slurm.json, else from
/// the first `dir`/shards/K/sweep.json, else from `dir`/sweep.json (a plain sweep folder).
/// Throws std::invalid_argument when `dir` holds none of them, ScenarioError for a malformed
/// one. Never writes (a shard being written meanwhile is counted up to its last whole line).
ClusterStatus cluster_status(const std::string& dir);

/// The report of `fuzzyforce sweep DIR --status`: a summary line, one line per shard
/// (`shard 1/4: 31/50 runs`, `not started`, `complete`), what is missing and how to continue.
std::string format_cluster_status(const ClusterStatus& status);

/// slurm.json: what a resubmission needs to know about an earlier one.
struct SlurmRecord {
  std::string sweep;  ///< the sweep file (absolute)
  std::string fingerprint;
  std::size_t runs = 0;
  std::size_t shards = 1;
  std::string array_job;  ///< job ids of the last submission ("" for none)
  std::string merge_job;
};
std::string slurm_record_json(const SlurmRecord& record);
/// Throws ScenarioError naming the file for anything malformed.
SlurmRecord read_slurm_record(const std::string& path);

/// The progress of cluster folder `dir` for the sweep that `record` describes (shard count,
/// fingerprint, runs), whether or not `dir`/slurm.json exists yet: the check before a
/// (re)submission. A shard folder of another sweep or shard is reported in its `problem`.
ClusterStatus cluster_status(const std::string& dir, const SlurmRecord& record);

/// What the batch scripts of a cluster sweep run, and what they ask Slurm for.
struct SlurmJob {
  std::string binary;        ///< fuzzyforce, as the compute nodes see it (absolute path)
  std::string sweep_file;    ///< absolute path
  std::string dir;           ///< the cluster sweep folder (absolute path)
  std::string name;          ///< --job-name of the array (the merge job adds "-merge")
  std::size_t shards = 1;    ///< N: array task K runs shard K/N
  bool whole_nodes = false;  ///< --nodes: each task a whole node (--nodes=1 --exclusive)
  int cpus_per_task = 0;     ///< --cpus-per-task (0: Slurm's default, one CPU)
  std::string partition;     ///< --partition (empty: the cluster's default)
  std::string time;          ///< --time of each job (empty: the partition's default)
  bool plot = true;          ///< the merge job draws the figure when gnuplot is on its node
  bool keep_timeseries = false;
};

/// Throws std::invalid_argument (one line naming the option) for values a batch script cannot
/// carry: a folder or file name with a newline or a backslash (Slurm's --output drops
/// backslashes), a partition or time limit with characters Slurm does not use there, a job
/// without shards, relative paths.
void check_slurm_job(const SlurmJob& job);

/// The job array script: `#SBATCH --array=<slurm_array_spec(shards)>`; task K runs
/// `fuzzyforce sweep SWEEP --shard K/N --out DIR/shards/K --jobs J --resume --no-plot` with J
/// from SLURM_CPUS_PER_TASK (else SLURM_CPUS_ON_NODE, else 1); its log is
/// DIR/shards/K/slurm-<array job>_K.out.
std::string slurm_array_script(const SlurmJob& job, const std::vector<std::size_t>& shards);

/// The merge script: `fuzzyforce merge DIR DIR/shards/0 ... --force`, with
/// `#SBATCH --dependency=afterany:<after_job>` when `after_job` is not empty. afterany (not
/// afterok): the merge runs once every task has ended, however it ended, and either writes
/// results.csv or fails naming the incomplete shards; with afterok a single failed task would
/// leave it pending for ever (DependencyNeverSatisfied) on clusters that keep such jobs.
std::string slurm_merge_script(const SlurmJob& job, const std::string& after_job);

/// Slurm's --array list for these task ids (sorted, distinct): "0-3", "1,3,5-7".
std::string slurm_array_spec(const std::vector<std::size_t>& shards);

/// A path as the value of an `#SBATCH --output=` line: double quotes (sbatch reads them), `"`
/// as `\"` and `%` as `%%` (Slurm's file name patterns). Throws std::invalid_argument for a
/// newline or a backslash, which no #SBATCH line can carry.
std::string sbatch_path(std::string_view path);

}  // namespace fuzzyforce
