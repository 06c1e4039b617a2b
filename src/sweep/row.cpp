// one row of results.csv: a run, or a bisection of one key to the turn of a condition
#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "fuzzyforce/core/bisect.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/runner.hpp"

namespace fuzzyforce {

namespace {

// what a row reports beyond its grid values
struct Outcome {
  std::optional<Metrics> metrics;
  std::string status;
  std::string message;
  // bisect: found value, largest value without the turn, runs
  std::optional<double> value, below;
  std::optional<std::uint64_t> runs;
};

Metrics run_one(const SweepBase& base, const std::vector<Override>& overrides,
                const std::string& dir, bool stop_on_separation) {
  const Scenario sc = load_scenario_from_string(base.text, base.path, overrides);
  RunOptions ro;
  ro.stop_on_separation = stop_on_separation;
  if (!dir.empty()) {
    std::filesystem::create_directories(dir);
    ro.out_dir = dir;
  }
  return run_scenario(sc, ro);
}

// smallest value in [low, high] at which `until` holds, to an absolute tolerance: it is known
// false at `below` and true at `value`, and value - below <= tolerance
std::optional<Outcome> bisect_row(const SweepBase& base, const RunDefinition& def,
                                  const SweepAxis& axis, const std::string& dir,
                                  const std::atomic<bool>* stop) {
  const BisectSpec& b = axis.bisect;
  const bool early = b.until.decided_by_first_separation();
  Outcome out;
  int runs = 0;
  bool failed = false;
  std::string failure;
  const auto trial = [&](double x) {
    std::vector<Override> o = def.overrides;
    o.push_back({axis.key, format_number(x)});
    ++runs;
    Metrics m = run_one(base, o, {}, early);
    if (!m.ok && !failed) {
      failed = true;
      failure = fmt::format("{} = {}: {}", axis.key, format_number(x), m.failure);
    }
    return m;
  };
  const auto stopped = [&] { return stop != nullptr && stop->load(); };
  double lo = b.low, hi = b.high;
  Metrics at_hi = trial(hi);
  double shown = hi;
  if (!b.until.holds(at_hi)) {
    out.status = "not_bracketed";
    out.below = hi;
  } else {
    if (stopped()) return std::nullopt;
    Metrics at_lo = trial(lo);
    if (b.until.holds(at_lo)) {
      out.status = "true_at_low";
      at_hi = at_lo;
      shown = hi = lo;
    } else {
      const auto holds = [&](double x) {
        Metrics m = trial(x);
        const bool turned = b.until.holds(m);
        if (turned) at_hi = std::move(m);  // the row reports the metrics at the answer
        return turned;
      };
      const BisectResult r = bisect(holds, lo, hi, {.abs_tol = b.tolerance}, stopped);
      if (r.stop == BisectStop::kCancelled) return std::nullopt;
      lo = r.lo;
      hi = r.hi;
      out.status = "ok";
      out.below = lo;
      shown = hi;
    }
    out.value = hi;
  }
  if (failed) {
    out.status = "failed";
    out.message = failure;
  }
  out.runs = static_cast<std::uint64_t>(runs);
  out.metrics = std::move(at_hi);
  if (!dir.empty()) {
    std::vector<Override> o = def.overrides;
    o.push_back({axis.key, format_number(shown)});
    run_one(base, o, dir, false);
  }
  return out;
}

}  // namespace

std::optional<SweepRow> sweep_row(const SweepSpec& spec, std::size_t index,
                                  const std::string& timeseries_dir,
                                  const std::atomic<bool>* stop) {
  const RunDefinition def = run_definition(spec, index);
  const SweepBase& base = spec.bases[def.base];
  const std::size_t b = spec.bisect_axis();
  Outcome out;
  try {
    if (b < spec.axes.size()) {
      std::optional<Outcome> r = bisect_row(base, def, spec.axes[b], timeseries_dir, stop);
      if (!r) return std::nullopt;
      out = std::move(*r);
    } else {
      out.metrics = run_one(base, def.overrides, timeseries_dir, false);
      out.status = out.metrics->status;
      out.message = out.metrics->failure;
    }
  } catch (const ScenarioError& e) {
    out = Outcome{};
    out.status = "invalid";
    out.message = e.what();
  }

  // a value the row lacks is an empty cell
  const auto cell = [](const auto& v) { return v ? SweepCell{*v} : SweepCell{}; };
  SweepRow row;
  std::vector<SweepCell>& cells = row.cells;
  cells = {std::uint64_t{index}, std::uint64_t{def.seed}};
  std::size_t label = 0;
  for (std::size_t k = 0; k < spec.axes.size(); ++k) {
    cells.push_back(k == b ? cell(out.value) : SweepCell{def.labels[label++]});
  }
  while (label < def.labels.size()) cells.emplace_back(def.labels[label++]);
  if (b < spec.axes.size()) {
    cells.push_back(cell(out.below));
    cells.push_back(cell(out.runs));
  }
  if (out.metrics) {
    const auto values = out.metrics->numeric();
    for (const std::string& key : sweep_metric_keys()) {
      for (const auto& [k, v] : values) {
        if (k == key) cells.emplace_back(v);
      }
    }
  } else {
    cells.resize(cells.size() + sweep_metric_keys().size());
  }
  cells.emplace_back(out.status);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) row.line += ',';
    row.line += sweep_detail::csv_field(cell_text(cells[i]));
  }
  row.line += '\n';
  row.status = std::move(out.status);
  row.message = std::move(out.message);
  return row;
}

}  // namespace fuzzyforce
