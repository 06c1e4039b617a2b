// fuzzyforce sweep --slurm / --status and merge --allow-partial end to end: the built binary
// (FUZZYFORCE_BIN overrides its path) with stand-ins for sbatch and squeue on PATH. The real
// scheduler is exercised by scripts/slurm-test.sh.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/sweep/cluster.hpp"

namespace {

namespace fs = std::filesystem;
using fuzzyforce::shell_quote;

const std::string kFuzzy = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";

std::string binary() {
  const char* env = std::getenv("FUZZYFORCE_BIN");
  return env != nullptr ? env : std::string(FF_BINARY_DIR) + "/fuzzyforce";
}

std::string tmp_dir(const std::string& name) {
  const fs::path p = fs::path(FF_BINARY_DIR) / "test-slurm-cli" / name;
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

// a folder name with a space, both quotes, a '%' and shell syntax
const std::string kOdd = "clu ster's \"out\" 5% $x";

// 16 short runs: 2 stiffnesses x 8 desired forces
const std::string kSweep = "base: " + kFuzzy + "\n" +
                           "set: {simulation.duration: 0.6, metrics.from: 0.1}\n"
                           "axes:\n"
                           "  - {key: contact.stiffness, values: [1e4, 3e4]}\n"
                           "  - {key: force.desired, range: [4, 8, 8]}\n";

// a work folder with the sweep file and stand-ins for sbatch (records its working directory
// and arguments in sbatch.log, keeps a copy of each script, prints the next job id from 101
// on, or fails when the file sbatch.fail exists) and squeue (prints squeue.active)
struct Cluster {
  std::string dir, bin;
  explicit Cluster(const std::string& name) : dir(tmp_dir(name)), bin(dir + "/fake bin") {
    fs::create_directories(bin);
    write(dir + "/s.yaml", kSweep);
    const std::string q = shell_quote(dir);
    write(bin + "/sbatch",
          "#!/bin/bash\n"
          "d=" +
              q +
              "\n"
              "if [ -e \"$d/sbatch.fail\" ]; then\n"
              "  echo 'sbatch: error: Batch job submission failed: Invalid partition name "
              "specified' >&2; exit 1\n"
              "fi\n"
              "id=$(( $(cat \"$d/sbatch.next\" 2>/dev/null || echo 101) ))\n"
              "echo $((id + 1)) > \"$d/sbatch.next\"\n"
              "echo \"$PWD|$*\" >> \"$d/sbatch.log\"\n"
              "cp \"${@: -1}\" \"$d/job-$id.sh\"\n"
              "echo \"$id;testcluster\"\n");
    write(bin + "/squeue",
          "#!/bin/bash\n"
          "d=" +
              q +
              "\n"
              "echo \"$*\" >> \"$d/squeue.log\"\n"
              "cat \"$d/squeue.active\" 2>/dev/null\n"
              "exit 0\n");
    fs::permissions(bin + "/sbatch", fs::perms::owner_all);
    fs::permissions(bin + "/squeue", fs::perms::owner_all);
  }
  // runs the binary in `dir` with the stand-ins first on PATH; stdout and stderr kept
  int run(const std::string& args) const {
    const std::string cmd = "cd " + shell_quote(dir) + " && PATH=" + shell_quote(bin) +
                            ":\"$PATH\" " + shell_quote(binary()) + " " + args +
                            " > out.txt 2> err.txt";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // runs array task `k` as Slurm would: the submitted script with its environment
  int task(const std::string& script, std::size_t k) const {
    const std::string cmd =
        "cd " + shell_quote(dir) + " && SLURM_ARRAY_TASK_ID=" + std::to_string(k) +
        " SLURM_CPUS_PER_TASK=1 bash " + shell_quote(script) + " > task.txt 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string out() const { return read(dir + "/out.txt"); }
  std::string err() const { return read(dir + "/err.txt"); }
  std::string out_dir() const { return dir + "/" + kOdd; }
};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// every file under `dir` but those under `except` (and the task log), with its size
std::set<std::string> files_outside(const std::string& dir, const std::string& except) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (p.rfind(except, 0) == 0 || p == dir + "/task.txt") continue;
    out.insert(p + (e.is_regular_file() ? " " + std::to_string(e.file_size()) : ""));
  }
  return out;
}

TEST(SlurmCli, DryRunPrintsTheScriptsAndTouchesNothing) {
  const Cluster c("dry-run");
  ASSERT_EQ(c.run("sweep s.yaml --slurm --array 4 --jobs 2 --time 10 --partition debug --out " +
                  shell_quote(kOdd) + " --dry-run"),
            0)
      << c.err();
  const std::string out = c.out();
  EXPECT_NE(out.find("#SBATCH --array=0-3\n"), std::string::npos) << out;
  EXPECT_NE(out.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << out;
  EXPECT_NE(out.find("#SBATCH --time=10\n"), std::string::npos) << out;
  EXPECT_NE(out.find("#SBATCH --partition=debug\n"), std::string::npos) << out;
  EXPECT_NE(out.find("#SBATCH --dependency=afterany:<array job id>\n"), std::string::npos);
  EXPECT_NE(out.find(shell_quote(c.out_dir())), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(c.out_dir()));
  EXPECT_FALSE(fs::exists(c.dir + "/sbatch.log"));
}

TEST(SlurmCli, SubmitsTheArrayThenTheMergeAfterIt) {
  const Cluster c("submit");
  ASSERT_EQ(c.run("sweep s.yaml --slurm --array 4 --out " + shell_quote(kOdd)), 0) << c.err();
  const std::string out = c.out();
  EXPECT_NE(out.find("array job 101: shards 0-3 of 4 (16 of 16 runs to do)"), std::string::npos)
      << out;
  EXPECT_NE(out.find("merge job 102: "), std::string::npos) << out;
  EXPECT_NE(out.find("once job 101 has ended (afterany)"), std::string::npos) << out;
  // both submitted from the sweep folder, --parsable, array first
  EXPECT_EQ(read(c.dir + "/sbatch.log"), c.out_dir() + "|--parsable slurm-array.sh\n" +
                                             c.out_dir() + "|--parsable slurm-merge.sh\n");
  EXPECT_EQ(read(c.dir + "/job-101.sh"), read(c.out_dir() + "/slurm-array.sh"));
  const std::string merge = read(c.dir + "/job-102.sh");
  EXPECT_NE(merge.find("#SBATCH --dependency=afterany:101\n"), std::string::npos) << merge;
  EXPECT_EQ(read(c.out_dir() + "/slurm-array.sh").find("--cpus-per-task"), std::string::npos);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(fs::is_directory(c.out_dir() + "/shards/" + std::to_string(k)));
  }
  const fuzzyforce::SlurmRecord r = fuzzyforce::read_slurm_record(c.out_dir() + "/slurm.json");
  EXPECT_EQ(r.array_job, "101");
  EXPECT_EQ(r.merge_job, "102");
  EXPECT_EQ(r.shards, 4u);
  EXPECT_EQ(r.runs, 16u);
}

TEST(SlurmCli, ResubmissionRunsOnlyIncompleteShards) {
  const Cluster c("resubmit");
  const std::string out = shell_quote(kOdd);
  ASSERT_EQ(c.run("sweep s.yaml --slurm --array 4 --out " + out), 0) << c.err();
  const std::string script = c.out_dir() + "/slurm-array.sh";
  // tasks 0 and 3 finish, task 1 dies after 2 of its 4 runs, task 2 never starts
  ASSERT_EQ(c.task(script, 0), 0) << read(c.dir + "/task.txt");
  ASSERT_EQ(c.task(script, 3), 0) << read(c.dir + "/task.txt");
  ASSERT_EQ(c.run("sweep s.yaml --shard 1/4 --out " + shell_quote(kOdd + "/shards/1") +
                  " --jobs 1 --max-runs 2 --no-plot"),
            0)
      << c.err();
  // shards never write outside their folder
  const std::set<std::string> before = files_outside(c.dir, c.out_dir() + "/shards/3");
  fs::remove_all(c.out_dir() + "/shards/3");
  ASSERT_EQ(c.task(script, 3), 0);
  EXPECT_EQ(files_outside(c.dir, c.out_dir() + "/shards/3"), before);
  EXPECT_TRUE(fs::exists(c.out_dir() + "/shards/3/results.csv"));

  ASSERT_EQ(c.run("sweep " + out + " --status"), 0) << c.err();
  const std::string status = c.out();
  EXPECT_NE(status.find("10 of 16 runs done"), std::string::npos) << status;
  EXPECT_NE(status.find("shard 1/4: 2/4 runs"), std::string::npos) << status;
  EXPECT_NE(status.find("shard 2/4: not started (4 runs)"), std::string::npos) << status;
  EXPECT_NE(status.find("array job 101, merge job 102"), std::string::npos) << status;

  // a job of the last submission still queued: refused
  write(c.dir + "/squeue.active", "101_2\n");
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 4 --out " + out), 1);
  EXPECT_NE(c.err().find("job 101_2 of the last submission is still queued or running"),
            std::string::npos)
      << c.err();
  EXPECT_NE(read(c.dir + "/squeue.log").find("--jobs=101,102"), std::string::npos);
  fs::remove(c.dir + "/squeue.active");

  // the same command again (the shard count comes from the folder): shards 1 and 2 only
  ASSERT_EQ(c.run("sweep s.yaml --slurm --out " + out), 0) << c.err();
  EXPECT_NE(c.out().find("array job 103: shards 1-2 of 4 (6 of 16 runs to do)"), std::string::npos)
      << c.out();
  const std::string array = read(c.dir + "/job-103.sh");
  EXPECT_NE(array.find("#SBATCH --array=1-2\n"), std::string::npos) << array;
  EXPECT_NE(read(c.dir + "/job-104.sh").find("#SBATCH --dependency=afterany:103\n"),
            std::string::npos);
  ASSERT_EQ(c.task(c.dir + "/job-103.sh", 1), 0);
  EXPECT_NE(read(c.dir + "/task.txt").find("4 of 4 runs"), std::string::npos);
  EXPECT_NE(read(c.dir + "/task.txt").find("(2 new"), std::string::npos)
      << read(c.dir + "/task.txt");
  ASSERT_EQ(c.task(c.dir + "/job-103.sh", 2), 0);

  // every shard complete: only the merge is submitted; it writes the unsharded file
  ASSERT_EQ(c.run("sweep s.yaml --slurm --array 4 --out " + out), 0) << c.err();
  EXPECT_NE(c.out().find("merge job 105: "), std::string::npos) << c.out();
  EXPECT_EQ(c.out().find("array job"), std::string::npos) << c.out();
  EXPECT_EQ(read(c.dir + "/job-105.sh").find("--dependency"), std::string::npos);
  ASSERT_EQ(c.task(c.dir + "/job-105.sh", 0), 0) << read(c.dir + "/task.txt");
  ASSERT_EQ(c.run("sweep s.yaml --out whole --jobs 2 --no-plot"), 0) << c.err();
  EXPECT_EQ(read(c.out_dir() + "/results.csv"), read(c.dir + "/whole/results.csv"));
  ASSERT_EQ(c.run("sweep " + out + " --status"), 0);
  EXPECT_NE(c.out().find("16 of 16 runs done (100%) in 4 shards"), std::string::npos) << c.out();
  EXPECT_NE(c.out().find("merged into"), std::string::npos) << c.out();
  // and then there is nothing to submit
  ASSERT_EQ(c.run("sweep s.yaml --slurm --array 4 --out " + out), 0) << c.err();
  EXPECT_NE(c.out().find("nothing to submit"), std::string::npos) << c.out();
  EXPECT_EQ(count(read(c.dir + "/sbatch.log"), "\n"), 5u);
}

TEST(SlurmCli, RefusesAnotherSweepOrShardCountInTheSameFolder) {
  const Cluster c("refuse");
  ASSERT_EQ(c.run("sweep s.yaml --slurm --array 4 --out o"), 0) << c.err();
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 8 --out o"), 2);
  EXPECT_NE(c.err().find("--array 8: expected the folder's 4 shards"), std::string::npos)
      << c.err();
  write(c.dir + "/t.yaml", "base: " + kFuzzy + "\n" +
                               "set: {simulation.duration: 0.6, metrics.from: 0.1}\n"
                               "axes:\n  - {key: contact.stiffness, values: [1e4, 2e4]}\n");
  EXPECT_EQ(c.run("sweep t.yaml --slurm --array 2 --out o"), 2);
  EXPECT_NE(c.err().find("expected the sweep this folder holds"), std::string::npos) << c.err();
  EXPECT_EQ(count(c.err(), "\n"), 1u);
  // --force starts over
  ASSERT_EQ(c.run("sweep t.yaml --slurm --array 2 --out o --force"), 0) << c.err();
  EXPECT_NE(c.out().find("shards 0-1 of 2"), std::string::npos) << c.out();
  EXPECT_EQ(c.run("sweep s.yaml --slurm --out fresh"), 2);
  EXPECT_NE(c.err().find("expected --array N or --nodes N"), std::string::npos) << c.err();
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 17 --out fresh"), 2);
  EXPECT_NE(c.err().find("at most 16 array tasks"), std::string::npos) << c.err();
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 2 --nodes 2 --out fresh"), 2);
  EXPECT_EQ(c.run("sweep s.yaml --array 2 --out fresh"), 2);  // --array needs --slurm
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 2 --shard 0/2 --out fresh"), 2);
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 2 --time '1h' --out fresh"), 2);
  EXPECT_NE(c.err().find("--time: expected a Slurm time limit"), std::string::npos) << c.err();
}

TEST(SlurmCli, AFailedSubmissionIsOneErrorLine) {
  const Cluster c("sbatch-fails");
  write(c.dir + "/sbatch.fail", "");
  EXPECT_EQ(c.run("sweep s.yaml --slurm --array 2 --partition nope --out o"), 1);
  EXPECT_EQ(c.err(),
            "error: sbatch slurm-array.sh: failed (exit status 1): sbatch: error: Batch job "
            "submission failed: Invalid partition name specified\n");
  // no sbatch at all
  const std::string cmd = "cd " + shell_quote(c.dir) + " && PATH=/nonexistent " +
                          shell_quote(binary()) +
                          " sweep s.yaml --slurm --array 2 --out p > out.txt 2> err.txt";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(c.err().find("sbatch: not found on PATH"), std::string::npos) << c.err();
}

TEST(SlurmCli, MergeRefusesMissingShardsOrMergesPartially) {
  const Cluster c("merge");
  for (int k : {0, 2}) {
    ASSERT_EQ(c.run("sweep s.yaml --no-plot --jobs 1 --shard " + std::to_string(k) +
                    "/4 --out shard" + std::to_string(k)),
              0);
  }
  ASSERT_EQ(c.run("sweep s.yaml --no-plot --jobs 1 --shard 1/4 --max-runs 1 --out shard1"), 0);
  EXPECT_EQ(c.run("merge all shard0 shard1 shard2 shard3 --no-plot"), 2);
  EXPECT_EQ(c.err(),
            "error: merge: shard3: expected a sweep folder (sweep.json and results.csv), found "
            "none\n");
  EXPECT_EQ(c.run("merge all shard0 shard1 shard2 --no-plot"), 2);
  EXPECT_NE(c.err().find("shard 3/4 missing (4 runs); pass --allow-partial"), std::string::npos)
      << c.err();
  EXPECT_EQ(count(c.err(), "\n"), 1u);
  ASSERT_EQ(c.run("merge all shard0 shard1 shard2 shard3 --no-plot --allow-partial"), 0) << c.err();
  EXPECT_NE(c.out().find("9 runs in all/results.csv"), std::string::npos) << c.out();
  EXPECT_EQ(c.err(),
            "warning: --allow-partial: 9 of 16 runs merged, missing: shard3: no sweep folder "
            "(not started?); shard 3/4: missing (0 of 4 runs); shard 1/4: 1 of 4 runs "
            "(shard1)\n");
}

}  // namespace
