// the arena's grid and its cells: margin, printed pulse, no pulse, approach
#include "fuzzyforce/arena/arena.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "fuzzyforce/arena/tune.hpp"
#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/schema/tree.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/runner.hpp"

namespace fuzzyforce::arena {

namespace fs = std::filesystem;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStabilitySpan = 2.0;       // s: the early and late windows
constexpr double kStabilityTolerance = 0.5;  // N
constexpr double kStabilityGrowth = 2.0;     // late / early envelope that counts as growing
constexpr double kOvershootWindow = 0.5;     // s after the first contact
}  // namespace

std::vector<Variant> contact_models() {
  std::vector<Variant> v{{"rigid_unilateral",
                          "rigid unilateral",
                          {{"contact", "{model: rigid_unilateral, restitution: 0}"}}}};
  for (const char* k : {"1e3", "1e4", "1e5", "1e6"}) {
    v.push_back({fmt::format("kv{}", k), fmt::format("Kelvin-Voigt {} N/m", k),
                 {{"contact", fmt::format("{{model: kelvin_voigt, stiffness: {}, damping: 0}}", k)}}});
  }
  v.push_back({"hunt_crossley",
               "Hunt-Crossley 1e5 N/m^1.5",
               {{"contact", "{model: hunt_crossley, stiffness: 1.0e5, exponent: 1.5, damping: 0.2}"}}});
  return v;
}

std::vector<Variant> conditions(bool planar) {
  std::vector<Override> real{{"simulation.control_period", "1.0e-3"},
                             {"sensor.force_delay", "1.0e-3"},
                             {"sensor.force_noise", "0.5"},
                             {"sensor.force_cutoff", "100"}};
  if (planar) {
    real.push_back({"actuators.torque_limits", "[20, 20]"});
    real.push_back({"plant", "{masses: [0.11, 0.11], inertias: [0.33, 0.33]}"});
  } else {
    real.push_back({"actuators.torque_limits", "[87, 87, 87, 87, 12, 12, 12]"});
    real.push_back({"plant", "{payload: {mass: 0.3}}"});
  }
  return {{"ideal", "ideal (continuous control, exact sensing)", {}},
          {"realistic",
           planar ? "realistic digital (1 kHz ZOH, 1 ms delay, 0.5 N noise, 100 Hz low-pass, "
                    "20 N m torque limits, +10 % mass and inertia)"
                  : "realistic digital (1 kHz ZOH, 1 ms delay, 0.5 N noise, 100 Hz low-pass, "
                    "rated torque limits, unmodelled 0.3 kg payload)",
           real}};
}

std::vector<ArenaController> arena_controllers(const std::string& tuned_dir,
                                               std::vector<std::string>* warnings) {
  std::vector<ArenaController> refs{
      {"impedance@paper", "impedance", "paper", default_controller("impedance")},
      {"fuzzy_unidirectional@paper", "fuzzy_unidirectional", "paper",
       default_controller("fuzzy_unidirectional")},
      {"unidirectional@defaults", "unidirectional", "defaults",
       default_controller("unidirectional")}};
  std::vector<ArenaController> out;
  for (const std::string& type : arena_controller_types()) {
    std::error_code ec;
    const std::string file =
        tuned_dir.empty() ? std::string() : (fs::path(tuned_dir) / (type + ".yaml")).string();
    if (!file.empty() && fs::exists(file, ec)) {
      out.push_back({type, type, "tuned", read_fragment_controller(file)});
      continue;
    }
    const std::string key = type + "@defaults";
    if (warnings != nullptr) {
      warnings->push_back(fmt::format(
          "arena: {}: no tuned gains ({}); the entry runs at its defaults as {}", type,
          file.empty() ? "no folder of tuned fragments found; pass --tuned DIR"
                       : fmt::format("{} not found", file),
          key));
    }
    const bool is_reference = std::any_of(refs.begin(), refs.end(),
                                          [&](const ArenaController& r) { return r.key == key; });
    if (!is_reference) out.push_back({key, type, "defaults", default_controller(type)});
  }
  out.insert(out.end(), refs.begin(), refs.end());
  return out;
}

