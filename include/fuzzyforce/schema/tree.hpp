#pragma once
/// \file tree.hpp
/// The scenario document as a tree (namespace fuzzyforce::schema): a plain copy of the YAML
/// document that remembers where each node came from (file line or a --set override), so that
/// every later error can name its line. yaml-cpp stays out of the public headers; this tree is
/// what the overrides edit, what the validation walks (scenario/reader.hpp), and what sweep and
/// arena build scenario variants on.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/schema/override.hpp"

namespace fuzzyforce::schema {

/// Where a node is: a 1-based line of the file, or an override from the command line.
struct Where {
  int line = 0;
  bool from_override = false;
};

struct TreeEntry;

/// One YAML node. Maps keep their keys in file order (duplicates are rejected on parsing).
struct TreeNode {
  enum class Kind { kNull, kScalar, kList, kMap };

  Kind kind = Kind::kNull;
  std::string text;   ///< scalar text
  bool plain = true;  ///< scalar is unquoted and untagged (only a plain scalar can be a number)
  Where where;
  std::vector<TreeNode> items;     ///< kList
  std::vector<TreeEntry> entries;  ///< kMap

  const TreeNode* find(std::string_view key) const;
  TreeNode* find(std::string_view key);
};

/// A map entry: the key, the line of the key, and the value.
struct TreeEntry {
  std::string key;
  Where where;
  TreeNode value;
};

/// Largest scenario file accepted, bytes.
inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 20;

/// The parts of an error at `where` (a line, or --set) of `source`, about key `path`.
ErrorParts error_at(const std::string& source, Where where, std::string_view path);

/// Throws the ScenarioError `SOURCE:LINE: PATH: MESSAGE` (or `SOURCE: PATH (from --set):
/// MESSAGE`; see format_error), of `kind`.
[[noreturn]] void fail(const std::string& source, Where where, std::string_view path,
                       std::string_view message, ErrorKind kind = ErrorKind::kValue);
/// Throws the ScenarioError `SOURCE:LINE: PATH: expected EXPECTED, found FOUND`.
[[noreturn]] void fail_expected(const std::string& source, Where where, std::string_view path,
                                std::string_view expected, std::string_view found);

/// Reads a scenario file (size-capped); throws ScenarioError for a missing, unreadable,
/// directory or oversized file.
std::string read_scenario_file(const std::string& path);

/// Parses a whole scenario document; throws ScenarioError for binary data, invalid YAML, an empty
/// document, several documents, duplicate keys or a top level that is not a map.
TreeNode parse_document(std::string_view text, const std::string& source);

/// Parses the value of an override (null when empty); every node is marked as from --set.
TreeNode parse_override_value(std::string_view text, const std::string& source,
                              const std::string& path);

/// Applies one override to the tree (before validation); throws ScenarioError naming the path.
void apply_override(TreeNode& root, const Override& override_value, const std::string& source);

/// The value of a plain scalar that is a YAML 1.2 number (decimal, 0x.., 0o.., .inf, .nan);
/// nullopt for anything else, including quoted scalars. Out-of-range decimals give +-inf.
std::optional<double> parse_number(const TreeNode& node);

/// A printable, single-line excerpt of arbitrary text (at most about 40 characters).
std::string shorten(std::string_view text);

/// A short, single-line description of a node for `found ...` ("a map", "'abc'", ...).
std::string describe(const TreeNode& node);

}  // namespace fuzzyforce::schema
