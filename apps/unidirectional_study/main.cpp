// unidirectional_study: the measured comparison of docs/controllers.md, section
// "unidirectional": our unidirectional controller against the paper's fuzzy controller on the
// paper's arm, on every contact model, under ideal and realistic digital conditions (and each
// imperfection alone), with no pulse (spontaneous contact loss, stability) and with the
// outward pulse (RMS force error, contact-retention margin by sim/margin.hpp). Every number of
// that section comes from this program; scripts/unidirectional-study.sh runs it and splices
// its tables into the document. No physics here: it composes the library's runs.
//
//   unidirectional_study --scenario scenarios/huang2003-fuzzy.yaml --out DIR [--jobs N]
//                        [--candidate YAML] [--only TABLE] [--set key=value ...]

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "fuzzyforce/core/parallel.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fs = std::filesystem;
using namespace fuzzyforce;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// the scenario's pulse starts here, s (huang2003-fuzzy.yaml)
constexpr double kPulseStart = 2.0;

// ---- the grid -------------------------------------------------------------------------------

struct Variant {
  std::string key;    // in the CSV
  std::string label;  // in the tables
  std::vector<std::string> sets;
};

// the contact models of issue 14 (Kelvin-Voigt undamped as in the shipped scenario;
// Hunt-Crossley as scripts/compare-runs.sh; a plastic rigid impact as the reproduction)
std::vector<Variant> contact_models() {
  std::vector<Variant> v{
      {"rigid_unilateral", "rigid unilateral", {"contact={model: rigid_unilateral, restitution: 0}"}}};
  for (const char* k : {"1e3", "1e4", "1e5", "1e6"}) {
    v.push_back({fmt::format("kv{}", k), fmt::format("Kelvin-Voigt {} N/m", k),
                 {fmt::format("contact={{model: kelvin_voigt, stiffness: {}, damping: 0}}", k)}});
  }
  v.push_back({"hunt_crossley", "Hunt-Crossley 1e5 N/m^1.5",
               {"contact={model: hunt_crossley, stiffness: 1.0e5, exponent: 1.5, damping: 0.2}"}});
  return v;
}

// the realistic digital conditions of issue 14, all together and one at a time
const std::vector<std::string> kZoh{"simulation.control_period=1.0e-3"};
const std::vector<std::string> kDelay{"sensor.force_delay=1.0e-3"};
const std::vector<std::string> kNoise{"sensor.force_noise=0.5"};
const std::vector<std::string> kLowPass{"sensor.force_cutoff=100"};
// the torque limit per joint, N m (--torque-limit)
std::vector<std::string> kTorque{"actuators.torque_limits=[10, 10]"};
std::string torque_label = "10 N m";
const std::vector<std::string> kModel{"plant={masses: [0.11, 0.11], inertias: [0.33, 0.33]}"};

