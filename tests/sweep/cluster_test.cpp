// cluster sweeps: the Slurm batch scripts (run through bash with a stand-in binary), --array
// lists, quoting, progress from shard folders, merge's refusals and --allow-partial
#include "fuzzyforce/sweep/cluster.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sweep/results.hpp"
#include "fuzzyforce/sweep/runner.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;

const std::string kFuzzy = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";

// every folder name a user might pick and a script could get wrong
const std::string kOddName = "o d's \"q\" 50% $HOME `x` *";

std::string tmp_dir(const std::string& name) {
  const fs::path p = fs::path(FF_BINARY_DIR) / "test-sweep-cluster" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

// the shell command's exit status
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// the "#SBATCH ..." lines sbatch reads: those before the first command line
std::vector<std::string> directives(const std::string& script) {
  std::vector<std::string> out;
  for (const std::string& line : split(script, '\n')) {
    if (line.rfind("#SBATCH ", 0) == 0) {
      out.push_back(line.substr(8));
    } else if (!line.empty() && line[0] != '#') {
      break;
    }
  }
  return out;
}

// the value of --name in the #SBATCH lines, or "<none>"
std::string directive(const std::string& script, const std::string& name) {
  for (const std::string& d : directives(script)) {
    if (d.rfind(name + "=", 0) == 0) return d.substr(name.size() + 1);
    if (d == name) return "";
  }
  return "<none>";
}

// what sbatch and Slurm make of an --output value: sbatch's double quotes (\" inside), then
// the file name patterns %a, %A, %j and %%
std::string slurm_output_path(const std::string& value, std::size_t task, std::size_t job) {
  std::string unquoted;
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
    for (std::size_t i = 1; i + 1 < value.size(); ++i) {
      if (value[i] == '\\' && i + 2 < value.size()) ++i;
      unquoted += value[i];
    }
  } else {
    unquoted = value;
  }
  std::string out;
  for (std::size_t i = 0; i < unquoted.size(); ++i) {
    if (unquoted[i] != '%' || i + 1 == unquoted.size()) {
      out += unquoted[i];
      continue;
    }
    const char c = unquoted[++i];
    if (c == '%')
      out += '%';
    else if (c == 'a')
      out += std::to_string(task);
    else if (c == 'A' || c == 'j')
      out += std::to_string(job);
    else
      out += std::string("%") + c;
  }
  return out;
}

// a stand-in for fuzzyforce at an odd path: writes its working directory and then each
// argument on its own line to $FF_ARGS, exits with $FF_EXIT
std::string fake_binary(const std::string& dir) {
  const std::string bin = dir + "/bin dir's/fuzzy force";
  fs::create_directories(fs::path(bin).parent_path());
  write(bin,
        "#!/bin/bash\n{ pwd; printf '%s\\n' \"$@\"; } > \"$FF_ARGS\"\nexit \"${FF_EXIT:-0}\"\n");
  fs::permissions(bin, fs::perms::owner_all);
  return bin;
}

SlurmJob odd_job(const std::string& root) {
  SlurmJob job;
  job.binary = fake_binary(root);
  job.sweep_file = root + "/the sweep's file.yaml";
  job.dir = root + "/" + kOddName;
  fs::create_directories(job.dir);
  job.name = "ff-test";
  job.shards = 4;
  return job;
}

// runs `script` with bash and `env` (NAME=value words, already quoted), returns the
// stand-in's record: working directory, then the arguments
std::vector<std::string> run_script(const std::string& root, const std::string& script,
                                    const std::string& env, int* status = nullptr) {
  const std::string path = root + "/script.sh";
  const std::string args = root + "/args.txt";
  write(path, script);
  fs::remove(args);
  const int s = shell(
      "env -u SLURM_ARRAY_TASK_ID -u SLURM_CPUS_PER_TASK -u SLURM_CPUS_ON_NODE "
      "FF_ARGS=" +
      shell_quote(args) + " " + env + " /bin/bash " + shell_quote(path) + " 2> " +
      shell_quote(root + "/script-err.txt"));
  if (status != nullptr) *status = s;
  return split(read(args), '\n');
}

