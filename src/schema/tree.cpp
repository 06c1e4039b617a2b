// the yaml tree of a scenario: parsing, duplicate keys, aliases, limits, messages
#include "fuzzyforce/schema/tree.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <charconv>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

namespace fuzzyforce::schema {

namespace {

constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxNodes = 100000;
constexpr std::size_t kMaxShown = 40;

int line_of(const YAML::Mark& mark, int fallback) {
  return (mark.is_null() || mark.line < 0) ? fallback : mark.line + 1;
}

int line_at_offset(std::string_view text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
  }
  return line;
}

// length of the utf-8 sequence starting at text[i], 0 when invalid
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(text[i]);
  std::size_t n = 0;
  unsigned min_cp = 0;
  unsigned cp = 0;
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2, min_cp = 0x80, cp = b0 & 0x1fu;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3, min_cp = 0x800, cp = b0 & 0x0fu;
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4, min_cp = 0x10000, cp = b0 & 0x07u;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(text[i + k]);
    if ((b & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3fu);
  }
  if (cp < min_cp || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  return n;
}

// rejects nul bytes, control characters and invalid utf-8 before yaml-cpp sees them
void check_text(std::string_view text, const std::string& source) {
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xef\xbb\xbf") i = 3;
  while (i < text.size()) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x80) {
      if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f) {
        fail_expected(source, {line_at_offset(text, i), false}, "", "a YAML text file",
                      fmt::format("binary data (byte 0x{:02x})", u));
      }
      ++i;
      continue;
    }
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      fail_expected(source, {line_at_offset(text, i), false}, "", "a UTF-8 text file",
                    fmt::format("binary data (byte 0x{:02x})", u));
    }
    i += n;
  }
}

// subtree size, for the node limit when an alias is copied
std::size_t count_nodes(const TreeNode& node) {
  std::size_t n = 1;
  for (const auto& item : node.items) n += count_nodes(item);
  for (const auto& entry : node.entries) n += 1 + count_nodes(entry.value);
  return n;
}

// builds the tree straight from yaml-cpp's parse events: no YAML::Node, so aliases (and
// recursive ones), duplicate keys, depth and size limits are all handled here
class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(const std::string& source, bool from_override, std::string path)
      : source_(source), from_override_(from_override), path_(std::move(path)) {}

  std::optional<TreeNode>& root() { return root_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    TreeNode node;
    node.where = at(mark);
    count(1, node.where);
    finish(std::move(node), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      fail_expected(source_, at(mark), next_path(), "an alias to a complete node",
                    "a recursive alias");
    }
    count(count_nodes(it->second), at(mark));
    finish(TreeNode(it->second), 0);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    TreeNode node;
    node.kind = TreeNode::Kind::kScalar;
    node.text = value;
    node.plain = tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
    node.where = at(mark);
    count(1, node.where);
    finish(std::move(node), anchor);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(TreeNode::Kind::kList, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(TreeNode::Kind::kMap, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    TreeNode node;
    YAML::anchor_t anchor = 0;
    std::string path;
    bool has_key = false;
    std::string key;
    Where key_where;
  };

  Where at(const YAML::Mark& mark) const {
    return from_override_ ? Where{0, true} : Where{line_of(mark, 1), false};
  }

  static std::string join_key(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // path of the node about to be added
  std::string next_path() const {
    if (stack_.empty()) return path_;
    const Frame& top = stack_.back();
    if (top.node.kind == TreeNode::Kind::kList) {
      return fmt::format("{}[{}]", top.path, top.node.items.size());
    }
    return top.has_key ? join_key(top.path, top.key) : top.path;
  }

  void count(std::size_t n, Where where) {
    nodes_ += n;
    if (nodes_ > kMaxNodes) {
      fail_expected(source_, where, next_path(), fmt::format("at most {} YAML nodes", kMaxNodes),
                    "more (aliases expanding?)");
    }
  }

  void open(TreeNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    Frame frame;
    frame.node.kind = kind;
    frame.node.where = at(mark);
    frame.anchor = anchor;
    frame.path = next_path();
    count(1, frame.node.where);
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) {
      fail_expected(source_, frame.node.where, frame.path,
                    fmt::format("at most {} nested levels", kMaxDepth), "more");
    }
    stack_.push_back(std::move(frame));
  }

  void close() {
    Frame frame = std::move(stack_.back());
    stack_.pop_back();
    finish(std::move(frame.node), frame.anchor);
  }

  void finish(TreeNode node, YAML::anchor_t anchor) {
    if (anchor != 0) anchors_[anchor] = node;
    if (stack_.empty()) {
      root_ = std::move(node);
      return;
    }
    Frame& top = stack_.back();
    if (top.node.kind == TreeNode::Kind::kList) {
      top.node.items.push_back(std::move(node));
      return;
    }
    if (!top.has_key) {
      if (node.kind != TreeNode::Kind::kScalar) {
        fail_expected(source_, node.where, top.path, "a key name",
                      fmt::format("{} as a key", describe(node)));
      }
      for (const auto& seen : top.node.entries) {
        if (seen.key == node.text) {
          const std::string first =
              from_override_ ? std::string() : fmt::format(" (first at line {})", seen.where.line);
          fail(source_, node.where, join_key(top.path, node.text),
               "duplicate key, expected each key once in a map" + first);
        }
      }
      top.key = std::move(node.text);
      top.key_where = node.where;
      top.has_key = true;
      return;
    }
    // a null value points at its key (yaml-cpp marks it at the next token)
    if (node.kind == TreeNode::Kind::kNull) node.where = top.key_where;
    top.node.entries.push_back({std::move(top.key), top.key_where, std::move(node)});
    top.has_key = false;
  }

  const std::string& source_;
  bool from_override_;
  std::string path_;
  std::vector<Frame> stack_;
  std::optional<TreeNode> root_;
  std::map<YAML::anchor_t, TreeNode> anchors_;
  std::size_t nodes_ = 0;
};

// parses one YAML document (nullopt for none); a second non-empty document is an error. Only
// the first two documents are read: yaml-cpp's LoadAll can loop forever on broken input.
std::optional<TreeNode> parse_yaml(std::string_view text, const std::string& source,
                                   bool from_override, const std::string& path) {
  std::istringstream in{std::string(text)};
  try {
    YAML::Parser parser(in);
    TreeBuilder first(source, from_override, path);
    if (!parser.HandleNextDocument(first)) return std::nullopt;
    TreeBuilder second(source, from_override, path);
    if (parser.HandleNextDocument(second) && second.root() &&
        second.root()->kind != TreeNode::Kind::kNull) {
      fail_expected(source, second.root()->where, path, "one YAML document", "a second one");
    }
    return std::move(first.root());
  } catch (const YAML::Exception& e) {
    const Where where = from_override ? Where{0, true} : Where{line_of(e.mark, 1), false};
    fail_expected(source, where, path, "valid YAML", fmt::format("a syntax error ({})", e.msg));
  }
}

}  // namespace