std::vector<CellDef> arena_cells(const ArenaOptions& opt,
                                 std::vector<std::string>* warnings) {
  struct Arm {
    std::string key, file;
    bool planar;
    std::vector<std::string> contacts;  // empty: all
  };
  std::vector<Arm> arms{{"paper", "huang2003-fuzzy.yaml", true, {}}};
  if (opt.quick) {
    arms[0].contacts = {"rigid_unilateral", "kv1e4"};
  } else if (opt.panda) {
    // a Panda step costs about 10x a 2-link one: one contact model, both conditions
    arms.push_back({"panda", "panda-plane-circle.yaml", false, {"kv1e4"}});
  }
  const std::vector<ArenaController> ctrls = arena_controllers(opt.tuned_dir, warnings);
  std::vector<CellDef> cells;
  for (const Arm& arm : arms) {
    const std::string file = (fs::path(opt.scenario_dir) / arm.file).string();
    for (const Variant& cond : conditions(arm.planar)) {
      for (const Variant& contact : contact_models()) {
        if (!arm.contacts.empty() &&
            std::find(arm.contacts.begin(), arm.contacts.end(), contact.key) == arm.contacts.end()) {
          continue;
        }
        for (const ArenaController& c : ctrls) {
          CellDef d{arm.key, c.key, c.type, c.gains, contact.key, cond.key, file, {}};
          d.overrides = contact.sets;
          d.overrides.insert(d.overrides.end(), cond.sets.begin(), cond.sets.end());
          d.overrides.push_back({"controller", c.controller});
          cells.push_back(std::move(d));
        }
      }
    }
  }
  return cells;
}

Scenario approach_scenario(const Scenario& base, double gap, double speed, double duration) {
  Scenario sc = base;
  for (auto& d : sc.disturbances) d.magnitude = 0.0;
  sc.simulation.duration = duration;
  sc.metrics.from = 0.0;
  Simulator start(sc);  // at rest on the reference
  const SimSample& s = start.sample();
  const RobotModel& arm = start.plant();
  const int m = arm.task_dim();
  const int p = position_rows(m);
  RobotData d = make_data(arm);
  Eigen::VectorXd q = s.q;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  Eigen::VectorXd target = s.x + gap * s.normal.head(p);
  // Newton on the position rows; a pose task's angular rows are held (zero rotation error to
  // first order)
  double err = kInf;
  for (int it = 0; it < 50 && err > 1e-12; ++it) {
    arm.compute(VectorQ(q), VectorQ(zero), d);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
    e.head(p) = target - d.x.head(p);
    err = e.norm();
    const Eigen::MatrixXd J = d.J;
    q += J.completeOrthogonalDecomposition().pseudoInverse() * e;
  }
  arm.compute(VectorQ(q), VectorQ(zero), d);
  if ((target - d.x.head(p)).norm() > 1e-9) {
    throw ScenarioError(fmt::format("{}: approach: the start {} mm off the surface is out of reach",
                                    base.source, gap * 1e3));
  }
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m);
  v.head(p) = s.ref.v.head(p) - speed * s.normal.head(p);
  const Eigen::MatrixXd J = d.J;
  const Eigen::VectorXd dq = J.completeOrthogonalDecomposition().pseudoInverse() * v;
  sc.initial.at_reference = false;
  sc.initial.q.assign(q.data(), q.data() + q.size());
  sc.initial.dq.assign(dq.data(), dq.data() + dq.size());
  return sc;
}

SteppedRun stepped_run(const Scenario& sc, const std::function<void(const Simulator&)>& each_step) {
  Simulator sim(sc);
  MetricsAccumulator acc(sc.metrics.from, sc.force.desired, sc.force.max, kInf);
  acc.add(sim.sample(), 0.0);
  const Status st = step_until(sim, sim.total_steps(), &acc, [&](const Simulator& s) {
    each_step(s);
    return true;
  });
  SteppedRun r;
  r.metrics = acc.finish(sim.step_index(), 0.0);
  r.ok = st == Status::kOk;
  if (!r.ok) r.failure = sim.failure();
  return r;
}

