// The command line end to end: exit codes, one-line errors, files written or not.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "fuzzyforce/control/registry.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string out;  // stdout and stderr
};

// runs the binary with `args`; in the working directory `cwd` when given (the shell fails with
// a nonzero code when it cannot change to it)
Result run(const std::string& args, const std::string& cwd = {}) {
  const std::string cd = cwd.empty() ? std::string() : "cd '" + cwd + "' && ";
  const std::string cmd = cd + std::string(FF_BINARY_DIR) + "/fuzzyforce " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string scenario(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// the task supervisor's statuses have their own exit codes (docs/outputs.md): 3 safety_stop,
// 4 no_contact, distinct from bad input (2) and a failed run (1); the summary names the limit
TEST(Cli, SupervisedRunsEndWithTheirOwnExitCodes) {
  const std::string base = "run " + scenario("panda-plane-reapproach.yaml") +
                           " --set simulation.duration=2.5 --set phases.retract.at=2.4";
  const Result ok = run(base);
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("first_contact_peak_N"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("phase_s"), std::string::npos) << ok.out;
  const Result stop = run(base + " --set safety.max_force=5");
  EXPECT_EQ(stop.code, 3) << stop.out;
  EXPECT_NE(stop.out.find("safety_stop_reason                       max_force: 5."),
            std::string::npos)
      << stop.out;
  const Result none = run(base + " --set phases.approach.timeout=1");
  EXPECT_EQ(none.code, 4) << none.out;
  EXPECT_NE(none.out.find("no contact"), std::string::npos) << none.out;
}

// both runs start in an empty folder of their own, which must still be empty afterwards
TEST(Cli, RunPrintsASummaryAndWritesNoFilesWithoutOut) {
  const fs::path cwd = fs::temp_directory_path() / "ff_cli_nofiles";
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const Result r =
      run(scenario("huang2003-impedance.yaml") + " --set simulation.duration=0.6", cwd.string());
  // run is a subcommand: the line above lacks it on purpose, check the error first
  EXPECT_EQ(r.code, 2);
  const Result ok =
      run("run " + scenario("huang2003-impedance.yaml") + " --set simulation.duration=0.6",
          cwd.string());
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("min_normal_force_N"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(cwd)) << fs::directory_iterator(cwd)->path();
  fs::remove_all(cwd);
}

TEST(Cli, RunWritesCsvAndMetricsAndRefusesToOverwrite) {
  const fs::path out = fs::temp_directory_path() / "ff_cli_out";
  fs::remove_all(out);
  const std::string base =
      "run " + scenario("huang2003-fuzzy.yaml") + " --set simulation.duration=0.6 --out " +
      out.string();
  const Result first = run(base);
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  const auto size = fs::file_size(out / "timeseries.csv");
  const Result again = run(base);
  EXPECT_EQ(again.code, 2);
  EXPECT_EQ(count_lines(again.out), 1) << again.out;
  EXPECT_EQ(again.out.rfind("error: ", 0), 0u);
  EXPECT_EQ(fs::file_size(out / "timeseries.csv"), size);  // nothing already written is lost
  EXPECT_EQ(run(base + " --force").code, 0);
  fs::remove_all(out);
}

TEST(Cli, BadInputIsOneErrorLineAndExitTwo) {
  for (const std::string& args :
       {std::string("run /nonexistent/x.yaml"), "run " + std::string(FF_SOURCE_DIR),
        "run " + scenario("huang2003-fuzzy.yaml") + " --set contact.stifness=1",
        "run " + scenario("huang2003-fuzzy.yaml") + " --set simulation.dt=-1",
        "run " + scenario("huang2003-fuzzy.yaml") + " --set disturbances[4].magnitude=1",
        std::string("reproduce nothing"), std::string("frobnicate")}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << args << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("error: ", 0), 0u) << r.out;
  }
}

TEST(Cli, FllExportsTheScenariosRuleBase) {
  const Result r = run("fll " + scenario("huang2003-fuzzy.yaml"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("Engine: huang2003-fuzzy"), std::string::npos);
  EXPECT_NE(r.out.find("RuleBlock"), std::string::npos);
  EXPECT_NE(r.out.find("if s is positive and A is positive then d_m is small"), std::string::npos)
      << r.out;
  const Result bad = run("fll " + scenario("huang2003-impedance.yaml"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(count_lines(bad.out), 1) << bad.out;
}

// the example that declares Rule Set 2 in YAML exports the same FLL as the built-in one, but
// for the engine's name
TEST(Cli, FllExportsADeclaredRuleBase) {
  const Result declared = run("fll " + scenario("huang2003-rule-base.yaml"));
  const Result builtin = run("fll " + scenario("huang2003-fuzzy.yaml"));
  ASSERT_EQ(declared.code, 0) << declared.out;
  ASSERT_EQ(builtin.code, 0) << builtin.out;
  EXPECT_EQ(declared.out.rfind("Engine: huang2003-rule-base\n", 0), 0u) << declared.out;
  const auto body = [](const std::string& s) { return s.substr(s.find('\n')); };
  EXPECT_EQ(body(declared.out), body(builtin.out));
  EXPECT_GT(count_lines(declared.out), 30);
}

TEST(Cli, NumericalFailureKeepsAValidCsvAndSaysFailed) {
  const fs::path out = fs::temp_directory_path() / "ff_cli_fail";
  fs::remove_all(out);
  const Result r = run("run " + scenario("huang2003-impedance.yaml") +
                       " --set contact.stiffness=1e9 --set simulation.dt=1e-3 --out " +
                       out.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("warning: "), std::string::npos);
  EXPECT_NE(r.out.find("dt too large for contact stiffness"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(out / "metrics.json"));
  std::FILE* f = std::fopen((out / "metrics.json").c_str(), "r");
  std::string json;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), f)) json += buf.data();
  std::fclose(f);
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  fs::remove_all(out);
}

}  // namespace

// `fuzzyforce controllers` lists every row of the registry, in its order, with its line and keys
TEST(Cli, ControllersListsEveryKindOfTheRegistry) {
  const Result r = run("controllers");
  ASSERT_EQ(r.code, 0) << r.out;
  std::size_t at = 0;
  for (const fuzzyforce::ControllerKind& k : fuzzyforce::controller_kinds()) {
    const std::size_t name = r.out.find(k.name + "\n  " + k.doc + "\n  keys: ", at);
    ASSERT_NE(name, std::string::npos) << k.name << " missing or out of order in:\n" << r.out;
    at = name + k.name.size();
    for (const std::string& key : k.keys) {
      EXPECT_NE(r.out.find(key, name), std::string::npos) << k.name << ": " << key;
    }
  }
  EXPECT_EQ(count_lines(r.out), 3 * static_cast<int>(fuzzyforce::controller_kinds().size()));
}

// `fuzzyforce mjcf` (docs/plants.md): the MuJoCo model of the scenario's plant, with the tool,
// the workpiece and the mapped contact, written to --out (tests/plant loads it in MuJoCo); what
// MuJoCo's plant cannot represent is one error line and exit 2; a run on it says its engine
TEST(Cli, MjcfWritesTheMujocoModelAndRunsOnIt) {
  const fs::path dir = fs::temp_directory_path() / "ff_cli_mjcf";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path xml = dir / "scene.xml";
  const Result r = run("mjcf " + scenario("panda-plane-circle.yaml") + " --out " + xml.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string text = fuzzyforce::testing::read_text(xml);
  EXPECT_EQ(text.rfind("<mujoco", 0), 0u) << text.substr(0, 200);
  for (const char* part : {"integrator=\"RK4\"", "name=\"panda_joint7\"", "name=\"ff_tool\"",
                           "name=\"ff_workpiece\" type=\"plane\"", "solref=\"-"}) {
    EXPECT_NE(text.find(part), std::string::npos) << part;
  }
  const Result mesh =
      run("mjcf " + scenario("ur5e-mesh-contour.yaml") + " --out " + (dir / "m.xml").string());
  EXPECT_EQ(mesh.code, 2);
  EXPECT_EQ(count_lines(mesh.out), 1) << mesh.out;
  EXPECT_NE(mesh.out.find("surface.type: mesh"), std::string::npos) << mesh.out;
  EXPECT_FALSE(fs::exists(dir / "m.xml"));
  const Result on = run("run " + scenario("huang2003-fuzzy.yaml") +
                        " --set plant.engine=mujoco --set simulation.duration=0.6 --out " +
                        (dir / "run").string());
  ASSERT_EQ(on.code, 0) << on.out;
  const std::string metrics = fuzzyforce::testing::read_text(dir / "run" / "metrics.json");
  EXPECT_NE(metrics.find("\"plant_engine\": \"mujoco\""), std::string::npos) << metrics;
  fs::remove_all(dir);
}
