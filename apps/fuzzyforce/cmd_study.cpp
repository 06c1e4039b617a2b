// `fuzzyforce study unidirectional`: our unidirectional controller against the paper's fuzzy one
// (arena/unidirectional_study.hpp); writes DIR/study.csv and DIR/study.md and prints study.md
#include "cmd_study.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "exit_codes.hpp"
#include "fuzzyforce/arena/unidirectional_study.hpp"
#include "fuzzyforce/io/recorder.hpp"

namespace fs = std::filesystem;
using namespace fuzzyforce;

void add_study_commands(CLI::App& app, StudyCommands& c) {
  c.study = app.add_subcommand("study", "a measured comparison of docs/ (unidirectional)");
  c.study->require_subcommand(1);
  c.unidirectional = c.study->add_subcommand(
      "unidirectional",
      "our unidirectional controller against the paper's fuzzy one (docs/controllers.md)");
  auto* u = c.unidirectional;
  u->add_option("--torque-limit", c.torque_limit, "the realistic torque limit per joint, N m");
  u->add_option("--scenario", c.scenario, "the paper scenario (fuzzy controller)");
  u->add_option("--out", c.out_dir, "folder for study.md and study.csv");
  u->add_option("--candidate", c.candidate, "the override that selects our controller");
  u->add_option("--set", c.sets, "an override for every cell (key.path=value)");
  u->add_option("--only", c.only,
                "tables to run: contract, ideal, spontaneous, stiffness, sensitivity");
  u->add_option("--jobs", c.jobs, "worker threads (0: all)");
}

int run_study_commands(const StudyCommands& c, bool& handled) {
  handled = c.study != nullptr && *c.study;
  if (!handled) return 0;
  std::atomic<bool> dots{false};
  try {
    arena::UnidirectionalStudyOptions o;
    o.scenario = c.scenario;
    o.candidate = c.candidate;
    o.sets = c.sets;
    o.only = c.only;
    o.jobs = c.jobs;
    o.torque_limit = c.torque_limit;
    // one dot on stderr per finished cell
    o.cell_done = [&dots] {
      dots = true;
      std::fputc('.', stderr);
    };
    const arena::UnidirectionalStudy st = arena::unidirectional_study(o);
    std::fputc('\n', stderr);
    dots = false;
    fs::create_directories(c.out_dir);
    const std::string md = arena::unidirectional_study_markdown(st);
    write_file_atomic((fs::path(c.out_dir) / "study.csv").string(),
                      arena::unidirectional_study_csv(st));
    write_file_atomic((fs::path(c.out_dir) / "study.md").string(), md);
    std::fputs(md.c_str(), stdout);
    return 0;
  } catch (...) {
    if (dots) std::fputc('\n', stderr);
    return report_current_exception();
  }
}