namespace {

void note_failure(CellResult& r, const std::string& what, const std::string& why) {
  if (r.ok) r.failure = fmt::format("{}: {}", what, why);
  r.ok = false;
}

// the no-pulse run, stepped to keep f_n(t) for the stability detector
void free_run(const Scenario& base, CellResult& r) {
  Scenario sc = base;
  for (auto& d : sc.disturbances) d.magnitude = 0.0;
  std::vector<double> t, fn;
  const auto steps = static_cast<std::size_t>(std::llround(sc.simulation.duration / sc.simulation.dt));
  t.reserve(steps + 1);
  fn.reserve(steps + 1);
  const SteppedRun run = stepped_run(sc, [&](const Simulator& sim) {
    t.push_back(sim.sample().t);
    fn.push_back(sim.sample().fn);
  });
  const Metrics& mt = run.metrics;
  const bool faulted = !run.ok;
  if (faulted) note_failure(r, "no pulse", run.failure);
  r.separations = mt.separations;
  r.contact_lost_s = mt.contact_lost_s;
  r.rms_force_error_N = mt.rms_force_error_N;
  r.peak_force_N = mt.max_normal_force_N;
  r.peak_over_fmax_N = std::max(0.0, mt.max_normal_force_N - sc.force.max);
  r.over_max_s = mt.over_max_s;
  r.limit_cycle = mt.limit_cycle;
  r.limit_cycle_amplitude_N = mt.limit_cycle_amplitude_N;
  r.limit_cycle_period_s = mt.limit_cycle_period_s;
  r.stability = stability(t, fn, sc.force.desired, sc.metrics.from, kStabilitySpan,
                          kStabilityTolerance, kStabilityGrowth, faulted);
}

void approach_run(const Scenario& base, CellResult& r, const std::string& trace_path) {
  const Scenario sc = approach_scenario(base);
  Simulator sim(sc);
  std::vector<double> t{sim.sample().t}, fn{sim.sample().fn};
  const Status st = step_until(sim, sim.total_steps(), nullptr, [&](const Simulator& s) {
    t.push_back(s.sample().t);
    fn.push_back(s.sample().fn);
    return true;
  });
  if (st != Status::kOk) note_failure(r, "approach", sim.failure());
  r.approach = first_contact_overshoot(t, fn, sc.force.desired, kOvershootWindow);
  if (trace_path.empty()) return;
  std::string text = "# t - t_contact (s), f_n (N): approach from 5 mm at 0.1 m/s\n";
  const double t0 = r.approach.contact ? r.approach.t_contact : 0.0;
  const long every = std::max(1L, std::lround(1e-3 / sc.simulation.dt));
  for (std::size_t i = 0; i < t.size(); i += static_cast<std::size_t>(every)) {
    text += fmt::format("{:.6g} {:.6g}\n", t[i] - t0, fn[i]);
  }
  write_file_atomic(trace_path, text);
}

}  // namespace

CellResult run_cell(const CellDef& cell, const std::string& trace_path) {
  CellResult r;
  Scenario sc;
  try {
    sc = load_scenario(cell.scenario, cell.overrides);
  } catch (const ScenarioError& e) {
    note_failure(r, "load", e.what());
    return r;
  }
  try {
    const MarginResult mr = contact_margin(sc);
    r.opens_without_pulse = mr.opens_without_disturbance;
    r.margin_N = mr.opens_without_disturbance ? 0.0 : mr.margin;
    r.margin_bracketed = mr.bracketed;
    r.margin_runs = mr.runs;
    if (mr.failed) note_failure(r, "margin", "a trial run failed");
    // the same search with the pulse at the other poses (a contact that opens with no pulse
    // opens there too: 0)
    double* at[] = {nullptr, &r.margin_t4_2_N, &r.margin_t5_5_N};
    r.margin_min_N = r.margin_N;
    for (std::size_t i = 1; i < std::size(kPulsePoses); ++i) {
      Scenario moved = sc;
      for (auto& d : moved.disturbances) d.start += kPulsePoses[i] - kPulsePoses[0];
      const MarginResult mi = mr.opens_without_disturbance ? mr : contact_margin(moved);
      if (mi.failed) note_failure(r, "margin", fmt::format("a trial run at t = {} s failed",
                                                           kPulsePoses[i]));
      *at[i] = mi.opens_without_disturbance ? 0.0 : mi.margin;
      r.margin_min_N = std::min(r.margin_min_N, *at[i]);
    }
    const Metrics p = run_scenario(sc);
    if (!p.ok) note_failure(r, "printed pulse", p.failure);
    r.pulse_separations = p.separations;
    r.pulse_contact_lost_s = p.contact_lost_s;
    r.pulse_rms_force_error_N = p.rms_force_error_N;
    free_run(sc, r);
    approach_run(sc, r, trace_path);
  } catch (const std::exception& e) {
    note_failure(r, "cell", e.what());
  }
  return r;
}

const std::vector<std::string>& cell_columns() {
  static const std::vector<std::string> c{
      "arm", "controller", "type", "gains", "contact", "condition",
      "margin_N", "opens_without_pulse", "margin_bracketed", "margin_runs",
      "margin_t4_2_N", "margin_t5_5_N", "margin_min_N",
      "separations", "contact_lost_s", "rms_force_error_N", "peak_force_N", "peak_over_fmax_N",
      "over_max_s", "stable", "early_envelope_N", "late_envelope_N",
      "limit_cycle", "limit_cycle_amplitude_N", "limit_cycle_period_s",
      "pulse_separations", "pulse_contact_lost_s", "pulse_rms_force_error_N",
      "approach_contact", "approach_t_contact_s", "approach_peak_N", "approach_overshoot_N",
      "approach_overshoot_pct", "status", "failure"};
  return c;
}

