// the arena's tuner: one bounded search (seeded random stage, then a compass search) for every
// controller type, candidates evaluated on the sweep engine's workers
#include "fuzzyforce/arena/tune.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/scenario/detail/tree.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/random.hpp"
#include "fuzzyforce/sweep/runner.hpp"

namespace fuzzyforce::arena {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a gain in search coordinates (log v or v) and back
double to_u(const TuneParameter& p, double v) { return p.log ? std::log(v) : v; }
double from_u(const TuneParameter& p, double u) {
  const double v = p.log ? std::exp(u) : u;
  return std::clamp(v, p.lo, p.hi);  // exp(log(x)) may round past a bound
}
double u_lo(const TuneParameter& p) { return to_u(p, p.lo); }
double u_hi(const TuneParameter& p) { return to_u(p, p.hi); }

void check_box(const std::vector<TuneParameter>& params) {
  if (params.empty()) throw std::invalid_argument("tune: no parameter to search");
  for (const auto& p : params) {
    if (!(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi) || (p.log && p.lo <= 0.0) ||
        !(p.start >= p.lo && p.start <= p.hi) || p.keys.size() != p.factors.size()) {
      throw std::invalid_argument(fmt::format(
          "tune: parameter {}: expected lo < hi (lo > 0 on a log scale), start in [lo, hi] and "
          "a factor per key, found [{}, {}], start {}",
          p.name, p.lo, p.hi, p.start));
    }
  }
}

// evaluates a batch of points on the sweep engine's workers; costs in batch order
std::vector<double> evaluate(const std::vector<std::vector<double>>& batch,
                             const std::function<double(const std::vector<double>&)>& cost,
                             const MinimiseOptions& opt) {
  std::vector<double> out(batch.size(), kInf);
  RowJob job;
  job.info.sweep = "tune";
  job.info.runs = batch.size();
  job.row = [&](std::size_t i, const std::atomic<bool>*) -> std::optional<SweepRow> {
    const double c = cost(batch[i]);
    out[i] = std::isfinite(c) ? c : kInf;  // each index is written by one worker only
    SweepRow row;
    row.line = fmt::format("{},{}\n", i, format_number(out[i]));
    row.status = "ok";
    return row;
  };
  SweepOptions so;
  so.jobs = opt.jobs;
  so.progress = opt.progress ? ProgressStyle::kAuto : ProgressStyle::kNone;
  so.plot = false;
  run_rows(job, so);
  return out;
}

}  // namespace

MinimiseResult minimise(const std::vector<TuneParameter>& params,
                        const std::function<double(const std::vector<double>&)>& cost,
                        const MinimiseOptions& opt) {
  check_box(params);
  if (opt.budget == 0) throw std::invalid_argument("tune: --budget: expected >= 1, found 0");
  const std::size_t d = params.size();
  MinimiseResult r;
  r.cost = kInf;
  const auto take = [&](const std::vector<std::vector<double>>& batch) {
    const std::vector<double> c = evaluate(batch, cost, opt);
    std::size_t best = batch.size();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      r.points.push_back(batch[i]);
      r.costs.push_back(c[i]);
      if (c[i] < r.cost) {  // strict: a tie keeps the earlier point
        r.cost = c[i];
        r.best = batch[i];
        best = i;
      }
    }
    r.evaluations += batch.size();
    return best < batch.size();
  };

  // random stage: the start point, then uniform draws in the (log) box
  const std::size_t n_random = std::max<std::size_t>(1, opt.budget / 2);
  std::vector<std::vector<double>> batch;
  std::vector<double> start(d);
  for (std::size_t k = 0; k < d; ++k) start[k] = params[k].start;
  batch.push_back(start);
  SplitMix64 rng(sample_seed(opt.seed, 0));
  for (std::size_t i = 1; i < n_random; ++i) {
    std::vector<double> x(d);
    for (std::size_t k = 0; k < d; ++k) {
      x[k] = from_u(params[k], draw_uniform(rng, u_lo(params[k]), u_hi(params[k])));
    }
    batch.push_back(std::move(x));
  }
  take(batch);
  if (r.best.empty()) r.best = start;  // every cost infinite: report the defaults

  // compass search in (log) coordinates
  std::vector<double> step(d);
  for (std::size_t k = 0; k < d; ++k) step[k] = 0.25 * (u_hi(params[k]) - u_lo(params[k]));
  while (r.evaluations < opt.budget) {
    bool small = true;
    for (std::size_t k = 0; k < d; ++k) {
      small = small && step[k] < 1e-3 * (u_hi(params[k]) - u_lo(params[k]));
    }
    if (small) break;
    batch.clear();
    for (std::size_t k = 0; k < d && r.evaluations + batch.size() < opt.budget; ++k) {
      for (double sign : {-1.0, 1.0}) {
        if (r.evaluations + batch.size() >= opt.budget) break;
        std::vector<double> x = r.best;
        const double u = std::clamp(to_u(params[k], x[k]) + sign * step[k], u_lo(params[k]),
                                    u_hi(params[k]));
        x[k] = from_u(params[k], u);
        if (x[k] == r.best[k]) continue;  // at a bound already
        batch.push_back(std::move(x));
      }
    }
    if (batch.empty() || !take(batch)) {
      for (double& s : step) s *= 0.5;
    }
  }
  return r;
}