const TreeNode* TreeNode::find(std::string_view key) const {
  for (const auto& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

TreeNode* TreeNode::find(std::string_view key) {
  for (auto& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

ErrorParts error_at(const std::string& source, Where where, std::string_view path) {
  ErrorParts parts;
  parts.source = source;
  parts.from_set = where.from_override;
  parts.line = where.from_override ? 0 : where.line;
  parts.path = std::string(path);
  return parts;
}

void fail(const std::string& source, Where where, std::string_view path, std::string_view message,
          ErrorKind kind) {
  ErrorParts parts = error_at(source, where, path);
  parts.detail = std::string(message);
  parts.kind = kind;
  throw ScenarioError(std::move(parts));
}

void fail_expected(const std::string& source, Where where, std::string_view path,
                   std::string_view expected, std::string_view found) {
  ErrorParts parts = error_at(source, where, path);
  parts.expected = std::string(expected);
  parts.found = std::string(found);
  throw ScenarioError(std::move(parts));
}

TreeNode parse_document(std::string_view text, const std::string& source) {
  check_text(text, source);
  std::optional<TreeNode> parsed = parse_yaml(text, source, false, "");
  if (!parsed || parsed->kind == TreeNode::Kind::kNull) {
    fail_expected(source, {1, false}, "", "a map of scenario keys (name, robot, surface, ...)",
                  "an empty document");
  }
  TreeNode root = std::move(*parsed);
  if (root.kind != TreeNode::Kind::kMap) {
    fail_expected(source, root.where, "",
                  "a map of scenario keys (name, robot, surface, ...) at the top level",
                  describe(root));
  }
  return root;
}

std::optional<double> parse_number(const TreeNode& node) {
  if (node.kind != TreeNode::Kind::kScalar || !node.plain || node.text.empty()) return std::nullopt;
  std::string_view s = node.text;
  bool negative = false;
  if (s.front() == '+' || s.front() == '-') {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  if (s == ".inf" || s == ".Inf" || s == ".INF") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (node.text == ".nan" || node.text == ".NaN" || node.text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o') && !negative &&
      node.text.front() != '+') {
    const int base = s[1] == 'x' ? 16 : 8;
    unsigned long long v = 0;
    const auto [end, ec] = std::from_chars(s.data() + 2, s.data() + s.size(), v, base);
    if (end != s.data() + s.size()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) return std::numeric_limits<double>::infinity();
    if (ec != std::errc()) return std::nullopt;
    return static_cast<double>(v);
  }
  // yaml 1.2 core: [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
  std::size_t i = 0;
  std::size_t digits = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return std::nullopt;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t begin = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    if (i == begin) return std::nullopt;
  }
  if (i != s.size()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) {
    // overflow gives inf (then rejected as non-finite); underflow is a tiny number
    const std::size_t e = s.find_first_of("eE");
    const bool big = e == std::string_view::npos || s[e + 1] != '-';
    v = big ? std::numeric_limits<double>::infinity() : 0.0;
  } else if (ec != std::errc() || end != s.data() + s.size()) {
    return std::nullopt;
  }
  return negative ? -v : v;
}

std::string shorten(std::string_view text) {
  std::string s = one_line(text);
  if (s.size() > kMaxShown) {
    s.resize(kMaxShown);
    // do not cut a utf-8 sequence in half
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0x80) s.pop_back();
    if (!s.empty() && static_cast<unsigned char>(s.back()) >= 0xc0) s.pop_back();
    s += "...";
  }
  return s;
}

TreeNode parse_override_value(std::string_view text, const std::string& source,
                              const std::string& path) {
  std::optional<TreeNode> parsed = parse_yaml(text, source, true, path);
  TreeNode value = parsed ? std::move(*parsed) : TreeNode{};
  value.where = Where{0, true};
  return value;
}

std::string describe(const TreeNode& node) {
  switch (node.kind) {
    case TreeNode::Kind::kNull:
      return "nothing (null)";
    case TreeNode::Kind::kScalar:
      if (parse_number(node)) return shorten(node.text);
      if (!node.plain) return fmt::format("the string '{}'", shorten(node.text));
      return fmt::format("'{}'", shorten(node.text));
    case TreeNode::Kind::kList:
      if (node.items.empty()) return "an empty list";
      return fmt::format("a list of {} item{}", node.items.size(),
                         node.items.size() == 1 ? "" : "s");
    case TreeNode::Kind::kMap:
      return node.entries.empty() ? "an empty map" : "a map";
  }
  return "an unknown value";
}

}  // namespace fuzzyforce::schema