namespace {

std::string row_line(std::size_t index, const CellDef& d, const CellResult& r) {
  const auto n = [](double v) { return format_number(v); };
  const auto b = [](bool v) { return std::string(v ? "1" : "0"); };
  std::vector<std::string> f{
      fmt::format("{}", index), d.arm, d.controller, d.type, d.gains, d.contact, d.condition,
      n(r.margin_N), b(r.opens_without_pulse), b(r.margin_bracketed),
      fmt::format("{}", r.margin_runs), n(r.margin_t4_2_N), n(r.margin_t5_5_N),
      n(r.margin_min_N), fmt::format("{}", r.separations), n(r.contact_lost_s),
      n(r.rms_force_error_N), n(r.peak_force_N), n(r.peak_over_fmax_N), n(r.over_max_s),
      b(r.stability.stable), n(r.stability.early_N), n(r.stability.late_N),
      b(r.limit_cycle), n(r.limit_cycle_amplitude_N), n(r.limit_cycle_period_s),
      fmt::format("{}", r.pulse_separations), n(r.pulse_contact_lost_s),
      n(r.pulse_rms_force_error_N), b(r.approach.contact), n(r.approach.t_contact),
      n(r.approach.peak_N), n(r.approach.overshoot_N), n(r.approach.overshoot_pct),
      r.ok ? "ok" : "failed", r.failure};
  std::string line;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i > 0) line += ',';
    std::string field = f[i];
    for (char& ch : field) {
      if (ch == '\n' || ch == '\r') ch = ' ';
    }
    line += sweep_detail::csv_field(field);
  }
  return line + "\n";
}

std::uint64_t fnv(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

// the report (report.cpp)
std::string write_arena_outputs(const std::string& dir, const std::vector<std::string>& header,
                                const std::vector<std::vector<std::string>>& rows, bool quick,
                                double wall_s);

ArenaRun run_arena(const ArenaOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  ArenaRun result;
  const std::vector<CellDef> cells = arena_cells(opt, &result.warnings);
  // every cell's scenario must load before anything runs
  std::uint64_t h = fnv(1469598103934665603ULL, "fuzzyforce arena 1");
  for (const CellDef& c : cells) {
    load_scenario(c.scenario, c.overrides);
    h = fnv(h, schema::read_scenario_file(c.scenario));
    for (const Override& o : c.overrides) h = fnv(h, o.path + "=" + o.value + "\n");
  }
  const fs::path out(opt.out_dir);
  const fs::path cells_dir = out / "cells";
  const fs::path traces = out / "traces";
  fs::create_directories(traces);
  std::vector<std::string> header{"index"};
  for (const auto& c : cell_columns()) header.push_back(c);
  std::string header_line;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i > 0) header_line += ',';
    header_line += header[i];
  }

  // cells of another set of columns (another version's) are not resumed
  h = fnv(h, header_line);
  RowJob job;
  job.info.sweep = opt.quick ? "fuzzyforce arena --quick" : "fuzzyforce arena";
  job.info.fingerprint = fmt::format("{:016x}", h);
  job.info.runs = cells.size();
  job.info.header = header_line;
  job.row = [&](std::size_t i, const std::atomic<bool>*) -> std::optional<SweepRow> {
    const std::string trace = (traces / fmt::format("{}.dat", i)).string();
    const CellResult r = run_cell(cells[i], trace);
    SweepRow row;
    row.line = row_line(i, cells[i], r);
    row.status = r.ok ? "ok" : "failed";
    row.message = r.failure;
    return row;
  };
  SweepOptions so;
  so.out_dir = cells_dir.string();
  so.jobs = opt.jobs;
  so.plot = false;
  so.progress = opt.progress ? ProgressStyle::kAuto : ProgressStyle::kNone;
  // resume a run of the same grid; start over for another one
  {
    std::error_code ec;
    const fs::path info = cells_dir / "sweep.json";
    so.resume = true;
    if (fs::exists(info, ec)) {
      so.force = read_sweep_info(info.string()).fingerprint != job.info.fingerprint;
      so.resume = !so.force;
    }
  }
  const SweepSummary summary = run_rows(job, so);
  if (summary.interrupted) {
    throw std::runtime_error(fmt::format("{}: arena interrupted; run it again to resume",
                                         opt.out_dir));
  }
  // the rows, in index order
  std::ifstream in(summary.results);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty()) rows.push_back(sweep_detail::csv_split(line));
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.table = write_arena_outputs(opt.out_dir, header, rows, opt.quick,
                                     summary.done_before > 0 ? -1.0 : wall);
  result.summary = fmt::format(
      "arena: {} cells ({} computed now, {} resumed, {} failed) in {:.1f} s; wrote {}/arena.md, "
      "arena.csv, arena.json\n",
      rows.size(), summary.done_now, summary.done_before, summary.failed, wall, opt.out_dir);
  return result;
}

}  // namespace fuzzyforce::arena