double tuning_cost(const Metrics& m) noexcept {
  if (!m.ok || !std::isfinite(m.rms_force_error_N)) return 1000.0 + 5.0 * m.separations;
  return m.rms_force_error_N + 5.0 * static_cast<double>(m.separations) +
         50.0 * m.contact_lost_s + 20.0 * m.over_max_s;
}

const std::vector<std::string>& arena_controller_types() {
  static const std::vector<std::string> types{
      "impedance", "fuzzy_unidirectional", "fuzzy_rule_set_1", "force_pi",
      "impedance_force_tracking", "admittance", "hybrid", "parallel", "unidirectional"};
  return types;
}

namespace {

// a gain whose box is [start / 4, 4 start] on a log scale
TuneParameter around(const std::string& key, double start) {
  return {key, {key}, {1.0}, start / 4.0, start * 4.0, start, true};
}
TuneParameter linear(const std::string& key, double lo, double hi, double start) {
  return {key, {key}, {1.0}, lo, hi, start, false};
}
// the fuzzy rule sets' three d_m levels scaled together (keeps d_s < d_med < d_b)
TuneParameter fuzzy_scale() {
  return {"fuzzy.d_scale",
          {"fuzzy.d_small", "fuzzy.d_medium", "fuzzy.d_big"},
          {5.0, 15.0, 25.0},
          0.25,
          4.0,
          1.0,
          true};
}

}  // namespace

std::vector<TuneParameter> tune_parameters(const std::string& type) {
  // the defaults: the paper's m_m = 1.2, d_m = 15, k_m = 60, Rule Set 2's d levels 5/15/25 and
  // lambda = 5, and every other type's documented defaults (docs/controllers.md)
  if (type == "impedance") {
    return {around("inertia", 1.2), around("damping", 15.0), around("stiffness", 60.0)};
  }
  if (type == "fuzzy_unidirectional" || type == "fuzzy_rule_set_1") {
    return {around("inertia", 1.2), fuzzy_scale(), around("fuzzy.lambda", 5.0)};
  }
  if (type == "force_pi") {
    return {linear("force_gains.kp", 0.0, 1.0, 0.0), around("force_gains.ki", 10.0),
            around("force_gains.damping", 100.0)};
  }
  if (type == "impedance_force_tracking") {
    return {around("inertia", 1.2), around("damping", 15.0), around("stiffness", 60.0),
            around("adaptation.rate", 0.03)};
  }
  if (type == "admittance") {
    return {around("admittance.normal.mass", 1.0), around("admittance.normal.damping", 300.0),
            around("inner_loop.bandwidth", 20.0)};
  }
  if (type == "hybrid") {
    return {linear("force_gains.kp", 0.0, 1.0, 0.0), around("force_gains.ki", 20.0),
            around("force_gains.damping", 100.0)};
  }
  if (type == "parallel") {
    return {around("force_gains.kp", 0.001), around("force_gains.ki", 0.01),
            around("position.damping", 40.0)};
  }
  if (type == "unidirectional") {
    return {linear("force_gain", 0.0, 0.9, 0.0), around("integral_rate", 20.0),
            around("normal_damping", 1200.0), linear("floor_gain", 0.0, 8.0, 2.0)};
  }
  std::string known;
  for (const auto& t : arena_controller_types()) known += (known.empty() ? "" : ", ") + t;
  throw std::invalid_argument(fmt::format(
      "--controller: expected a controller type the arena tunes ({}), found '{}'{}", known, type,
      type == "fuzzy_rule_base" ? " (its rules are the scenario's own: nothing fixed to tune)"
                                : ""));
}

std::string default_controller(const std::string& type) {
  tune_parameters(type);  // the check
  if (type == "impedance" || type == "impedance_force_tracking") {
    return fmt::format("{{type: {}, inertia: 1.2, damping: 15, stiffness: 60}}", type);
  }
  if (type == "fuzzy_unidirectional" || type == "fuzzy_rule_set_1") {
    return fmt::format(
        "{{type: {}, inertia: 1.2, fuzzy: {{d_small: 5, d_medium: 15, d_big: 25, lambda: 5, "
        "k_p: 1, k_n: 1}}}}",
        type);
  }
  return fmt::format("{{type: {}}}", type);
}

namespace {

// the controller block as a tree: the defaults, then every tuned key
detail::TreeNode controller_tree(const std::string& type, const std::vector<double>& values) {
  const std::vector<TuneParameter> params = tune_parameters(type);
  if (values.size() != params.size()) {
    throw std::invalid_argument(fmt::format("tune: {} expects {} gains, found {}", type,
                                            params.size(), values.size()));
  }
  detail::TreeNode root;
  root.kind = detail::TreeNode::Kind::kMap;
  detail::apply_override(root, {"controller", default_controller(type)}, "tune");
  for (std::size_t k = 0; k < params.size(); ++k) {
    for (std::size_t j = 0; j < params[k].keys.size(); ++j) {
      detail::apply_override(
          root,
          {"controller." + params[k].keys[j],
           format_number(params[k].factors[j] * values[k])},
          "tune");
    }
  }
  return *root.find("controller");
}

void block_yaml(const detail::TreeNode& node, int indent, std::string& out) {
  for (const auto& e : node.entries) {
    out += fmt::format("{:{}}{}:", "", indent, e.key);
    if (e.value.kind == detail::TreeNode::Kind::kMap) {
      out += "\n";
      block_yaml(e.value, indent + 2, out);
    } else {
      out += " " + sweep_detail::to_flow(e.value) + "\n";
    }
  }
}

}  // namespace

