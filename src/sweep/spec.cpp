// the sweep file: read, validated like a scenario, every value checked by the scenario loader
#include "fuzzyforce/sweep/spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/schema/tree.hpp"
#include "fuzzyforce/sweep/detail.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;
using schema::Field;
using schema::Reader;
using schema::TreeNode;

constexpr std::size_t kMaxCount = 1000000;         // values of one range
constexpr double kMaxRuns = 1.0e9;                 // rows of one sweep
constexpr std::size_t kCheckEveryValue = 1000;     // above this, a range is checked at its ends
constexpr std::size_t kCheckCombinations = 20000;  // above this, combinations are checked at run

// the loader words its file-level messages for scenarios; a key path with [i] in a {...} map
// is a YAML syntax error that deserves a hint
std::string reword(std::string message, std::string_view text = {}) {
  const auto replace = [&](std::string_view from, std::string_view to) {
    const std::size_t at = message.find(from);
    if (at != std::string::npos) message.replace(at, from.size(), to);
  };
  replace("scenario keys (name, robot, surface, ...)",
          "sweep keys (base, set, axes, random, plot)");
  replace("a scenario file", "a sweep file");
  if (message.find("expected valid YAML") != std::string::npos) {
    for (std::size_t i = 1; i + 1 < text.size(); ++i) {
      const char c = text[i - 1];
      if (text[i] == '[' && std::isdigit(static_cast<unsigned char>(text[i + 1])) &&
          (std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
        message +=
            " (inside [...] or {...}, quote key paths with list items: "
            "key: \"disturbances[0].magnitude\")";
        break;
      }
    }
  }
  return message;
}

// a whole integer in [lo, hi]
std::uint64_t integer(const Reader& r, const Field& f, double lo, double hi,
                      std::string_view what) {
  const std::string expect =
      fmt::format("an integer in [{}, {}] ({})", format_number(lo), format_number(hi), what);
  if (f.node == nullptr) r.expected(f, expect);
  const std::optional<double> v = schema::parse_number(*f.node);
  if (!v || !std::isfinite(*v) || *v != std::floor(*v) || *v < lo || *v > hi) r.expected(f, expect);
  return static_cast<std::uint64_t>(*v);
}

// a seed: a plain decimal integer of up to 64 bits, read exactly (not through a double)
std::uint64_t read_seed(const Reader& r, const Field& f) {
  constexpr std::string_view kWhat = "an integer in [0, 2^64) (the sweep seed)";
  if (f.node == nullptr || f.node->kind != TreeNode::Kind::kScalar || !f.node->plain) {
    r.expected(f, kWhat);
  }
  const std::string& s = f.node->text;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) r.expected(f, kWhat);
  return v;
}

std::string key_path(const Reader& r, const Field& f) {
  const std::string key = r.text(f, "a scenario key path like contact.stiffness");
  try {
    parse_override(key + "=0");
  } catch (const ScenarioError&) {
    r.expected(f,
               "a key path like contact.stiffness or disturbances[0].magnitude (keys joined with "
               "'.', list items as [i])",
               fmt::format("'{}'", schema::shorten(key)));
  }
  return key;
}

class SweepReader {
 public:
  SweepReader(const std::string& source, const TreeNode& root)
      : r_(source), root_{&root, "", root.where} {
    spec_.source = source;
    const std::string parent = fs::path(source).parent_path().string();
    dir_ = parent.empty() ? std::string(".") : parent;
  }

  SweepSpec read() {
    r_.check_keys(root_, {"base", "set", "axes", "random", "plot"});
    read_base();
    read_set();
    const Field axes = r_.child(root_, "axes");
    if (axes.node) {
      for (const Field& item : r_.items(axes,
                                        "a list of axes (maps with key and values, range, "
                                        "log_range or bisect)")) {
        read_axis(item);
      }
    }
    const Field random = r_.child(root_, "random");
    if (random.node) read_random(random);
    if (spec_.axes.empty() && !spec_.random.given) {
      r_.expected(axes, "axes or random (something to sweep)", "neither");
    }
    double runs = static_cast<double>(spec_.random.count);
    for (const SweepAxis& a : spec_.axes) {
      if (a.kind != AxisKind::kBisect) runs *= static_cast<double>(a.values.size());
    }
    if (runs > kMaxRuns) {
      r_.expected(axes.node ? axes : random, fmt::format("at most {} runs", kMaxRuns),
                  fmt::format("{} runs", runs));
    }
    check_values();
    check_combinations(axes.node ? axes : random);
    spec_.plot = read_plot(r_.child(root_, "plot"));
    spec_.fingerprint = sweep_detail::fingerprint(spec_);
    return std::move(spec_);
  }