std::vector<std::string> join(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Variant ideal() { return {"ideal", "ideal (continuous control, exact sensing)", {}}; }
Variant realistic() {
  return {"realistic",
          fmt::format("realistic digital (1 kHz ZOH, 1 ms delay, 0.5 N noise, 100 Hz low-pass, "
                      "torque limits {}, +10 % mass)",
                      torque_label),
          join({kZoh, kDelay, kNoise, kLowPass, kTorque, kModel})};
}
std::vector<Variant> single_conditions() {
  return {{"noise", "0.5 N force noise", kNoise},
          {"delay", "1 ms force delay", kDelay},
          {"zoh_lowpass", "1 kHz ZOH + 100 Hz low-pass", join({kZoh, kLowPass})},
          {"zoh_noise", "1 kHz ZOH + 0.5 N noise", join({kZoh, kNoise})},
          {"torque", "torque limits " + torque_label, kTorque},
          {"model", "+10 % mass and inertia", kModel}};
}

// ---- one cell -------------------------------------------------------------------------------

struct Cell {
  std::string table, controller, contact, condition, variant;
  std::vector<std::string> sets;
  bool margin = false;  // also the margin (and the printed-pulse run)
};

struct Result {
  // no pulse, whole run
  long separations = 0;
  double lost_s = 0.0, rms_free = 0.0, max_fn = 0.0, min_fn = 0.0, max_dev_late = 0.0,
         max_dev_early = 0.0, max_mapp = 0.0;
  // with torque limits: the most normal force the joints can add at the pulse's start (t = 2 s)
  // on top of what they apply there, N (inf without limits)
  double push_headroom = kInf;
  bool ok = true;
  std::string failure;
  // printed pulse, whole run
  double rms_pulse = 0.0, min_fn_pulse = 0.0;
  long separations_pulse = 0;
  // margin
  double margin = 0.0;
  bool opens_without = false, margin_failed = false;
  int margin_runs = 0;
};

// the no-pulse run, stepped here to add the apparent mass along n and the force envelope of
// the first and the last 2 s (a growing oscillation makes the late one larger)
void free_run(const Scenario& sc, Result& r) {
  Simulator sim(sc);
  MetricsAccumulator acc(sc.metrics.from, sc.force.desired, sc.force.max, kInf);
  acc.add(sim.sample(), 0.0);
  RobotData d = make_data(sim.plant());
  const double t_end = sc.simulation.duration;
  const double early_end = sc.metrics.from + 2.0;
  Status st = Status::kOk;
  while (sim.step_index() < sim.total_steps()) {
    st = sim.step();
    if (st != Status::kOk) break;
    const SimSample& s = sim.sample();
    acc.add(s, sim.dt());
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
  }
  const Metrics m = acc.finish(sim.step_index(), 0.0);
  r.ok = st == Status::kOk;
  if (!r.ok) r.failure = sim.failure();
  r.separations = m.separations;
  r.lost_s = m.contact_lost_s;
  r.rms_free = m.rms_force_error_N;
  r.max_fn = m.max_normal_force_N;
  r.min_fn = m.min_normal_force_N;
}

Result run_cell(const std::string& scenario, const std::vector<std::string>& sets, bool margin) {
  std::vector<Override> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  Result r;
  std::vector<Override> free = ov;
  free.push_back(parse_override("disturbances[0].magnitude=0"));
  free_run(load_scenario(scenario, free), r);
  if (!margin) return r;
  const Scenario sc = load_scenario(scenario, ov);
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

// ---- formatting -----------------------------------------------------------------------------

std::string num(double v, int digits = 4) {
  if (std::isinf(v)) return "inf";
  return fmt::format("{:.{}g}", v, digits);
}

std::string margin_text(const Result& r) {
  if (r.margin_failed) return "failed";
  if (r.opens_without) return "0 (opens with no pulse)";
  return num(r.margin);
}

std::string ratio_text(const Result& ours, const Result& theirs) {
  if (theirs.opens_without || theirs.margin <= 0.0) {
    return ours.opens_without ? "- (both open with no pulse)" : "inf (fuzzy opens with no pulse)";
  }
  return num(ours.margin / theirs.margin, 3);
}

// bounded: the run finished, no separation, and the force envelope of the last 2 s is no wider
// than that of the first 2 s (no growing oscillation)
bool stable(const Result& r) {
  return r.ok && r.separations == 0 && r.max_dev_late <= std::max(r.max_dev_early, 0.5);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"unidirectional_study: our unidirectional controller against the paper's fuzzy one"};
  std::string scenario = "scenarios/huang2003-fuzzy.yaml";
  std::string out_dir = "out/unidirectional-study";
  std::string candidate = "controller={type: unidirectional}";
  std::vector<std::string> sets;
  std::vector<std::string> only;
  int jobs = 0;
  double torque_limit = 10.0;
  app.add_option("--torque-limit", torque_limit, "the realistic torque limit per joint, N m");
  app.add_option("--scenario", scenario, "the paper scenario (fuzzy controller)");
  app.add_option("--out", out_dir, "folder for study.md and study.csv");
  app.add_option("--candidate", candidate, "the override that selects our controller");
  app.add_option("--set", sets, "an override for every cell (key.path=value)");
  app.add_option("--only", only, "tables to run: contract, ideal, spontaneous, stiffness, sensitivity");
  app.add_option("--jobs", jobs, "worker threads (0: all)");
  CLI11_PARSE(app, argc, argv);
  kTorque = {fmt::format("actuators.torque_limits=[{0}, {0}]", torque_limit)};
  torque_label = fmt::format("{} N m", torque_limit);

  const auto wanted = [&](const std::string& t) {
    return only.empty() || std::find(only.begin(), only.end(), t) != only.end();
  };
  const std::vector<Variant> contacts = contact_models();
  struct Ctrl {
    std::string key, label;
    std::vector<std::string> sets;
  };
  const std::vector<Ctrl> ctrls{{"fuzzy", "paper's fuzzy", {}},
                                {"unidirectional", "unidirectional", {candidate}}};
  std::vector<Cell> cells;
  const auto add = [&](const std::string& table, const Ctrl& c, const Variant& contact,
                       const Variant& cond, const std::string& variant,
                       const std::vector<std::string>& extra, bool margin) {
    Cell cell{table, c.key, contact.key, cond.key, variant, {}, margin};
    cell.sets = join({sets, contact.sets, cond.sets, c.sets, extra});
    cells.push_back(std::move(cell));
  };
  for (const Variant& cond : {realistic(), ideal()}) {
    const std::string table = cond.key == "ideal" ? "ideal" : "contract";
    if (!wanted(table)) continue;
    for (const Variant& contact : contacts) {
      for (const Ctrl& c : ctrls) add(table, c, contact, cond, "default", {}, true);
    }
  }
  if (wanted("spontaneous")) {
    for (const Variant& cond : single_conditions()) {
      for (const Variant& contact : contacts) {
        for (const Ctrl& c : ctrls) add("spontaneous", c, contact, cond, "default", {}, false);
      }
    }
  }
  // stability over the stiffness range: Kelvin-Voigt 1e3 .. 1e6 N/m at 4 points a decade
  std::vector<Variant> stiff;
  for (int i = 0; i <= 12; ++i) {
    const double k = std::pow(10.0, 3.0 + 0.25 * i);
    stiff.push_back({fmt::format("kv{:.4g}", k), fmt::format("{:.4g}", k),
                     {fmt::format("contact={{model: kelvin_voigt, stiffness: {:.6g}, damping: 0}}", k)}});
  }
  if (wanted("stiffness")) {
    for (const Variant& cond : {realistic(), ideal()}) {
      for (const Variant& contact : stiff) {
        for (const Ctrl& c : ctrls) add("stiffness", c, contact, cond, "default", {}, false);
      }
    }
  }
  // what bounds the margin: one thing changed at a time from the realistic conditions (ours'
  // parameters; the torque limit and the latency for both controllers)
  struct Sens {
    std::string label;
    std::vector<std::string> sets;
    bool both;  // run the fuzzy controller too
  };
  const auto param = [](const char* key, double v) {
    return Sens{fmt::format("{} = {}", key, v), {fmt::format("controller.{}={}", key, v)}, false};
  };
  const std::vector<Sens> sens{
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
      {"torque limits 10 N m", {"actuators.torque_limits=[10, 10]"}, true},
      {"torque limits 30 N m", {"actuators.torque_limits=[30, 30]"}, true},
      {"no torque limits (1e6 N m)", {"actuators.torque_limits=[1.0e6, 1.0e6]"}, true},
      {"no force delay", {"sensor.force_delay=0"}, true},
      {"2 ms force delay", {"sensor.force_delay=2.0e-3"}, true},
      {"2 kHz control", {"simulation.control_period=5.0e-4"}, true},
  };
  if (wanted("sensitivity")) {
    for (const Sens& s : sens) {
      for (const Variant& contact : contacts) {
        for (const Ctrl& c : ctrls) {
          if (c.key == "fuzzy" && !s.both) continue;
          add("sensitivity", c, contact, realistic(), s.label, s.sets, true);
        }
      }
    }
  }

  std::vector<Result> results(cells.size());
  try {
    parallel_for(cells.size(), jobs, [&](std::size_t i) {
      results[i] = run_cell(scenario, cells[i].sets, cells[i].margin);
      std::fprintf(stderr, ".");
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nerror: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "\n");

  const auto find = [&](const std::string& table, const std::string& ctrl, const std::string& contact,
                        const std::string& cond, const std::string& variant) -> const Result* {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell& c = cells[i];
      if (c.table == table && c.controller == ctrl && c.contact == contact &&
          c.condition == cond && c.variant == variant) {
        return &results[i];
      }
    }
    return nullptr;
  };

  fs::create_directories(out_dir);
  // the CSV: one row per cell
  {
    std::ofstream csv(fs::path(out_dir) / "study.csv");
    csv << "table,controller,contact,condition,variant,status,separations,contact_lost_s,"
           "rms_force_error_N,max_normal_force_N,min_normal_force_N,max_dev_early_N,"
           "max_dev_late_N,max_apparent_mass_kg,push_headroom_N,stable,rms_force_error_pulse_N,"
           "min_normal_force_after_pulse_N,margin_N,opens_without_pulse,margin_runs\n";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell& c = cells[i];
      const Result& r = results[i];
      csv << fmt::format("{},{},{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},",
                         c.table, c.controller, c.contact, c.condition, c.variant,
                         r.ok ? "ok" : "failed", r.separations, r.lost_s, r.rms_free, r.max_fn,
                         r.min_fn, r.max_dev_early, r.max_dev_late, r.max_mapp,
                         r.push_headroom, stable(r) ? 1 : 0);
      if (c.margin) {
        csv << fmt::format("{:.6g},{:.6g},{:.6g},{},{}\n", r.rms_pulse, r.min_fn_pulse, r.margin,
                           r.opens_without ? 1 : 0, r.margin_runs);
      } else {
        csv << ",,,,\n";
      }
    }
  }

  std::string md;
  const auto row = [&](std::vector<std::string> cols) {
    md += "| ";
    for (std::size_t i = 0; i < cols.size(); ++i) md += cols[i] + (i + 1 < cols.size() ? " | " : " |\n");
  };
  for (const Variant& cond : {realistic(), ideal()}) {
    const std::string table = cond.key == "ideal" ? "ideal" : "contract";
    if (!wanted(table)) continue;
    md += fmt::format("\n**{}**\n\n", cond.label);
    const bool with_ideal = table == "contract" && wanted("ideal");
    row({"contact model", "fuzzy margin (N)", "unidirectional margin (N)", "ratio",
         with_ideal ? "fuzzy ideal margin (N), ratio to it" : "-",
         "torque headroom at t = 2 s (N)",
         "fuzzy separations / lost (s), no pulse", "unidirectional separations / lost (s), no pulse",
         "fuzzy RMS force error (N), pulse / no pulse",
         "unidirectional RMS force error (N), pulse / no pulse", "unidirectional stable"});
    row({"---", "---", "---", "---", "---", "---", "---", "---", "---", "---", "---"});
    for (const Variant& contact : contacts) {
      const Result* f = find(table, "fuzzy", contact.key, cond.key, "default");
      const Result* u = find(table, "unidirectional", contact.key, cond.key, "default");
      const Result* fi = with_ideal ? find("ideal", "fuzzy", contact.key, "ideal", "default") : nullptr;
      row({contact.label, margin_text(*f), margin_text(*u), ratio_text(*u, *f),
           fi ? fmt::format("{}, {}", margin_text(*fi), ratio_text(*u, *fi)) : "-",
           std::isinf(u->push_headroom) ? "unlimited" : num(u->push_headroom),
           fmt::format("{} / {}", f->separations, num(f->lost_s)),
           fmt::format("{} / {}", u->separations, num(u->lost_s)),
           fmt::format("{} / {}", num(f->rms_pulse), num(f->rms_free)),
           fmt::format("{} / {}", num(u->rms_pulse), num(u->rms_free)),
           stable(*u) ? "yes" : (u->ok ? "no" : "failed: " + u->failure)});
    }
    // the claims of this table in one paragraph, from the rows above
    double worst = kInf, worst_ideal = kInf;
    std::string worst_at, worst_ideal_at, rms_worse;
    int fuzzy_opens = 0;
    long our_separations = 0;
    double mapp = 0.0;
    bool all_stable = true;
    for (const Variant& contact : contacts) {
      const Result* f = find(table, "fuzzy", contact.key, cond.key, "default");
      const Result* u = find(table, "unidirectional", contact.key, cond.key, "default");
      const Result* fi = with_ideal ? find("ideal", "fuzzy", contact.key, "ideal", "default") : nullptr;
      our_separations += u->separations;
      mapp = std::max(mapp, u->max_mapp);
      all_stable = all_stable && stable(*u);
      if (u->rms_pulse > f->rms_pulse) rms_worse += (rms_worse.empty() ? "" : ", ") + contact.key;
      if (f->opens_without || f->margin <= 0.0) {
        ++fuzzy_opens;
      } else if (u->margin / f->margin < worst) {
        worst = u->margin / f->margin;
        worst_at = contact.key;
      }
      if (fi && fi->margin > 0.0 && u->margin / fi->margin < worst_ideal) {
        worst_ideal = u->margin / fi->margin;
        worst_ideal_at = contact.key;
      }
    }
    md += fmt::format(
        "\nThe runs with no pulse (10 s) pass the arm through an apparent mass along the normal "
        "of up to {} kg. Over these {} contact models: unidirectional separates {} times with no "
        "pulse and is {}; the fuzzy controller opens with no pulse on {} of them; where it does "
        "not, the smallest margin ratio is {} ({}); unidirectional's RMS force error under the "
        "pulse is above the fuzzy one's on {}.",
        num(mapp, 3), contacts.size(), our_separations,
        all_stable ? "stable on all" : "NOT stable on all", fuzzy_opens, num(worst, 3), worst_at,
        rms_worse.empty() ? "none" : rms_worse);
    if (with_ideal) {
      md += fmt::format(" Against the fuzzy controller's margins under ideal conditions the "
                        "smallest ratio is {} ({}).",
                        num(worst_ideal, 3), worst_ideal_at);
    }
    md += "\n";
  }
  if (wanted("spontaneous")) {
    md += "\n**No pulse, one imperfection at a time: separations / time out of contact (s)**\n\n";
    std::vector<std::string> head{"condition"}, rule{"---"};
    for (const Variant& contact : contacts) {
      head.push_back(contact.key + " fuzzy");
      head.push_back(contact.key + " ours");
      rule.push_back("---");
      rule.push_back("---");
    }
    row(head);
    row(rule);
    for (const Variant& cond : single_conditions()) {
      std::vector<std::string> cols{cond.label};
      for (const Variant& contact : contacts) {
        for (const char* c : {"fuzzy", "unidirectional"}) {
          const Result* r = find("spontaneous", c, contact.key, cond.key, "default");
          cols.push_back(fmt::format("{} / {}", r->separations, num(r->lost_s, 3)));
        }
      }
      row(cols);
    }
    long ours = 0, theirs = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].table != "spontaneous") continue;
      (cells[i].controller == "fuzzy" ? theirs : ours) += results[i].separations;
    }
    md += fmt::format("\nSeparations over these {} runs of 10 s: fuzzy {}, unidirectional {}.\n",
                      single_conditions().size() * contacts.size(), theirs, ours);
  }
  if (wanted("stiffness")) {
    md += "\n**Stiffness range, no pulse (Kelvin-Voigt, undamped): separations, max |f_n - f_dm| "
          "first 2 s / last 2 s (N), stable**\n\n";
    row({"k_e (N/m)", "realistic fuzzy", "realistic ours", "ideal fuzzy", "ideal ours"});
    row({"---", "---", "---", "---", "---"});
    for (const Variant& contact : stiff) {
      std::vector<std::string> cols{contact.label};
      for (const char* cond : {"realistic", "ideal"}) {
        for (const char* c : {"fuzzy", "unidirectional"}) {
          const Result* r = find("stiffness", c, contact.key, cond, "default");
          cols.push_back(fmt::format("{}, {} / {}, {}", r->separations, num(r->max_dev_early, 3),
                                     num(r->max_dev_late, 3),
                                     stable(*r) ? "stable" : (r->ok ? "not stable" : "failed")));
        }
      }
      row(cols);
    }
    int unstable = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].table == "stiffness" && cells[i].controller == "unidirectional") {
        unstable += !stable(results[i]);
      }
    }
    md += fmt::format(
        "\nStable: the run ends without a fault, with no separation, and the force's envelope over "
        "the last 2 s is no wider than over the first 2 s after t = 0.5 s (or 0.5 N). "
        "Unidirectional is not stable in {} of these {} runs.\n",
        unstable, 2 * stiff.size());
  }
  if (wanted("sensitivity")) {
    md += "\n**What bounds the margin: the realistic conditions with one change: margin (N), "
          "separations with no pulse (fuzzy / unidirectional where both ran)**\n\n";
    std::vector<std::string> head{"change"}, rule{"---"};
    for (const Variant& contact : contacts) {
      head.push_back(contact.key);
      rule.push_back("---");
    }
    row(head);
    row(rule);
    const auto cell_text = [&](const Result* r) {
      return r ? fmt::format("{}, {}", margin_text(*r), r->separations) : std::string("-");
    };
    {
      std::vector<std::string> cols{"none (the defaults)"};
      for (const Variant& contact : contacts) {
        const Result* f = find("contract", "fuzzy", contact.key, "realistic", "default");
        const Result* u = find("contract", "unidirectional", contact.key, "realistic", "default");
        cols.push_back(fmt::format("{} / {}", cell_text(f), cell_text(u)));
      }
      row(cols);
    }
    for (const Sens& s : sens) {
      std::vector<std::string> cols{s.label};
      for (const Variant& contact : contacts) {
        const Result* u = find("sensitivity", "unidirectional", contact.key, "realistic", s.label);
        if (s.both) {
          const Result* f = find("sensitivity", "fuzzy", contact.key, "realistic", s.label);
          std::string text = fmt::format("{} / {}", cell_text(f), cell_text(u));
          // a torque-limit row: how much normal force the joints could add at the pulse
          if (s.label.rfind("torque limits", 0) == 0) {
            text += fmt::format(" (headroom {} N)", num(u->push_headroom, 3));
          }
          cols.push_back(text);
        } else {
          cols.push_back(cell_text(u));
        }
      }
      row(cols);
    }
  }
  {
    std::ofstream f(fs::path(out_dir) / "study.md");
    f << md;
  }
  std::fputs(md.c_str(), stdout);
  return 0;
}
