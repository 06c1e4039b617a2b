// typed reads from the scenario tree with one-line messages
#include "fuzzyforce/schema/reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace fuzzyforce::schema {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// optimal string alignment distance (levenshtein plus adjacent transpositions)
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string index_path(const std::string& path, std::size_t i) {
  return fmt::format("{}[{}]", path, i);
}

}  // namespace

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe(bool finite) const {
  std::string out = finite ? "a finite number" : "a number";
  if (!bounds.empty()) {
    out += " " + bounds;
  } else if (std::isfinite(lo) && std::isfinite(hi)) {
    out +=
        fmt::format(" in {}{}, {}{}", lo_open ? '(' : '[', show(lo), show(hi), hi_open ? ')' : ']');
  } else if (std::isfinite(lo)) {
    out += fmt::format(" {} {}", lo_open ? ">" : ">=", show(lo));
  } else if (std::isfinite(hi)) {
    out += fmt::format(" {} {}", hi_open ? "<" : "<=", show(hi));
  }
  if (!unit.empty()) out += " (" + unit + ")";
  return out;
}

Range any_number(std::string unit) {
  Range r;
  r.unit = std::move(unit);
  return r;
}

Range positive(std::string unit) {
  Range r;
  r.lo = 0.0;
  r.lo_open = true;
  r.unit = std::move(unit);
  return r;
}

Range non_negative(std::string unit) {
  Range r;
  r.lo = 0.0;
  r.unit = std::move(unit);
  return r;
}

Range between(double lo, bool lo_open, double hi, bool hi_open, std::string unit,
              std::string bounds) {
  Range out;
  out.lo = lo;
  out.lo_open = lo_open;
  out.hi = hi;
  out.hi_open = hi_open;
  out.unit = std::move(unit);
  out.bounds = std::move(bounds);
  return out;
}

std::string_view closest_match(std::string_view word,
                               const std::vector<std::string_view>& options) {
  const std::string w = lower(word);
  std::string_view best;
  std::size_t best_distance = std::string::npos;
  for (std::string_view option : options) {
    const std::size_t d = edit_distance(w, lower(option));
    if (d < best_distance) {
      best_distance = d;
      best = option;
    }
  }
  if (best.empty()) return best;
  const std::size_t limit = std::clamp<std::size_t>(best.size() / 3, 1, 3);
  return best_distance <= limit ? best : std::string_view();
}

std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& options) {
  const std::string_view best = closest_match(word, options);
  return best.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", best);
}

std::string join(const std::vector<std::string_view>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += ", ";
    out += words[i];
  }
  return out;
}

std::string show(double v) { return fmt::format("{}", v); }

void Reader::fail(const Field& field, std::string_view message, ErrorKind kind) const {
  schema::fail(source_, field.where, field.path, message, kind);
}

void Reader::expected(const Field& field, std::string_view what) const {
  expected(field, what, field.node ? describe(*field.node) : "nothing (missing key)");
}

void Reader::expected(const Field& field, std::string_view what, std::string_view found) const {
  schema::fail_expected(source_, field.where, field.path, what, found);
}

void Reader::require_map(const Field& field, std::string_view what) const {
  if (field.node == nullptr || field.node->kind != TreeNode::Kind::kMap) expected(field, what);
}

Field Reader::child(const Field& map, std::string_view key) const {
  Field out;
  out.path = map.path.empty() ? std::string(key) : map.path + "." + std::string(key);
  out.where = map.where;
  if (map.node == nullptr) return out;
  for (const auto& e : map.node->entries) {
    if (e.key == key) {
      out.node = &e.value;
      out.where = e.value.where;
      if (out.where.line == 0 && !out.where.from_override) out.where = e.where;
      return out;
    }
  }
  return out;
}

std::vector<Field> Reader::items(const Field& list, std::string_view what) const {
  if (list.node == nullptr || list.node->kind != TreeNode::Kind::kList) expected(list, what);
  std::vector<Field> out;
  for (std::size_t i = 0; i < list.node->items.size(); ++i) {
    const TreeNode& item = list.node->items[i];
    out.push_back({&item, index_path(list.path, i), item.where});
  }
  return out;
}

void Reader::check_keys(const Field& map, const std::vector<std::string_view>& allowed,
                        std::string_view selector, std::string_view chosen,
                        const std::vector<KeySet>& others) const {
  for (const auto& e : map.node->entries) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    const Field key{&e.value, map.path.empty() ? e.key : map.path + "." + e.key, e.where};
    std::vector<std::string_view> users;
    for (const auto& set : others) {
      if (std::find(set.keys.begin(), set.keys.end(), e.key) != set.keys.end()) {
        users.push_back(set.name);
      }
    }
    std::string message = "unknown key, expected one of " + join(allowed);
    if (!users.empty()) {
      message +=
          fmt::format(" ('{}' applies to {} {}, not {})", e.key, selector, join(users), chosen);
    } else {
      message += did_you_mean(e.key, allowed);
    }
    fail(key, message, users.empty() ? ErrorKind::kUnknownKey : ErrorKind::kOtherVariantKey);
  }
}