 private:
  std::string resolve(const std::string& relative) const {
    const fs::path p(relative);
    return p.is_absolute() ? relative : (fs::path(dir_) / p).lexically_normal().string();
  }

  std::size_t add_base(const Field& f) {
    const std::string given = r_.text(f, "a scenario file path (relative to the sweep file)");
    const std::string path = resolve(given);
    for (std::size_t i = 0; i < spec_.bases.size(); ++i) {
      if (spec_.bases[i].path == path) return i;
    }
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      r_.expected(f, "a scenario file (relative to the sweep file)",
                  fmt::format("'{}' ({})", schema::shorten(given),
                              fs::exists(path, ec) ? "not a file" : "no such file"));
    }
    std::string text;
    try {
      text = schema::read_scenario_file(path);
    } catch (const ScenarioError& e) {
      r_.fail(f, fmt::format("expected a readable scenario file, found {}", e.what()));
    }
    spec_.bases.push_back({path, std::move(text)});
    return spec_.bases.size() - 1;
  }

  void read_base() {
    add_base(r_.child(root_, "base"));
    // the base must load as it is: its own errors name its own lines
    load_scenario_from_string(spec_.bases[0].text, spec_.bases[0].path);
  }

  // an override and where it was written, to point a rejection at its line
  struct Entry {
    Field field;
    Override value;
    Field key;  // where the key path is written (node nullptr: at `field`)
  };

  // a map of key path -> value, in file order; with allow_base, `base: FILE` switches the base
  std::vector<Entry> read_overrides(const Field& map, bool allow_base, std::size_t& base) {
    r_.require_map(map, "a map of scenario key paths to values (e.g. simulation.duration: 4)");
    std::vector<Entry> out;
    for (const auto& e : map.node->entries) {
      const Field item{&e.value, map.path + "." + e.key, e.where};
      if (allow_base && e.key == "base") {
        base = add_base(item);
        continue;
      }
      TreeNode key_node;
      key_node.kind = TreeNode::Kind::kScalar;
      key_node.text = e.key;
      key_path(r_, {&key_node, item.path, e.where});
      out.push_back({item, {e.key, sweep_detail::to_flow(e.value)}, {}});
    }
    return out;
  }

  static std::vector<Override> values_of(const std::vector<Entry>& entries) {
    std::vector<Override> out;
    for (const Entry& e : entries) out.push_back(e.value);
    return out;
  }

  void read_set() {
    const Field set = r_.child(root_, "set");
    if (!set.node) return;
    std::size_t base = 0;
    set_entries_ = read_overrides(set, false, base);
    spec_.set = values_of(set_entries_);
  }

  // loads base + overrides; a rejection becomes one line at the entry whose key the message
  // names (the value being checked first), else at that value
  void check(std::size_t base, const std::vector<Entry>& blame, const Entry& own) const {
    try {
      load_scenario_from_string(spec_.bases[base].text, spec_.bases[base].path, values_of(blame));
    } catch (const ScenarioError& e) {
      const ErrorParts m = sweep_detail::rejection_parts(e, spec_.bases[base].path);
      const auto names = [&](const Entry& b) {
        const std::string& k = b.value.path;
        return m.path == k || (m.path.size() > k.size() && m.path.compare(0, k.size(), k) == 0 &&
                               (m.path[k.size()] == '.' || m.path[k.size()] == '['));
      };
      const Entry* at = nullptr;
      for (const Entry& b : blame) {
        if (names(b)) at = &b;
      }
      if (names(own) || at == nullptr) at = &own;
      // an unknown key is the key path's fault, not the value's
      const bool key_fault = m.path == at->value.path && m.kind != ErrorKind::kValue;
      std::string message = sweep_detail::reword_rejection(m, spec_.bases[base].path, at->value);
      if (m.kind == ErrorKind::kOtherVariantKey) {
        message += "; give the values their own keys or base with with: (docs/sweeps.md)";
      }
      r_.fail(key_fault && at->key.node ? at->key : at->field, message);
    }
  }

  // one value an axis or draw can take, with its `with` overrides; the first of each axis or
  // draw stands for it while the values of the others are checked
  struct Candidate {
    std::vector<Entry> entries;
    std::size_t base = 0;
  };

  void add_candidate(const Field& at, const Field& key, const std::string& path,
                     const std::string& value, std::vector<Entry> with = {}, std::size_t base = 0) {
    Candidate c;
    c.entries.push_back({at, {path, value}, key});
    c.entries.insert(c.entries.end(), with.begin(), with.end());
    c.base = base;
    candidates_.back().push_back(std::move(c));
  }

  // every value, on top of set: and one value of every other axis and draw
  void check_values() const {
    for (std::size_t d = 0; d < candidates_.size(); ++d) {
      for (const Candidate& c : candidates_[d]) {
        std::vector<Entry> blame = set_entries_;
        std::size_t base = 0;
        for (std::size_t e = 0; e < candidates_.size(); ++e) {
          const Candidate& pick = e == d ? c : candidates_[e].front();
          blame.insert(blame.end(), pick.entries.begin(), pick.entries.end());
          if (pick.base != 0) base = pick.base;
        }
        check(base, blame, c.entries.front());
      }
    }
  }

  void check_unique(const Field& at, const std::string& key) {
    for (const auto& [seen, path] : keys_) {
      if (seen == key) {
        r_.expected(at, "each key once among the axes and draws",
                    fmt::format("'{}' again (first at {})", key, path));
      }
    }
    for (const Override& o : spec_.set) {
      if (o.path == key) {
        r_.expected(at, "a key that set: does not fix", fmt::format("'{}' (also in set)", key));
      }
    }
    keys_.emplace_back(key, at.path);
  }

  void read_axis(const Field& f) {
    r_.require_map(f, "a map with key and one of values, range, log_range, bisect");
    r_.check_keys(f, {"key", "values", "range", "log_range", "bisect", "with"});
    with_entries_.clear();
    SweepAxis axis;
    axis.line = f.where.line;
    const Field key = r_.child(f, "key");
    axis.key = key_path(r_, key);
    check_unique(key, axis.key);
    static const char* const kKinds[] = {"values", "range", "log_range", "bisect"};
    int chosen = -1;
    for (int k = 0; k < 4; ++k) {
      const Field kind = r_.child(f, kKinds[k]);
      if (kind.node == nullptr) continue;
      if (chosen >= 0) {
        r_.expected(kind, fmt::format("one of values, range, log_range, bisect per axis"),
                    fmt::format("{} and {}", kKinds[chosen], kKinds[k]));
      }
      chosen = k;
    }
    if (chosen < 0) {
      r_.expected(r_.child(f, "values"),
                  "one of values, range, log_range, bisect (the axis's "
                  "values)");
    }
    axis.kind = static_cast<AxisKind>(chosen);
    const Field body = r_.child(f, kKinds[chosen]);
    switch (axis.kind) {
      case AxisKind::kValues:
        read_values(body, axis);
        break;
      case AxisKind::kRange:
      case AxisKind::kLogRange:
        read_range(body, axis);
        break;
      case AxisKind::kBisect:
        read_bisect(body, axis);
        break;
    }
    const Field with = r_.child(f, "with");
    if (with.node && axis.kind != AxisKind::kValues) {
      r_.expected(with, "with only on an axis of values",
                  fmt::format("with on a {}", kKinds[chosen]));
    }
    if (with.node) read_with(with, axis);
    candidates_.emplace_back();
    const std::vector<Field> items =
        axis.kind == AxisKind::kValues ? r_.items(body, "a list") : std::vector<Field>{};
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      const std::vector<Entry> with_i =
          i < with_entries_.size() ? with_entries_[i] : std::vector<Entry>{};
      if (axis.kind == AxisKind::kValues) {
        add_candidate(items[i], key, axis.key, axis.values[i], with_i, axis.base[i]);
      } else if (axis.values.size() <= kCheckEveryValue || i == 0 || i + 1 == axis.values.size()) {
        add_candidate(body, key, axis.key, axis.values[i]);
      }
    }
    if (axis.kind == AxisKind::kBisect) {
      if (spec_.bisect_axis() < spec_.axes.size()) {
        r_.expected(body, "at most one bisect axis", "a second one");
      }
      add_candidate(r_.child(body, "low"), key, axis.key, format_number(axis.bisect.low));
      add_candidate(r_.child(body, "high"), key, axis.key, format_number(axis.bisect.high));
    }
    spec_.axes.push_back(std::move(axis));
  }

  static void add_value(SweepAxis& axis, std::string value, std::string label) {
    axis.values.push_back(std::move(value));
    axis.labels.push_back(std::move(label));
    axis.with.emplace_back();
    axis.base.push_back(0);
  }

  void read_values(const Field& f, SweepAxis& axis) {
    const std::vector<Field> items = r_.items(f, "a non-empty list of values");
    if (items.empty()) r_.expected(f, "a non-empty list of values");
    for (const Field& item : items) {
      const std::optional<double> v = schema::parse_number(*item.node);
      if (v && std::isfinite(*v)) {
        add_value(axis, format_number(*v), format_number(*v));
      } else {
        axis.numeric = false;
        const std::string flow = sweep_detail::to_flow(*item.node);
        add_value(axis, flow, item.node->kind == TreeNode::Kind::kScalar ? item.node->text : flow);
      }
      for (std::size_t j = 0; j + 1 < axis.labels.size(); ++j) {
        if (axis.labels[j] == axis.labels.back()) {
          r_.expected(item, "each value once", fmt::format("'{}' twice", axis.labels.back()));
        }
      }
    }
  }

  void read_range(const Field& f, SweepAxis& axis) {
    const bool log = axis.kind == AxisKind::kLogRange;
    const std::string what = log ? "[start, stop, count] with start, stop > 0 and count >= 2"
                                 : "[start, stop, count] with count >= 2";
    if (f.node->kind != TreeNode::Kind::kList || f.node->items.size() != 3) r_.expected(f, what);
    const std::vector<Field> items = r_.items(f, what);
    const schema::Range any = log ? schema::positive() : schema::any_number();
    const double a = r_.number(items[0], any);
    const double b = r_.number(items[1], any);
    const auto n = static_cast<std::size_t>(integer(r_, items[2], 2, kMaxCount, "the count"));
    if (a == b) r_.expected(items[1], "a stop different from start", format_number(b));
    for (const double v : sweep_detail::range_values(a, b, n, log)) {
      add_value(axis, format_number(v), format_number(v));
    }
  }

  void read_bisect(const Field& f, SweepAxis& axis) {
    r_.require_map(f, "a map with low, high, tolerance and until");
    r_.check_keys(f, {"low", "high", "tolerance", "until"});
    BisectSpec& b = axis.bisect;
    b.low = r_.number(r_.child(f, "low"), schema::any_number());
    schema::Range above = schema::any_number();
    above.lo = b.low;
    above.lo_open = true;
    above.bounds = fmt::format("> bisect.low = {}", format_number(b.low));
    b.high = r_.number(r_.child(f, "high"), above);
    schema::Range tol = schema::positive();
    tol.hi = b.high - b.low;
    tol.bounds = fmt::format("in (0, high - low] = (0, {}] (absolute)", format_number(tol.hi));
    b.tolerance = r_.number(r_.child(f, "tolerance"), tol);
    const Field until = r_.child(f, "until");
    const std::string text = r_.text(until, "a condition like \"separations > 0\"");
    try {
      b.until = parse_condition(text);
    } catch (const std::invalid_argument& e) {
      r_.fail(until, e.what());
    }
  }

  void read_with(const Field& f, SweepAxis& axis) {
    r_.require_map(f, "a map from values of this axis to maps of overrides");
    with_entries_.assign(axis.values.size(), {});
    for (const auto& e : f.node->entries) {
      const Field item{&e.value, f.path + "." + e.key, e.where};
      const auto it = std::find(axis.labels.begin(), axis.labels.end(), e.key);
      if (it == axis.labels.end()) {
        const std::vector<std::string_view> names(axis.labels.begin(), axis.labels.end());
        r_.fail(item, fmt::format("expected one of the axis's values ({}), found '{}'",
                                  schema::join(names), schema::shorten(e.key)));
      }
      const auto i = static_cast<std::size_t>(it - axis.labels.begin());
      with_entries_[i] = read_overrides(item, true, axis.base[i]);
      axis.with[i] = values_of(with_entries_[i]);
    }
    const auto switches = [](const SweepAxis& a) {
      return std::any_of(a.base.begin(), a.base.end(), [](std::size_t b) { return b != 0; });
    };
    if (switches(axis) && std::any_of(spec_.axes.begin(), spec_.axes.end(), switches)) {
      r_.expected(f, "the base switched by one axis only", "a second axis switching it");
    }
  }

  void read_random(const Field& f) {
    r_.require_map(f, "a map with count, seed and draws");
    r_.check_keys(f, {"count", "seed", "draws"});
    RandomSpec& rs = spec_.random;
    rs.given = true;
    rs.count = integer(r_, r_.child(f, "count"), 1, kMaxRuns, "samples");
    rs.seed = read_seed(r_, r_.child(f, "seed"));
    const Field draws = r_.child(f, "draws");
    const std::vector<Field> items = r_.items(draws, "a non-empty list of draws");
    if (items.empty()) r_.expected(draws, "a non-empty list of draws");
    for (const Field& item : items) rs.draws.push_back(read_draw(item));
  }

  SweepDraw read_draw(const Field& f) {
    r_.require_map(f, "a map with key and one of uniform, normal, log_uniform");
    r_.check_keys(f, {"key", "uniform", "normal", "log_uniform"});
    SweepDraw d;
    d.line = f.where.line;
    const Field key = r_.child(f, "key");
    d.key = key_path(r_, key);
    check_unique(key, d.key);
    static const char* const kKinds[] = {"uniform", "normal", "log_uniform"};
    int chosen = -1;
    for (int k = 0; k < 3; ++k) {
      const Field kind = r_.child(f, kKinds[k]);
      if (kind.node == nullptr) continue;
      if (chosen >= 0) {
        r_.expected(kind, "one of uniform, normal, log_uniform per draw",
                    fmt::format("{} and {}", kKinds[chosen], kKinds[k]));
      }
      chosen = k;
    }
    if (chosen < 0) r_.expected(r_.child(f, "uniform"), "one of uniform, normal, log_uniform");
    d.kind = static_cast<DrawKind>(chosen);
    const Field body = r_.child(f, kKinds[chosen]);
    const char* what = d.kind == DrawKind::kNormal    ? "[mean, standard deviation > 0]"
                       : d.kind == DrawKind::kUniform ? "[low, high] with low < high"
                                                      : "[low, high] with 0 < low < high";
    if (body.node->kind != TreeNode::Kind::kList || body.node->items.size() != 2) {
      r_.expected(body, what);
    }
    const std::vector<Field> ab = r_.items(body, what);
    d.a = r_.number(ab[0],
                    d.kind == DrawKind::kLogUniform ? schema::positive() : schema::any_number());
    schema::Range second = schema::positive();
    if (d.kind != DrawKind::kNormal) {
      second.lo = d.a;
      second.bounds = fmt::format("> {} (the low end)", format_number(d.a));
    }
    d.b = r_.number(ab[1], second);
    candidates_.emplace_back();
    add_candidate(ab[0], key, d.key, format_number(d.a));
    if (d.kind != DrawKind::kNormal) add_candidate(ab[1], key, d.key, format_number(d.b));
    return d;
  }

  // every grid point (with the bisect low end, and each draw at its low end or mean) must be a
  // valid scenario; a drawn value the scenario rejects is an invalid row at run time
  void check_combinations(const Field& at) const {
    if (spec_.grid_points() > kCheckCombinations) return;
    const std::size_t bisect = spec_.bisect_axis();
    for (std::size_t g = 0; g < spec_.grid_points(); ++g) {
      RunDefinition def = run_definition(spec_, g * spec_.random.count);
      const std::size_t draws = spec_.random.draws.size();
      def.overrides.resize(def.overrides.size() - draws);
      def.labels.resize(def.labels.size() - draws);
      for (const SweepDraw& d : spec_.random.draws)
        def.overrides.push_back({d.key, format_number(d.a)});
      if (bisect < spec_.axes.size()) {
        def.overrides.push_back(
            {spec_.axes[bisect].key, format_number(spec_.axes[bisect].bisect.low)});
      }
      try {
        load_scenario_from_string(spec_.bases[def.base].text, spec_.bases[def.base].path,
                                  def.overrides);
      } catch (const ScenarioError& e) {
        std::string point;
        for (std::size_t i = 0; i < def.labels.size(); ++i) {
          point += fmt::format("{}{}={}", i ? ", " : "", def.columns[i], def.labels[i]);
        }
        r_.fail(at, fmt::format("expected every combination of values to be a valid scenario, "
                                "found run {} ({}) rejected: {}",
                                def.index, point, e.what()));
      }
    }
  }

  // a name from `allowed`, with a suggestion when it is not
  std::string pick(const Field& f, const std::vector<std::string>& allowed,
                   std::string_view what) const {
    const std::string name = r_.text(f, what);
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) return name;
    const std::vector<std::string_view> names(allowed.begin(), allowed.end());
    const std::string_view best = schema::closest_match(name, names);
    r_.expected(f, fmt::format("{} ({})", what, names.empty() ? "none" : schema::join(names)),
                fmt::format("'{}'{}", schema::shorten(name),
                            best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best)));
  }

  PlotSpec read_plot(const Field& f) const {
    std::string metric, x, y;
    if (f.node) {
      r_.require_map(f, "a map with metric and optionally x, y");
      r_.check_keys(f, {"metric", "x", "y"});
      std::vector<std::string> metrics = sweep_metric_keys();
      const std::size_t b = spec_.bisect_axis();
      if (b < spec_.axes.size()) {
        for (const char* suffix : {"", ".low", ".runs"})
          metrics.push_back(spec_.axes[b].key + suffix);
      }
      const sweep_detail::PlotColumns c = sweep_detail::plot_columns(spec_);
      std::vector<std::string> dims = c.grid;
      dims.insert(dims.end(), c.draws.begin(), c.draws.end());
      const Field m = r_.child(f, "metric");
      if (m.node) metric = pick(m, metrics, "a numeric column of results.csv");
      const Field fx = r_.child(f, "x");
      if (fx.node) x = pick(fx, dims, "a numeric axis or draw of more than one value");
      const Field fy = r_.child(f, "y");
      if (fy.node) {
        std::erase(dims, x);
        y = pick(fy, dims, "a numeric axis or draw other than x");
      }
    }
    return sweep_detail::plan_plot(spec_, metric, x, y);
  }

  Reader r_;
  Field root_;
  std::string dir_;
  SweepSpec spec_;
  std::vector<std::pair<std::string, std::string>> keys_;
  std::vector<Entry> set_entries_;
  std::vector<std::vector<Candidate>> candidates_;  // per axis, then per draw
  std::vector<std::vector<Entry>> with_entries_;    // of the axis being read
};

}  // namespace

SweepSpec load_sweep_from_string(const std::string& text, const std::string& source) {
  TreeNode root;
  try {
    root = schema::parse_document(text, source);
  } catch (const ScenarioError& e) {
    throw ScenarioError(reword(e.what(), text));
  }
  return SweepReader(source, root).read();
}

SweepSpec load_sweep(const std::string& path) {
  std::string text;
  try {
    text = schema::read_scenario_file(path);
  } catch (const ScenarioError& e) {
    throw ScenarioError(reword(e.what()));
  }
  return load_sweep_from_string(text, path);
}

}  // namespace fuzzyforce
