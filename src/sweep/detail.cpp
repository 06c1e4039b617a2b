// sweep internals: ranges, yaml flow text, loader messages, figure choice, csv fields
#include "fuzzyforce/sweep/detail.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

#include "fuzzyforce/schema/reader.hpp"

namespace fuzzyforce::sweep_detail {

namespace {

using schema::TreeNode;

bool is_path_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
         c == '[' || c == ']';
}

// a non-number scalar that reads back unchanged as a plain flow scalar
bool plain_safe(std::string_view s) {
  constexpr std::string_view kIndicators = "-?:,[]{}#&*!|>'\"%@`";
  if (s.empty() || s.front() == ' ' || s.back() == ' ') return false;
  if (kIndicators.find(s.front()) != std::string_view::npos) return false;
  for (char c : s) {
    if (c == ',' || c == '[' || c == ']' || c == '{' || c == '}' || c == '#' || c == ':' ||
        static_cast<unsigned char>(c) < 0x20) {
      return false;
    }
  }
  return true;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string scalar_flow(const TreeNode& node) {
  const bool plain = node.plain && (schema::parse_number(node) || plain_safe(node.text));
  return plain ? node.text : quoted(node.text);
}

class Fnv {
 public:
  void add(std::string_view s) {
    for (char c : s) {
      hash_ ^= static_cast<unsigned char>(c);
      hash_ *= 0x100000001b3ULL;
    }
    hash_ ^= 0xff;  // field separator
    hash_ *= 0x100000001b3ULL;
  }
  void add(double v) { add(format_number(v)); }
  std::string hex() const { return fmt::format("{:016x}", hash_); }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

std::vector<double> range_values(double start, double stop, std::size_t count, bool log) {
  std::vector<double> out(count);
  const double a = log ? std::log10(start) : start;
  const double b = log ? std::log10(stop) : stop;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(count - 1);
    const double u = a + (b - a) * t;
    out[i] = log ? std::pow(10.0, u) : u;
  }
  out.front() = start;
  out.back() = stop;
  return out;
}

std::string to_flow(const TreeNode& node) {
  switch (node.kind) {
    case TreeNode::Kind::kNull:
      return "null";
    case TreeNode::Kind::kScalar:
      return scalar_flow(node);
    case TreeNode::Kind::kList: {
      std::string out = "[";
      for (std::size_t i = 0; i < node.items.size(); ++i) {
        out += (i ? ", " : "") + to_flow(node.items[i]);
      }
      return out + "]";
    }
    case TreeNode::Kind::kMap: {
      std::string out = "{";
      for (std::size_t i = 0; i < node.entries.size(); ++i) {
        const auto& e = node.entries[i];
        out +=
            (i ? ", " : "") + (plain_safe(e.key) ? e.key : quoted(e.key)) + ": " + to_flow(e.value);
      }
      return out + "}";
    }
  }
  return "null";
}

ErrorParts rejection_parts(const ScenarioError& error, std::string_view base) {
  const ErrorParts& parts = error.parts();
  ErrorParts out;
  if (!error.structured() || parts.source != base) {
    out.detail = error.what();
    return out;
  }
  if (std::all_of(parts.path.begin(), parts.path.end(), is_path_char)) return parts;
  // a key no override can name (e.g. with a space): its path is part of the message
  out.source = parts.source;
  out.line = parts.line;
  out.kind = parts.kind;
  out.detail = fmt::format("{}{}: {}", one_line(parts.path), parts.from_set ? " (from --set)" : "",
                           parts.message());
  return out;
}

std::string reword_rejection(const ErrorParts& rejection, std::string_view base,
                             const Override& cause) {
  const ErrorParts& m = rejection;
  std::string where;
  if (!m.path.empty() && m.path != cause.path) {
    const std::string at =
        m.from_set || m.line == 0 ? std::string() : fmt::format("{}:{}, ", base, m.line);
    where = fmt::format(" ({}with {} = {})", at, cause.path, schema::shorten(cause.value));
  }
  if (!m.path.empty() && !m.expected.empty()) {
    return fmt::format("expected {} for {}{}, found {}", m.expected, m.path, where, m.found);
  }
  return (m.path.empty() ? std::string() : m.path + ": ") + m.message() + where;
}

PlotColumns plot_columns(const SweepSpec& spec) {
  PlotColumns c;
  for (const SweepAxis& a : spec.axes) {
    if (a.kind == AxisKind::kBisect || a.values.size() < 2) continue;
    (a.numeric ? c.grid : c.series).push_back(a.key);
    if (a.kind == AxisKind::kLogRange) c.log.push_back(a.key);
  }
  for (const SweepDraw& d : spec.random.draws) {
    c.draws.push_back(d.key);
    if (d.kind == DrawKind::kLogUniform) c.log.push_back(d.key);
  }
  return c;
}

PlotSpec plan_plot(const SweepSpec& spec, const std::string& metric, const std::string& x,
                   const std::string& y) {
  const PlotColumns c = plot_columns(spec);
  PlotSpec p;
  const std::size_t b = spec.bisect_axis();
  p.metric = !metric.empty()        ? metric
             : b < spec.axes.size() ? spec.axes[b].key
                                    : std::string("min_normal_force_after_disturbance_N");
  p.label = b < spec.axes.size() && p.metric == spec.axes[b].key
                ? fmt::format("smallest {} with {}", p.metric, spec.axes[b].bisect.until.text)
                : p.metric;
  p.series = c.series;
  if (!c.draws.empty()) {
    p.kind = PlotSpec::Kind::kScatter;
    p.x = !x.empty() ? x : !c.grid.empty() ? c.grid.front() : c.draws.front();
  } else if (c.grid.size() == 1 && y.empty()) {
    p.kind = PlotSpec::Kind::kLine;
    p.x = c.grid.front();
  } else if (c.grid.size() == 2 || (!x.empty() && !y.empty())) {
    p.kind = PlotSpec::Kind::kHeatmap;
    p.x = !x.empty() ? x : c.grid[0];
    p.y = !y.empty() ? y : (c.grid[0] == p.x ? c.grid[1] : c.grid[0]);
  }
  if (p.kind == PlotSpec::Kind::kNone) return p;
  p.log_x = contains(c.log, p.x);
  p.log_y = !p.y.empty() && contains(c.log, p.y);
  return p;
}

std::string fingerprint(const SweepSpec& spec) {
  Fnv h;
  for (const std::string& col : spec.columns()) h.add(col);
  // contents only: the same sweep run from another folder or machine has other paths
  for (const SweepBase& b : spec.bases) h.add(b.text);
  for (const Override& o : spec.set) {
    h.add(o.path);
    h.add(o.value);
  }
  for (const SweepAxis& a : spec.axes) {
    h.add(a.key);
    h.add(static_cast<double>(static_cast<int>(a.kind)));
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      h.add(a.values[i]);
      h.add(static_cast<double>(a.base[i]));
      for (const Override& o : a.with[i]) {
        h.add(o.path);
        h.add(o.value);
      }
    }
    if (a.kind == AxisKind::kBisect) {
      h.add(a.bisect.low);
      h.add(a.bisect.high);
      h.add(a.bisect.tolerance);
      h.add(a.bisect.until.text);
    }
  }
  h.add(static_cast<double>(spec.random.count));
  h.add(fmt::format("{}", spec.random.seed));
  for (const SweepDraw& d : spec.random.draws) {
    h.add(d.key);
    h.add(static_cast<double>(static_cast<int>(d.kind)));
    h.add(d.a);
    h.add(d.b);
  }
  return h.hex();
}

std::string csv_field(std::string_view text) {
  const bool quote = !text.empty() && (text.find_first_of(",\"\n\r") != std::string_view::npos ||
                                       text.front() == ' ' || text.back() == ' ');
  if (!quote) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<std::string> csv_split(std::string_view line) {
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

bool csv_run_index(std::string_view line, std::size_t& index) {
  std::size_t i = 0, v = 0;
  while (i < line.size() && i < 19 && std::isdigit(static_cast<unsigned char>(line[i]))) {
    v = v * 10 + static_cast<std::size_t>(line[i] - '0');
    ++i;
  }
  if (i == 0 || (i < line.size() && line[i] != ',')) return false;
  index = v;
  return true;
}

}  // namespace fuzzyforce::sweep_detail