TEST(SlurmArraySpec, ListsRangesAndSinglesThatExpandBackToTheTasks) {
  EXPECT_EQ(slurm_array_spec({}), "");
  EXPECT_EQ(slurm_array_spec({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(slurm_array_spec({1, 3}), "1,3");
  EXPECT_EQ(slurm_array_spec({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(slurm_array_spec({999}), "999");
  // brute force: seeded random subsets of 0..39 expand back to themselves, with no two ranges
  // that could have been one
  std::uint64_t state = 18;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::size_t> tasks;
    for (std::size_t k = 0; k < 40; ++k) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      if ((state >> 33) % 3 == 0) tasks.push_back(k);
    }
    std::vector<std::size_t> back;
    long last_end = -2;
    for (const std::string& item : split(slurm_array_spec(tasks), ',')) {
      const std::size_t dash = item.find('-');
      const long lo = std::stol(item.substr(0, dash));
      const long hi = dash == std::string::npos ? lo : std::stol(item.substr(dash + 1));
      ASSERT_LE(lo, hi);
      EXPECT_GT(lo, last_end + 1) << "adjacent ranges in " << slurm_array_spec(tasks);
      last_end = hi;
      for (long k = lo; k <= hi; ++k) back.push_back(static_cast<std::size_t>(k));
    }
    EXPECT_EQ(back, tasks);
  }
}

TEST(SlurmQuoting, OutputPathsSurviveSbatchQuotesAndSlurmPatterns) {
  for (const std::string dir : {std::string("/a/b"), "/x/" + kOddName, std::string("/p/%a%%")}) {
    EXPECT_EQ(slurm_output_path(sbatch_path(dir), 3, 17), dir) << sbatch_path(dir);
  }
  EXPECT_THROW(sbatch_path("/a\\b"), std::invalid_argument);
  EXPECT_THROW(sbatch_path("/a\nb"), std::invalid_argument);
}

TEST(SlurmScripts, ArrayTaskRunsItsShardWithSlurmsCpus) {
  const std::string root = tmp_dir("array");
  SlurmJob job = odd_job(root);
  job.cpus_per_task = 2;
  job.time = "1:30:00";
  job.partition = "short";
  const std::string script = slurm_array_script(job, {0, 1, 2, 3});
  EXPECT_EQ(directive(script, "--array"), "0-3");
  EXPECT_EQ(directive(script, "--cpus-per-task"), "2");
  EXPECT_EQ(directive(script, "--ntasks"), "1");
  EXPECT_EQ(directive(script, "--time"), "1:30:00");
  EXPECT_EQ(directive(script, "--partition"), "short");
  EXPECT_EQ(directive(script, "--exclusive"), "<none>");
  EXPECT_EQ(directive(script, "--job-name"), "ff-test");
  // Slurm writes task 2's log into its shard folder
  EXPECT_EQ(slurm_output_path(directive(script, "--output"), 2, 41),
            job.dir + "/shards/2/slurm-41_2.out");

  const std::string shard2 = job.dir + "/shards/2";
  const std::vector<std::string> expected = {job.dir, "sweep",    job.sweep_file, "--shard",
                                             "2/4",   "--out",    shard2,         "--jobs",
                                             "3",     "--resume", "--no-plot"};
  EXPECT_EQ(run_script(root, script, "SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=3"), expected);
  // a whole node: no --cpus-per-task, the node's CPUs
  std::vector<std::string> on_node = expected;
  on_node[8] = "5";
  EXPECT_EQ(run_script(root, script, "SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_ON_NODE=5"), on_node);
  std::vector<std::string> one = expected;
  one[8] = "1";
  EXPECT_EQ(run_script(root, script, "SLURM_ARRAY_TASK_ID=2"), one);
  // outside a job array the script stops before running anything
  int status = 0;
  EXPECT_TRUE(run_script(root, script, "", &status).empty());
  EXPECT_NE(status, 0);
  EXPECT_NE(read(root + "/script-err.txt").find("Slurm job array"), std::string::npos);
}

TEST(SlurmScripts, ResubmissionArrayAndWholeNodes) {
  const std::string root = tmp_dir("array-nodes");
  SlurmJob job = odd_job(root);
  job.whole_nodes = true;
  job.keep_timeseries = true;
  const std::string script = slurm_array_script(job, {1, 3});
  EXPECT_EQ(directive(script, "--array"), "1,3");
  EXPECT_EQ(directive(script, "--nodes"), "1");
  EXPECT_EQ(directive(script, "--exclusive"), "");
  EXPECT_EQ(directive(script, "--cpus-per-task"), "<none>");
  EXPECT_EQ(directive(script, "--time"), "<none>");
  EXPECT_EQ(directive(script, "--partition"), "<none>");
  const std::vector<std::string> args =
      run_script(root, script, "SLURM_ARRAY_TASK_ID=3 SLURM_CPUS_ON_NODE=64");
  ASSERT_EQ(args.size(), 12u);
  EXPECT_EQ(args[4], "3/4");
  EXPECT_EQ(args[6], job.dir + "/shards/3");
  EXPECT_EQ(args[8], "64");
  EXPECT_EQ(args[11], "--keep-timeseries");
}

TEST(SlurmScripts, MergeJobDependsOnTheArrayAndMergesEveryShard) {
  const std::string root = tmp_dir("merge");
  const SlurmJob job = odd_job(root);
  const std::string script = slurm_merge_script(job, "41");
  EXPECT_EQ(directive(script, "--dependency"), "afterany:41");
  EXPECT_EQ(directive(script, "--job-name"), "ff-test-merge");
  EXPECT_EQ(slurm_output_path(directive(script, "--output"), 0, 42),
            job.dir + "/slurm-merge-42.out");
  EXPECT_EQ(directive(slurm_merge_script(job, ""), "--dependency"), "<none>");

  std::vector<std::string> expected = {job.dir, "merge", job.dir};
  for (int k = 0; k < 4; ++k) expected.push_back(job.dir + "/shards/" + std::to_string(k));
  expected.push_back("--force");
  // gnuplot on the node: the figure is drawn; without it: --no-plot and a note
  const std::string gnuplot_dir = root + "/with gnuplot";
  fs::create_directories(gnuplot_dir);
  write(gnuplot_dir + "/gnuplot", "#!/bin/sh\n");
  fs::permissions(gnuplot_dir + "/gnuplot", fs::perms::owner_all);
  EXPECT_EQ(run_script(root, script, "PATH=" + shell_quote(gnuplot_dir)), expected);
  expected.push_back("--no-plot");
  EXPECT_EQ(run_script(root, script, "PATH=/nonexistent"), expected);
  EXPECT_NE(read(root + "/script-err.txt").find("gnuplot not found"), std::string::npos);
  // a failed merge keeps its status and says how to continue
  int status = 0;
  run_script(root, script, "FF_EXIT=2", &status);
  EXPECT_EQ(status, 2);
  const std::string err = read(root + "/script-err.txt");
  EXPECT_NE(err.find("not merged: submit the same fuzzyforce sweep --slurm command again"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("fuzzyforce sweep " + shell_quote(job.dir) + " --status"), std::string::npos)
      << err;
  SlurmJob no_plot = job;
  no_plot.plot = false;
  EXPECT_EQ(run_script(root, slurm_merge_script(no_plot, "41"), "PATH=" + shell_quote(gnuplot_dir)),
            expected);
}

TEST(SlurmScripts, RefusesWhatABatchScriptCannotCarry) {
  const std::string root = tmp_dir("refuse");
  const SlurmJob good = odd_job(root);
  EXPECT_NO_THROW(check_slurm_job(good));
  const auto message = [](const SlurmJob& j) {
    try {
      check_slurm_job(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SlurmJob j = good;
  j.dir = "/a\\b";
  EXPECT_EQ(message(j).rfind("--out: ", 0), 0u) << message(j);
  j = good;
  j.dir = "relative/out";
  EXPECT_EQ(message(j).rfind("--out: expected an absolute path", 0), 0u) << message(j);
  j = good;
  j.sweep_file = "/a\nb.yaml";
  EXPECT_NE(message(j).find("line break"), std::string::npos) << message(j);
  j = good;
  j.partition = "short\n#SBATCH --x";
  EXPECT_EQ(message(j).rfind("--partition: ", 0), 0u) << message(j);
  j = good;
  j.time = "1h";
  EXPECT_EQ(message(j).rfind("--time: ", 0), 0u) << message(j);
  j = good;
  j.shards = 0;
  EXPECT_NE(message(j), "no error");
}

TEST(ShardRunCount, CountsTheIndicesOfEachShard) {
  for (std::size_t runs : {0u, 1u, 7u, 12u, 200u}) {
    for (std::size_t shards : {1u, 3u, 4u, 13u}) {
      std::size_t sum = 0;
      for (std::size_t k = 0; k < shards; ++k) {
        std::size_t brute = 0;
        for (std::size_t i = 0; i < runs; ++i) brute += i % shards == k;
        EXPECT_EQ(shard_run_count(runs, k, shards), brute) << runs << " " << k << "/" << shards;
        sum += brute;
      }
      EXPECT_EQ(sum, runs);
    }
  }
}

// 2 x 6 = 12 short runs in 3 shards of 4
SweepSpec small_sweep(double duration = 0.5) {
  return load_sweep_from_string("base: " + kFuzzy + "\nset: {simulation.duration: " +
                                    std::to_string(duration) + ", metrics.from: 0.1}\n" +
                                    "axes:\n  - {key: contact.stiffness, values: [1e4, 3e4]}\n"
                                    "  - {key: force.desired, range: [5, 7.5, 6]}\n",
                                "small.yaml");
}

SweepOptions quiet(const std::string& dir, std::size_t shard, std::size_t shards) {
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 1;
  o.shard = shard;
  o.shards = shards;
  o.plot = false;
  o.progress = ProgressStyle::kNone;
  return o;
}

std::size_t rows(const std::string& csv) {
  std::size_t n = 0;
  for (char c : read(csv)) n += c == '\n';
  return n > 0 ? n - 1 : 0;
}

// shard 0 complete, shard 1 two runs in (and a half-written line), shard 2 not started
struct PartialCluster {
  std::string dir;
  SweepSpec spec = small_sweep();
  SlurmRecord record;
  // `name`: a folder of its own per test (ctest runs tests in parallel)
  explicit PartialCluster(const std::string& name) {
    dir = tmp_dir(name + "/" + kOddName);
    record.sweep = spec.source;
    record.fingerprint = spec.fingerprint;
    record.runs = spec.run_count();
    record.shards = 3;
    record.array_job = "41";
    record.merge_job = "42";
    write(dir + "/slurm.json", slurm_record_json(record));
    run_sweep(spec, quiet(shard_folder(dir, 0), 0, 3));
    SweepOptions o = quiet(shard_folder(dir, 1), 1, 3);
    o.max_runs = 2;
    run_sweep(spec, o);
    std::ofstream(shard_folder(dir, 1) + "/results.csv", std::ios::app) << "7,123,4";
  }
};

TEST(ClusterStatus, CountsWholeRowsOfEachShardFolder) {
  const PartialCluster c("status-count");
  EXPECT_EQ(read_slurm_record(c.dir + "/slurm.json").array_job, "41");
  const ClusterStatus st = cluster_status(c.dir);
  ASSERT_EQ(st.shard.size(), 3u);
  EXPECT_TRUE(st.cluster);
  EXPECT_EQ(st.runs, 12u);
  EXPECT_TRUE(st.shard[0].complete());
  EXPECT_EQ(st.shard[0].done, rows(shard_folder(c.dir, 0) + "/results.csv"));
  EXPECT_EQ(st.shard[0].done, 4u);
  // the half-written line is not a run
  EXPECT_TRUE(st.shard[1].started);
  EXPECT_EQ(st.shard[1].done, 2u);
  EXPECT_FALSE(st.shard[1].complete());
  EXPECT_FALSE(st.shard[2].started);
  EXPECT_EQ(st.shard[2].total, 4u);
  EXPECT_EQ(st.done(), 6u);
  EXPECT_FALSE(st.merged);
  const std::string text = format_cluster_status(st);
  EXPECT_NE(text.find("6 of 12 runs done (50%) in 3 shards"), std::string::npos) << text;
  EXPECT_NE(text.find("shard 0/3: complete (4 runs)"), std::string::npos) << text;
  EXPECT_NE(text.find("shard 1/3: 2/4 runs"), std::string::npos) << text;
  EXPECT_NE(text.find("shard 2/3: not started (4 runs)"), std::string::npos) << text;
  EXPECT_NE(text.find("array job 41, merge job 42"), std::string::npos) << text;
  EXPECT_NE(text.find("incomplete: shards 1, 2"), std::string::npos) << text;
  // without slurm.json the shard folders name the sweep
  fs::remove(c.dir + "/slurm.json");
  EXPECT_EQ(cluster_status(c.dir).done(), 6u);
  const std::string by_hand = format_cluster_status(cluster_status(c.dir));
  EXPECT_NE(by_hand.find("continue each with fuzzyforce sweep 'small.yaml' --shard K/3 --out"),
            std::string::npos)
      << by_hand;
  EXPECT_THROW(cluster_status(tmp_dir("empty")), std::invalid_argument);
}

TEST(ClusterStatus, ReportsAShardOfAnotherSweep) {
  const PartialCluster c("status-foreign");
  const SweepSpec other = small_sweep(0.4);
  ASSERT_NE(other.fingerprint, c.spec.fingerprint);
  run_sweep(other, quiet(shard_folder(c.dir, 2), 2, 3));
  const ClusterStatus st = cluster_status(c.dir);
  EXPECT_NE(st.shard[2].problem.find(other.fingerprint), std::string::npos) << st.shard[2].problem;
  EXPECT_FALSE(st.shard[2].complete());
  EXPECT_EQ(st.done(), 6u);
}

std::string merge_error(const MergeOptions& m) {
  try {
    merge_sweep(m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(ClusterMerge, RefusesMissingIncompleteAndForeignShardsInOneLine) {
  const PartialCluster c("merge-refuse");
  MergeOptions m;
  m.out_dir = c.dir;
  m.plot = false;
  m.shard_dirs = {shard_folder(c.dir, 0), shard_folder(c.dir, 1)};
  const std::string missing = merge_error(m);
  EXPECT_NE(missing.find("shard 2/3 missing (4 runs)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("--allow-partial"), std::string::npos) << missing;
  EXPECT_EQ(missing.find('\n'), std::string::npos);
  // the shard folder given, but its task never started
  m.shard_dirs.push_back(shard_folder(c.dir, 2));
  EXPECT_NE(merge_error(m).find("expected a sweep folder"), std::string::npos);
  // shard 2 complete: shard 1 is two runs short
  run_sweep(c.spec, quiet(shard_folder(c.dir, 2), 2, 3));
  const std::string incomplete = merge_error(m);
  EXPECT_NE(incomplete.find("expected the 4 runs of shard 1/3, found 2 (2 missing)"),
            std::string::npos)
      << incomplete;
  EXPECT_NE(incomplete.find("--shard 1/3"), std::string::npos) << incomplete;
  EXPECT_FALSE(fs::exists(c.dir + "/results.csv"));
  // a shard of another sweep in place of shard 1
  const std::string foreign = tmp_dir("merge-refuse-foreign");
  run_sweep(small_sweep(0.4), quiet(foreign, 1, 3));
  m.shard_dirs[1] = foreign;
  const std::string other = merge_error(m);
  EXPECT_NE(other.find("fingerprint " + c.spec.fingerprint), std::string::npos) << other;
  EXPECT_NE(other.find("fingerprint " + small_sweep(0.4).fingerprint), std::string::npos) << other;
}

TEST(ClusterMerge, AllowPartialMergesWhatExistsAndResumeCompletesIt) {
  const PartialCluster c("merge-partial");
  MergeOptions m;
  m.out_dir = c.dir;
  m.plot = false;
  m.allow_partial = true;
  for (std::size_t k = 0; k < 3; ++k) m.shard_dirs.push_back(shard_folder(c.dir, k));
  const MergeSummary s = merge_sweep(m);
  EXPECT_EQ(s.rows, 6u);
  EXPECT_EQ(s.runs, 12u);
  EXPECT_EQ(rows(c.dir + "/results.csv"), 6u);
  std::string missing;
  for (const std::string& x : s.missing) missing += x + "\n";
  EXPECT_NE(missing.find("shard 1/3: 2 of 4 runs"), std::string::npos) << missing;
  EXPECT_NE(missing.find("shard 2/3: missing (0 of 4 runs)"), std::string::npos) << missing;
  // every row merged is one of a shard, in run order
  std::set<std::string> shard_rows;
  for (std::size_t k = 0; k < 2; ++k) {
    for (const std::string& l : split(read(shard_folder(c.dir, k) + "/results.csv"), '\n')) {
      shard_rows.insert(l);
    }
  }
  long prev = -1;
  const std::vector<std::string> merged = split(read(c.dir + "/results.csv"), '\n');
  for (std::size_t i = 1; i < merged.size(); ++i) {
    EXPECT_TRUE(shard_rows.count(merged[i])) << merged[i];
    const long index = std::stol(merged[i]);
    EXPECT_GT(index, prev);
    prev = index;
  }
  EXPECT_FALSE(cluster_status(c.dir).merged);
  // the partial merge is a sweep folder of the whole sweep: --resume finishes it, and the file
  // is the one a straight run writes
  SweepOptions o = quiet(c.dir, 0, 1);
  o.resume = true;
  EXPECT_EQ(run_sweep(c.spec, o).done_now, 6u);
  const std::string whole = tmp_dir("merge-partial-whole");
  run_sweep(c.spec, quiet(whole, 0, 1));
  EXPECT_EQ(read(c.dir + "/results.csv"), read(whole + "/results.csv"));
  EXPECT_TRUE(cluster_status(c.dir).merged);
}

TEST(SweepFolderLock, ASecondWriterIsRefused) {
  const std::string dir = tmp_dir("lock");
  const SweepSpec spec = small_sweep();
  // hold the lock from another process (flock(1)) while a sweep starts
  const std::string lock = dir + "/.sweep.lock";
  write(lock, "");
  ASSERT_EQ(shell("command -v flock > /dev/null"), 0) << "flock (util-linux) not found";
  const std::string ready = dir + "/ready";
  ASSERT_EQ(shell("(flock -x " + shell_quote(lock) + " sh -c 'touch " + shell_quote(ready) +
                  "; sleep 3') > /dev/null 2>&1 &"),
            0);
  for (int i = 0; i < 200 && !fs::exists(ready); ++i) shell("sleep 0.01");
  ASSERT_TRUE(fs::exists(ready));
  try {
    run_sweep(spec, quiet(dir, 0, 1));
    ADD_FAILURE() << "a second writer ran";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another fuzzyforce sweep is writing this folder"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/results.csv"));
}

}  // namespace
}  // namespace fuzzyforce
