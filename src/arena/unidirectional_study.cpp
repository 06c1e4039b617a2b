// `fuzzyforce study unidirectional`: the grid (the arena's contact models, the conditions of
// docs/controllers.md) and its runs; unidirectional_report.cpp formats the results
#include "fuzzyforce/arena/unidirectional_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "fuzzyforce/core/parallel.hpp"
#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce::arena {

namespace {

// the scenario's pulse starts here, s (huang2003-fuzzy.yaml)
constexpr double kPulseStart = 2.0;

std::vector<Override> overrides(std::initializer_list<const char*> texts) {
  std::vector<Override> out;
  for (const char* t : texts) out.push_back(parse_override(t));
  return out;
}

std::vector<Override> join(std::initializer_list<std::vector<Override>> parts) {
  std::vector<Override> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// the no-pulse run: besides the metrics, the apparent mass along n, the torque headroom at the
// pulse's start and the force envelope of the first and the last 2 s (a growing oscillation
// makes the late one larger)
void free_run(const Scenario& sc, StudyResult& r) {
  RobotData d;
  bool sized = false;
  const double t_end = sc.simulation.duration;
  const double early_end = sc.metrics.from + 2.0;
  const SteppedRun run = stepped_run(sc, [&](const Simulator& sim) {
    if (!sized) {
      d = make_data(sim.plant());
      sized = true;
    }
    const SimSample& s = sim.sample();
    sim.plant().compute(s.q, s.dq, d);
    r.max_mapp = std::max(r.max_mapp, apparent_mass(d, s.normal));
    if (std::abs(s.t - kPulseStart) < 0.5 * sim.dt() && !sc.actuators.torque_limits.empty()) {
      // tau - (J^T n) du must stay inside [-limit, limit] on every joint (the position rows)
      const VectorQ g = d.J.topRows(s.normal.size()).transpose() * s.normal;
      for (int i = 0; i < g.size(); ++i) {
        const double lim = sc.actuators.torque_limits[static_cast<std::size_t>(i)];
        if (g[i] > 0.0) r.push_headroom = std::min(r.push_headroom, (lim + s.tau[i]) / g[i]);
        if (g[i] < 0.0) r.push_headroom = std::min(r.push_headroom, (lim - s.tau[i]) / -g[i]);
      }
    }
    const double dev = std::abs(s.fn - sc.force.desired);
    if (s.t >= sc.metrics.from && s.t <= early_end) r.max_dev_early = std::max(r.max_dev_early, dev);
    if (s.t >= t_end - 2.0) r.max_dev_late = std::max(r.max_dev_late, dev);
  });
  const Metrics& m = run.metrics;
  r.ok = run.ok;
  if (!r.ok) r.failure = run.failure;
  r.separations = m.separations;
  r.lost_s = m.contact_lost_s;
  r.rms_free = m.rms_force_error_N;
  r.max_fn = m.max_normal_force_N;
  r.min_fn = m.min_normal_force_N;
}

}  // namespace

bool StudyResult::stable() const {
  return ok && separations == 0 && max_dev_late <= std::max(max_dev_early, 0.5);
}

bool UnidirectionalStudy::wanted(const std::string& table) const {
  return options.only.empty() ||
         std::find(options.only.begin(), options.only.end(), table) != options.only.end();
}

const StudyResult* UnidirectionalStudy::find(const std::string& table, const std::string& ctrl,
                                             const std::string& contact,
                                             const std::string& cond,
                                             const std::string& variant) const {
  for (std::size_t i = 0; i < cells.size() && i < results.size(); ++i) {
    const StudyCell& c = cells[i];
    if (c.table == table && c.controller == ctrl && c.contact == contact &&
        c.condition == cond && c.variant == variant) {
      return &results[i];
    }
  }
  return nullptr;
}

UnidirectionalStudy unidirectional_study_grid(const UnidirectionalStudyOptions& opt) {
  UnidirectionalStudy st;
  st.options = opt;
  st.contacts = contact_models();
  // the realistic digital conditions of issue 14, all together and one at a time
  const auto zoh = overrides({"simulation.control_period=1.0e-3"});
  const auto delay = overrides({"sensor.force_delay=1.0e-3"});
  const auto noise = overrides({"sensor.force_noise=0.5"});
  const auto low_pass = overrides({"sensor.force_cutoff=100"});
  const std::vector<Override> torque{
      parse_override(fmt::format("actuators.torque_limits=[{0}, {0}]", opt.torque_limit))};
  const std::string torque_label = fmt::format("{} N m", opt.torque_limit);
  const auto model = overrides({"plant={masses: [0.11, 0.11], inertias: [0.33, 0.33]}"});
  st.ideal = {"ideal", "ideal (continuous control, exact sensing)", {}};
  st.realistic = {"realistic",
                  fmt::format("realistic digital (1 kHz ZOH, 1 ms delay, 0.5 N noise, 100 Hz "
                              "low-pass, torque limits {}, +10 % mass)",
                              torque_label),
                  join({zoh, delay, noise, low_pass, torque, model})};
  st.single_conditions = {{"noise", "0.5 N force noise", noise},
                          {"delay", "1 ms force delay", delay},
                          {"zoh_lowpass", "1 kHz ZOH + 100 Hz low-pass", join({zoh, low_pass})},
                          {"zoh_noise", "1 kHz ZOH + 0.5 N noise", join({zoh, noise})},
                          {"torque", "torque limits " + torque_label, torque},
                          {"model", "+10 % mass and inertia", model}};
  // stability over the stiffness range: Kelvin-Voigt 1e3 .. 1e6 N/m at 4 points a decade
  for (int i = 0; i <= 12; ++i) {
    const double k = std::pow(10.0, 3.0 + 0.25 * i);
    st.stiffnesses.push_back(
        {fmt::format("kv{:.4g}", k), fmt::format("{:.4g}", k),
         {parse_override(
             fmt::format("contact={{model: kelvin_voigt, stiffness: {:.6g}, damping: 0}}", k))}});
  }
  // what bounds the margin: one thing changed at a time from the realistic conditions (ours'
  // parameters; the torque limit and the latency for both controllers)
  const auto param = [](const char* key, double v) {
    return StudyChange{fmt::format("{} = {}", key, v),
                       {parse_override(fmt::format("controller.{}={}", key, v))}, false};
  };
  const auto both = [](const char* label, const char* set) {
    return StudyChange{label, {parse_override(set)}, true};
  };
  st.changes = {
      param("force_gain", 0.25),
      param("force_gain", 0.5),
      param("integral_rate", 0.0),
      param("integral_rate", 100.0),
      param("normal_damping", 400.0),
      param("normal_damping", 800.0),
      param("approach_damping", 400.0),
      param("approach_damping", 1200.0),
      param("floor_gain", 0.0),
      param("floor_gain", 5.0),
      both("torque limits 10 N m", "actuators.torque_limits=[10, 10]"),
      both("torque limits 30 N m", "actuators.torque_limits=[30, 30]"),
      both("no torque limits (1e6 N m)", "actuators.torque_limits=[1.0e6, 1.0e6]"),
      both("no force delay", "sensor.force_delay=0"),
      both("2 ms force delay", "sensor.force_delay=2.0e-3"),
      both("2 kHz control", "simulation.control_period=5.0e-4"),
  };

  struct Ctrl {
    std::string key;
    std::vector<Override> sets;
  };
  const std::vector<Ctrl> ctrls{{"fuzzy", {}},
                                {"unidirectional", {parse_override(opt.candidate)}}};
  std::vector<Override> common;
  for (const auto& s : opt.sets) common.push_back(parse_override(s));
  const auto add = [&](const std::string& table, const Ctrl& c, const Variant& contact,
                       const Variant& cond, const std::string& variant,
                       const std::vector<Override>& extra, bool margin) {
    st.cells.push_back({table, c.key, contact.key, cond.key, variant,
                        join({common, contact.sets, cond.sets, c.sets, extra}), margin});
  };
  for (const Variant& cond : {st.realistic, st.ideal}) {
    const std::string table = cond.key == "ideal" ? "ideal" : "contract";
    if (!st.wanted(table)) continue;
    for (const Variant& contact : st.contacts) {
      for (const Ctrl& c : ctrls) add(table, c, contact, cond, "default", {}, true);
    }
  }
  if (st.wanted("spontaneous")) {
    for (const Variant& cond : st.single_conditions) {
      for (const Variant& contact : st.contacts) {
        for (const Ctrl& c : ctrls) add("spontaneous", c, contact, cond, "default", {}, false);
      }
    }
  }
  if (st.wanted("stiffness")) {
    for (const Variant& cond : {st.realistic, st.ideal}) {
      for (const Variant& contact : st.stiffnesses) {
        for (const Ctrl& c : ctrls) add("stiffness", c, contact, cond, "default", {}, false);
      }
    }
  }
  if (st.wanted("sensitivity")) {
    for (const StudyChange& s : st.changes) {
      for (const Variant& contact : st.contacts) {
        for (const Ctrl& c : ctrls) {
          if (c.key == "fuzzy" && !s.both) continue;
          add("sensitivity", c, contact, st.realistic, s.label, s.sets, true);
        }
      }
    }
  }
  return st;
}

StudyResult run_study_cell(const std::string& scenario, const StudyCell& cell) {
  StudyResult r;
  std::vector<Override> free = cell.sets;
  free.push_back(parse_override("disturbances[0].magnitude=0"));
  free_run(load_scenario(scenario, free), r);
  if (!cell.margin) return r;
  const Scenario sc = load_scenario(scenario, cell.sets);
  const Metrics p = run_scenario(sc);
  r.rms_pulse = p.rms_force_error_N;
  r.min_fn_pulse = p.min_normal_force_after_disturbance_N;
  r.separations_pulse = p.separations;
  if (!p.ok) {
    r.ok = false;
    r.failure = p.failure;
  }
  const MarginResult mr = contact_margin(sc);
  r.margin = mr.opens_without_disturbance ? 0.0 : mr.margin;
  r.opens_without = mr.opens_without_disturbance;
  r.margin_failed = mr.failed;
  r.margin_runs = mr.runs;
  return r;
}

UnidirectionalStudy unidirectional_study(const UnidirectionalStudyOptions& opt) {
  UnidirectionalStudy st = unidirectional_study_grid(opt);
  st.results.resize(st.cells.size());
  parallel_for(st.cells.size(), opt.jobs, [&](std::size_t i) {
    st.results[i] = run_study_cell(opt.scenario, st.cells[i]);
    if (opt.cell_done) opt.cell_done();
  });
  return st;
}

}  // namespace fuzzyforce::arena