std::string controller_at(const std::string& type, const std::vector<double>& values) {
  return sweep_detail::to_flow(controller_tree(type, values));
}

std::vector<std::vector<Override>> tuning_runs(const Scenario& sc) {
  const bool planar = sc.robot.type == "planar_2link";
  std::vector<Override> common{{"contact", "{model: kelvin_voigt, stiffness: 3.0e4, damping: 0}"},
                               {"simulation.duration", "4.0"},
                               {"disturbances[0].magnitude", "4.0"}};
  std::vector<Override> realistic = common;
  for (const Override& o : std::vector<Override>{
           {"simulation.control_period", "1.0e-3"},
           {"sensor.force_delay", "1.0e-3"},
           {"sensor.force_noise", "0.5"},
           {"sensor.force_cutoff", "100"}}) {
    realistic.push_back(o);
  }
  if (planar) {
    realistic.push_back({"actuators.torque_limits", "[20, 20]"});
    realistic.push_back({"plant", "{masses: [0.11, 0.11], inertias: [0.33, 0.33]}"});
  }
  return {common, realistic};
}

TuneResult tune(const TuneOptions& opt) {
  TuneResult r;
  r.type = opt.type;
  r.params = tune_parameters(opt.type);
  const std::string text = detail::read_scenario_file(opt.scenario);
  const Scenario base = load_scenario_from_string(text, opt.scenario, opt.sets);
  if (base.disturbances.empty()) {
    throw ScenarioError(fmt::format("{}: disturbances: the tuning runs need the scenario's pulse "
                                    "(disturbances[0]), found none",
                                    opt.scenario));
  }
  const std::vector<std::vector<Override>> runs = tuning_runs(base);
  const auto overrides = [&](const std::vector<double>& x, std::size_t run) {
    std::vector<Override> o = opt.sets;
    o.insert(o.end(), runs[run].begin(), runs[run].end());
    o.push_back({"controller", controller_at(opt.type, x)});
    return o;
  };
  // every candidate is checked once by the loader before the search (a box the loader rejects
  // is a bug of the box, not a bad candidate)
  {
    std::vector<double> x;
    for (const auto& p : r.params) x.push_back(p.start);
    load_scenario_from_string(text, opt.scenario, overrides(x, 0));
  }
  const auto cost = [&](const std::vector<double>& x) {
    double c = 0.0;
    for (std::size_t run = 0; run < runs.size(); ++run) {
      try {
        c += tuning_cost(run_scenario(load_scenario_from_string(text, opt.scenario,
                                                                overrides(x, run))));
      } catch (const ScenarioError&) {
        return kInf;  // a combination the loader rejects
      }
    }
    return c;
  };
  r.search = minimise(r.params, cost, opt.search);
  r.default_cost = r.search.costs.empty() ? kInf : r.search.costs.front();
  r.controller = controller_at(opt.type, r.search.best);

  detail::TreeNode root;
  root.kind = detail::TreeNode::Kind::kMap;
  detail::apply_override(root, {"controller", r.controller}, "tune");
  std::string frag = fmt::format(
      "# Tuned by `fuzzyforce tune {} --controller {} --budget {}` (seed {}): {} evaluations,\n"
      "# cost {} (the defaults: {}); the cost and the tuning runs: docs/arena/README.md.\n",
      opt.scenario, opt.type, opt.search.budget, opt.search.seed, r.search.evaluations,
      format_number(r.search.cost), format_number(r.default_cost));
  for (std::size_t k = 0; k < r.params.size(); ++k) {
    const auto& p = r.params[k];
    frag += fmt::format("#   {} = {} (searched {} in [{}, {}], default {})\n", p.name,
                        format_number(r.search.best[k]), p.log ? "log-uniformly" : "linearly",
                        format_number(p.lo), format_number(p.hi), format_number(p.start));
  }
  frag += fmt::format("# Use: fuzzyforce run SCENARIO --set 'controller={}'\n", r.controller);
  block_yaml(root, 0, frag);
  r.fragment = std::move(frag);
  return r;
}

std::string read_fragment_controller(const std::string& path) {
  const detail::TreeNode root = detail::parse_document(detail::read_scenario_file(path), path);
  const detail::TreeNode* c = root.find("controller");
  if (c == nullptr || c->kind != detail::TreeNode::Kind::kMap) {
    throw ScenarioError(fmt::format(
        "{}: controller: expected a tuned fragment with a controller map, found none", path));
  }
  return sweep_detail::to_flow(*c);
}

}  // namespace fuzzyforce::arena