double Reader::number(const Field& field, const Range& range) const {
  if (field.node == nullptr) expected(field, range.describe());
  const std::optional<double> v = parse_number(*field.node);
  if (!v) expected(field, range.describe());
  if (!std::isfinite(*v)) expected(field, range.describe(true));
  if (!range.contains(*v)) {
    const bool above = *v > range.hi || (range.hi_open && *v == range.hi);
    if (above && !range.above_hint.empty()) {
      expected(field, range.describe(),
               fmt::format("{} ({})", describe(*field.node), range.above_hint));
    }
    expected(field, range.describe());
  }
  return *v;
}

double Reader::number_or(const Field& field, const Range& range, double fallback) const {
  return field.node ? number(field, range) : fallback;
}

std::vector<double> Reader::numbers(const Field& field, std::size_t count,
                                    const Range& range) const {
  const std::string each = range.describe();
  const std::string what =
      fmt::format("a list of {} numbers{}", count, each.substr(std::string("a number").size()));
  if (field.node == nullptr || field.node->kind != TreeNode::Kind::kList ||
      field.node->items.size() != count) {
    expected(field, what);
  }
  std::vector<double> out;
  for (const Field& item : items(field, what)) out.push_back(number(item, range));
  return out;
}

unsigned long long Reader::unsigned_integer(const Field& field, std::string_view what) const {
  if (field.node == nullptr || field.node->kind != TreeNode::Kind::kScalar || !field.node->plain) {
    expected(field, what);
  }
  std::string_view s = field.node->text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  unsigned long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) expected(field, what);
  return v;
}

std::vector<double> Reader::nonzero_vector(const Field& field, std::size_t count,
                                           std::string_view unit) const {
  std::vector<double> v = numbers(field, count, any_number(std::string(unit)));
  if (std::all_of(v.begin(), v.end(), [](double c) { return c == 0.0; })) {
    static constexpr std::string_view kAxes[] = {"x", "y", "z", "rx", "ry", "rz"};
    std::string axes, zeros;
    for (std::size_t i = 0; i < count; ++i) {
      axes += i ? ", " : "";
      axes += i < std::size(kAxes) ? kAxes[i] : std::string_view("...");
      zeros += i ? ", 0" : "0";
    }
    expected(field, "a nonzero vector [" + axes + "]", "[" + zeros + "]");
  }
  return v;
}

std::size_t Reader::choice(const Field& field, const std::vector<std::string_view>& allowed,
                           std::string_view alternative) const {
  const std::string what = "one of " + join(allowed) + std::string(alternative);
  if (field.node == nullptr || field.node->kind != TreeNode::Kind::kScalar) expected(field, what);
  const std::string& value = field.node->text;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (allowed[i] == value) return i;
  }
  expected(field, what, describe(*field.node) + did_you_mean(value, allowed));
}

std::string Reader::text(const Field& field, std::string_view what) const {
  if (field.node == nullptr || field.node->kind != TreeNode::Kind::kScalar ||
      field.node->text.empty()) {
    expected(field, what);
  }
  for (char c : field.node->text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      expected(field, what, "a string with control characters");
    }
  }
  return field.node->text;
}

std::size_t read_variant(const Reader& r, const Field& map, std::string_view selector,
                         const std::vector<KeySet>& sets) {
  std::vector<std::string_view> names;
  std::vector<std::string_view> all_keys;
  for (const KeySet& set : sets) {
    names.push_back(set.name);
    for (std::string_view key : set.keys) {
      if (std::find(all_keys.begin(), all_keys.end(), key) == all_keys.end()) {
        all_keys.push_back(key);
      }
    }
  }
  const Field chosen = r.child(map, selector);
  if (chosen.node == nullptr) {
    r.check_keys(map, all_keys);
    r.expected(chosen, "one of " + join(names));
  }
  const std::size_t index = r.choice(chosen, names);
  r.check_keys(map, sets[index].keys, selector, sets[index].name, sets);
  return index;
}

std::string resolve_path(const std::string& source, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(source).parent_path() / p).lexically_normal().string();
}

std::string read_file_path(const Reader& r, const Field& f, std::string_view what,
                           std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string written =
      r.text(f, fmt::format("the path of {} (relative to the scenario file's folder)", what));
  const std::string path = resolve_path(r.source(), written);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    r.expected(f, what, fmt::format("no such file '{}'", path));
  }
  if (status.type() == fs::file_type::directory) {
    r.expected(f, what, fmt::format("a directory '{}'", path));
  }
  if (ec) r.expected(f, what, fmt::format("'{}' ({})", path, ec.message()));
  // not a device or a pipe (which could be read forever)
  if (status.type() != fs::file_type::regular) {
    r.expected(f, what, fmt::format("'{}', which is not a regular file", path));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    r.expected(f, fmt::format("{} of at most {} bytes", what, max_bytes),
               fmt::format("'{}' of {} bytes", path, size));
  }
  return path;
}

}  // namespace fuzzyforce::schema
