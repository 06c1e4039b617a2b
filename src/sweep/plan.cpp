// what a sweep runs: conditions, columns and the definition of each run
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/sweep/random.hpp"
#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce {

namespace {

constexpr std::string_view kFailed = "failed";
constexpr std::string_view kWallTime = "wall_time_s";

double metric_value(const Metrics& m, const std::string& key) {
  if (key == kFailed) return m.ok ? 0.0 : 1.0;
  for (const auto& [k, v] : m.numeric()) {
    if (k == key) return v;
  }
  return std::nan("");
}

[[noreturn]] void bad_condition(const std::string& text, std::string_view why) {
  throw std::invalid_argument(fmt::format(
      "expected a condition '<metric> <op> <number>' with op one of > >= < <= == !=, found '{}' "
      "({})",
      schema::shorten(text), why));
}

}  // namespace

bool Condition::holds(const Metrics& m) const {
  const double v = metric_value(m, metric);
  switch (op) {
    case Op::kGt:
      return v > threshold;
    case Op::kGe:
      return v >= threshold;
    case Op::kLt:
      return v < threshold;
    case Op::kLe:
      return v <= threshold;
    case Op::kEq:
      return v == threshold;
    case Op::kNe:
      return v != threshold;
  }
  return false;
}

bool Condition::decided_by_first_separation() const {
  if (metric != "separations") return false;
  return (op == Op::kGt && threshold < 1.0) || (op == Op::kGe && threshold <= 1.0) ||
         (op == Op::kNe && threshold == 0.0);
}

const std::vector<std::string>& sweep_metric_keys() {
  static const std::vector<std::string> kKeys = [] {
    std::vector<std::string> out;
    for (const auto& kv : Metrics{}.numeric()) {
      if (kv.first != kWallTime) out.push_back(kv.first);
    }
    return out;
  }();
  return kKeys;
}

Condition parse_condition(const std::string& text) {
  Condition c;
  c.text = text;
  std::size_t i = 0;
  const auto skip = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  };
  skip();
  const std::size_t begin = i;
  while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) {
    ++i;
  }
  if (i == begin) bad_condition(text, "no metric name first");
  c.metric = text.substr(begin, i - begin);
  std::vector<std::string_view> names;
  for (const std::string& k : sweep_metric_keys()) names.push_back(k);
  names.push_back(kFailed);
  if (std::find(names.begin(), names.end(), c.metric) == names.end()) {
    const std::string_view best = schema::closest_match(c.metric, names);
    const std::string hint = c.metric == kWallTime ? " (wall_time_s is not reproducible)"
                             : best.empty()        ? ""
                                                   : fmt::format(" (did you mean '{}'?)", best);
    throw std::invalid_argument(
        fmt::format("expected a metric of metrics.json ({}) or failed, found '{}'{}",
                    schema::join(std::vector<std::string_view>(names.begin(), names.end() - 1)),
                    schema::shorten(c.metric), hint));
  }
  skip();
  static const std::pair<std::string_view, Condition::Op> kOps[] = {
      {">=", Condition::Op::kGe}, {"<=", Condition::Op::kLe}, {"==", Condition::Op::kEq},
      {"!=", Condition::Op::kNe}, {">", Condition::Op::kGt},  {"<", Condition::Op::kLt}};
  bool found = false;
  for (const auto& [word, op] : kOps) {
    if (text.compare(i, word.size(), word) == 0) {
      c.op = op;
      i += word.size();
      found = true;
      break;
    }
  }
  if (!found) bad_condition(text, "no operator after the metric");
  skip();
  std::size_t end = text.size();
  while (end > i && (text[end - 1] == ' ' || text[end - 1] == '\t')) --end;
  const char* first = text.data() + i;
  const char* last = text.data() + end;
  if (first < last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, c.threshold);
  if (first == last || ec != std::errc() || ptr != last || !std::isfinite(c.threshold)) {
    bad_condition(text, "no finite number after the operator");
  }
  return c;
}

std::string format_number(double v) { return fmt::format("{}", v); }

std::size_t SweepSpec::bisect_axis() const {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (axes[i].kind == AxisKind::kBisect) return i;
  }
  return axes.size();
}

std::size_t SweepSpec::grid_points() const {
  std::size_t n = 1;
  for (const SweepAxis& a : axes) {
    if (a.kind != AxisKind::kBisect) n *= a.values.size();
  }
  return n;
}

std::size_t SweepSpec::run_count() const { return grid_points() * random.count; }

std::vector<std::string> SweepSpec::columns() const {
  std::vector<std::string> out{"run", "seed"};
  for (const SweepAxis& a : axes) out.push_back(a.key);
  for (const SweepDraw& d : random.draws) out.push_back(d.key);
  const std::size_t b = bisect_axis();
  if (b < axes.size()) {
    out.push_back(axes[b].key + ".low");
    out.push_back(axes[b].key + ".runs");
  }
  for (const std::string& k : sweep_metric_keys()) out.push_back(k);
  out.push_back("status");
  return out;
}

RunDefinition run_definition(const SweepSpec& spec, std::size_t index) {
  RunDefinition def;
  def.index = index;
  const std::size_t sample = index % spec.random.count;
  std::size_t grid = index / spec.random.count;
  def.seed = sample_seed(spec.random.seed, sample);
  def.overrides = spec.set;
  // mixed radix, last axis fastest
  std::vector<std::size_t> pick(spec.axes.size(), 0);
  for (std::size_t k = spec.axes.size(); k-- > 0;) {
    const SweepAxis& a = spec.axes[k];
    if (a.kind == AxisKind::kBisect) continue;
    pick[k] = grid % a.values.size();
    grid /= a.values.size();
  }
  for (std::size_t k = 0; k < spec.axes.size(); ++k) {
    const SweepAxis& a = spec.axes[k];
    if (a.kind == AxisKind::kBisect) continue;
    const std::size_t v = pick[k];
    def.overrides.push_back({a.key, a.values[v]});
    def.overrides.insert(def.overrides.end(), a.with[v].begin(), a.with[v].end());
    if (a.base[v] != 0) def.base = a.base[v];
    def.labels.push_back(a.labels[v]);
    def.columns.push_back(a.key);
  }
  SplitMix64 rng(def.seed);
  for (const SweepDraw& d : spec.random.draws) {
    double x = 0.0;
    switch (d.kind) {
      case DrawKind::kUniform:
        x = draw_uniform(rng, d.a, d.b);
        break;
      case DrawKind::kNormal:
        x = draw_normal(rng, d.a, d.b);
        break;
      case DrawKind::kLogUniform:
        x = draw_log_uniform(rng, d.a, d.b);
        break;
    }
    def.overrides.push_back({d.key, format_number(x)});
    def.labels.push_back(format_number(x));
    def.columns.push_back(d.key);
  }
  return def;
}

}  // namespace fuzzyforce
