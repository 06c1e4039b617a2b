#pragma once
/// \file reader.hpp
/// The schema reads of scenario files (namespace fuzzyforce::schema): typed reads from the tree
/// of scenario/tree.hpp (numbers with ranges, lists, enums, maps with a closed set of keys), each
/// failing with one `FILE:LINE: PATH: expected ..., found ...` ScenarioError. The loader reads
/// every section with it; a variant registered from outside the library (a controller kind of
/// scenario/controllers.hpp) reads its own keys with it; sweep and arena read their files with it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/schema/tree.hpp"

namespace fuzzyforce::schema {

/// A value to read: the node (nullptr when the key is missing), its key path, and where a message
/// points (the node, or the enclosing map for a missing key).
struct Field {
  const TreeNode* node = nullptr;
  std::string path;
  Where where;
};

/// An allowed interval for a number, with its unit; `bounds` replaces the generated interval text
/// when the bound depends on other keys (e.g. "in (force.min, force.max) = (1, 12)").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::string unit;
  std::string bounds;
  /// Added after the value found when it is above the range: for an upper bound set by another
  /// key, what to change (e.g. "set both keys, ...").
  std::string above_hint;

  bool contains(double v) const;
  /// "a number > 0 (kg)"; "a finite number > 0 (kg)" when `finite`.
  std::string describe(bool finite = false) const;
};

Range any_number(std::string unit = {});
Range positive(std::string unit = {});
Range non_negative(std::string unit = {});
/// [lo, hi], each end open or closed, with its unit and (when not empty) its bounds text.
Range between(double lo, bool lo_open, double hi, bool hi_open, std::string unit,
              std::string bounds);

/// The allowed keys of one variant of a section (e.g. surface type `line`).
struct KeySet {
  std::string_view name;
  std::vector<std::string_view> keys;
};

/// Closest candidate by edit distance (case-insensitive), or empty if none is close.
std::string_view closest_match(std::string_view word, const std::vector<std::string_view>& options);

/// " (did you mean 'x'?)" with the closest candidate, or empty if none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& options);

/// Typed reads for one source file; every failure throws ScenarioError.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const Field& field, std::string_view message,
                         ErrorKind kind = ErrorKind::kValue) const;
  /// `path: expected <what>, found <describe(node)>` ("found nothing (missing key)" if missing).
  [[noreturn]] void expected(const Field& field, std::string_view what) const;
  [[noreturn]] void expected(const Field& field, std::string_view what,
                             std::string_view found) const;

  /// A map field: fails unless it is a map; `what` names it in the message.
  void require_map(const Field& field, std::string_view what) const;
  /// The entry `key` of a map field (node nullptr when absent).
  Field child(const Field& map, std::string_view key) const;
  /// The items of a list field; fails unless it is a list.
  std::vector<Field> items(const Field& list, std::string_view what) const;
  /// Fails at the first key of `map` not in `allowed`, suggesting the closest one. For a section
  /// with variants, `others` explains a key that belongs to another value of `selector` (e.g.
  /// "('radius' applies to type circle, not line)").
  void check_keys(const Field& map, const std::vector<std::string_view>& allowed,
                  std::string_view selector = {}, std::string_view chosen = {},
                  const std::vector<KeySet>& others = {}) const;

  /// A finite number in `range`; fails if missing.
  double number(const Field& field, const Range& range) const;
  /// number() when present, else `fallback`.
  double number_or(const Field& field, const Range& range, double fallback) const;
  /// A list of exactly `count` numbers, each in `range`.
  /// (Scenario vectors, e.g. points of the task space, are read with it too.)
  std::vector<double> numbers(const Field& field, std::size_t count, const Range& range) const;
  /// A non-negative decimal integer below 2^64, read exactly (not through a double): a plain
  /// scalar of digits with an optional leading '+'; `what` names it in the message.
  unsigned long long unsigned_integer(const Field& field, std::string_view what) const;
  /// A list of `count` finite numbers, not all zero (a direction).
  std::vector<double> nonzero_vector(const Field& field, std::size_t count,
                                     std::string_view unit) const;
  /// The index of the scalar in `allowed`; fails (with a suggestion) otherwise. `alternative`
  /// extends the expectation in the message (e.g. " or a vector [fx, fy]").
  std::size_t choice(const Field& field, const std::vector<std::string_view>& allowed,
                     std::string_view alternative = {}) const;
  /// A non-empty single-line string.
  std::string text(const Field& field, std::string_view what) const;

 private:
  std::string source_;
};

/// The variant of the section `map` its selector key (`type` or `model`) names, as an index into
/// `sets`, after checking the map's keys against the variant's (suggesting another variant's).
std::size_t read_variant(const Reader& r, const Field& map, std::string_view selector,
                         const std::vector<KeySet>& sets);

/// A file's path as written in the scenario (a URDF, a workpiece), resolved against the folder
/// of the scenario file `source` (an absolute path as it is), lexically normal.
std::string resolve_path(const std::string& source, const std::string& file);

/// A file key (surface.file, robot.urdf, ...): the path as written, resolved against the folder
/// of the scenario file (resolve_path), of a regular file of at most `max_bytes`; fails naming
/// `what` ("an STL file") for a missing file, a directory, a device or pipe, or a larger file.
std::string read_file_path(const Reader& r, const Field& f, std::string_view what,
                           std::uintmax_t max_bytes);

/// "a, b, c"
std::string join(const std::vector<std::string_view>& words);
/// Shortest round-trip text of a number.
std::string show(double v);

}  // namespace fuzzyforce::schema
