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
#include "fuzzyforce/schema/tree.hpp"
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

std::vector<std::string> arena_controller_types() {
  std::vector<std::string> out;
  for (const ControllerKind& k : controller_kinds()) {
    if (!k.tunables.empty()) out.push_back(k.name);
  }
  return out;
}

std::vector<TuneParameter> tune_parameters(const std::string& type) {
  const ControllerKind* kind = find_controller_kind(type);
  if (kind != nullptr && !kind->tunables.empty()) return kind->tunables;
  std::string known;
  for (const auto& t : arena_controller_types()) known += (known.empty() ? "" : ", ") + t;
  throw std::invalid_argument(fmt::format(
      "--controller: expected a controller type the arena tunes ({}), found '{}'{}", known, type,
      kind != nullptr && !kind->not_tuned_because.empty() ? " (" + kind->not_tuned_because + ")"
                                                          : std::string()));
}

std::string default_controller(const std::string& type) {
  tune_parameters(type);  // the check
  const ControllerKind* kind = find_controller_kind(type);
  return kind->tune_start.empty() ? fmt::format("{{type: {}}}", type) : kind->tune_start;
}

namespace {

// the controller block as a tree: the defaults, then every tuned key
schema::TreeNode controller_tree(const std::string& type, const std::vector<double>& values) {
  const std::vector<TuneParameter> params = tune_parameters(type);
  if (values.size() != params.size()) {
    throw std::invalid_argument(fmt::format("tune: {} expects {} gains, found {}", type,
                                            params.size(), values.size()));
  }
  schema::TreeNode root;
  root.kind = schema::TreeNode::Kind::kMap;
  schema::apply_override(root, {"controller", default_controller(type)}, "tune");
  for (std::size_t k = 0; k < params.size(); ++k) {
    for (std::size_t j = 0; j < params[k].keys.size(); ++j) {
      schema::apply_override(
          root,
          {"controller." + params[k].keys[j],
           format_number(params[k].factors[j] * values[k])},
          "tune");
    }
  }
  return *root.find("controller");
}

void block_yaml(const schema::TreeNode& node, int indent, std::string& out) {
  for (const auto& e : node.entries) {
    out += fmt::format("{:{}}{}:", "", indent, e.key);
    if (e.value.kind == schema::TreeNode::Kind::kMap) {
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
  const std::string text = schema::read_scenario_file(opt.scenario);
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

  schema::TreeNode root;
  root.kind = schema::TreeNode::Kind::kMap;
  schema::apply_override(root, {"controller", r.controller}, "tune");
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
  const schema::TreeNode root = schema::parse_document(schema::read_scenario_file(path), path);
  const schema::TreeNode* c = root.find("controller");
  if (c == nullptr || c->kind != schema::TreeNode::Kind::kMap) {
    throw ScenarioError(fmt::format(
        "{}: controller: expected a tuned fragment with a controller map, found none", path));
  }
  return sweep_detail::to_flow(*c);
}

}  // namespace fuzzyforce::arena
