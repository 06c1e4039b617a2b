// --set overrides: path syntax and application to the tree before validation
#include <fmt/format.h>

#include <charconv>

#include "fuzzyforce/schema/tree.hpp"

namespace fuzzyforce::schema {

namespace {

struct Segment {
  bool is_index = false;
  std::string key;
  std::size_t index = 0;
};

bool is_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// key ('.' key | '[' digits ']')*; false on a syntax error
bool split_path(std::string_view path, std::vector<Segment>& out) {
  out.clear();
  std::size_t i = 0;
  bool want_key = true;
  while (i < path.size()) {
    if (want_key) {
      const std::size_t begin = i;
      while (i < path.size() && is_key_char(path[i])) ++i;
      if (i == begin) return false;
      out.push_back({false, std::string(path.substr(begin, i - begin)), 0});
      want_key = false;
    } else if (path[i] == '.') {
      ++i;
      want_key = true;
    } else if (path[i] == '[') {
      const std::size_t begin = ++i;
      while (i < path.size() && path[i] >= '0' && path[i] <= '9') ++i;
      if (i == begin || i >= path.size() || path[i] != ']' || i - begin > 9) return false;
      Segment s;
      s.is_index = true;
      std::from_chars(path.data() + begin, path.data() + i, s.index);
      out.push_back(std::move(s));
      ++i;
    } else {
      return false;
    }
  }
  return !out.empty() && !want_key;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void bad_override(std::string_view text, std::string_view found) {
  throw ScenarioError(
      fmt::format("--set '{}': expected key.path=value (e.g. contact.stiffness=1e5 or "
                  "disturbances[0].direction=tangent), found {}",
                  shorten(text), found));
}

}  // namespace

void apply_override(TreeNode& root, const Override& override_value, const std::string& source) {
  const Where here{0, true};
  std::vector<Segment> segments;
  if (!split_path(override_value.path, segments)) {
    fail_expected(source, here, override_value.path,
                  "a key path like contact.stiffness or disturbances[0].magnitude",
                  "a malformed path");
  }
  TreeNode value = parse_override_value(override_value.value, source, override_value.path);

  TreeNode* node = &root;
  std::string walked;
  for (const Segment& s : segments) {
    if (s.is_index) {
      if (node->kind != TreeNode::Kind::kList) {
        fail_expected(source, here, walked, fmt::format("a list to take item [{}] of", s.index),
                      describe(*node));
      }
      if (s.index >= node->items.size()) {
        fail_expected(source, here, fmt::format("{}[{}]", walked, s.index),
                      fmt::format("an index below {} (the list has {} item{})",
                                  node->items.size(), node->items.size(),
                                  node->items.size() == 1 ? "" : "s"),
                      std::to_string(s.index));
      }
      node = &node->items[s.index];
      walked += fmt::format("[{}]", s.index);
      continue;
    }
    if (node->kind == TreeNode::Kind::kNull) {
      node->kind = TreeNode::Kind::kMap;
      node->where = here;
    }
    if (node->kind != TreeNode::Kind::kMap) {
      fail_expected(source, here, walked.empty() ? std::string("(top level)") : walked,
                    fmt::format("a map to set '{}' in", s.key), describe(*node));
    }
    walked += walked.empty() ? s.key : "." + s.key;
    TreeNode* child = node->find(s.key);
    if (child == nullptr) {
      node->entries.push_back({s.key, here, TreeNode{}});
      child = &node->entries.back().value;
      child->where = here;
    }
    node = child;
  }
  *node = std::move(value);
}

}  // namespace fuzzyforce::schema

namespace fuzzyforce {

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) schema::bad_override(text, "no '='");
  const std::string_view path = schema::trim(std::string_view(text).substr(0, eq));
  if (path.empty()) schema::bad_override(text, "an empty key path");
  std::vector<schema::Segment> segments;
  if (!schema::split_path(path, segments)) {
    schema::bad_override(text, fmt::format("the malformed key path '{}'", schema::shorten(path)));
  }
  return Override{std::string(path), text.substr(eq + 1)};
}

}  // namespace fuzzyforce
