// scenario loader: document-level errors (YAML, structure) and file-level errors
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "scenario/loader_fixture.hpp"

namespace fuzzyforce::loader_test {
namespace {

// ---- document-level errors -------------------------------------------------------------------

TEST(DocumentErrors, EmptyAndCommentOnly) {
  for (const std::string text : {"", "   \n\n", "# only a comment\n", "---\n", "~\n"}) {
    const std::string error = error_of(text);
    EXPECT_TRUE(one_line(error)) << error;
    EXPECT_EQ(error.rfind("test.yaml:1: expected a map of scenario keys", 0), 0u) << error;
    EXPECT_NE(error.find("found an empty document"), std::string::npos) << error;
  }
}

TEST(DocumentErrors, NotYaml) {
  const std::string error = error_of("name: test\nrobot: [0.6,\n  0.6\nsurface: {\n");
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind("test.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("expected valid YAML, found a syntax error"), std::string::npos) << error;

  const std::string tab = error_of("name: test\nrobot:\n  type: x\n bad: [\n");
  EXPECT_NE(tab.find("expected valid YAML"), std::string::npos) << tab;
  EXPECT_EQ(tab.rfind("test.yaml:4: ", 0), 0u) << tab;
}

TEST(DocumentErrors, TopLevelNotAMap) {
  EXPECT_EQ(error_of("- name\n- robot\n"),
            "test.yaml:1: expected a map of scenario keys (name, robot, surface, ...) at the top "
            "level, found a list of 2 items");
  EXPECT_NE(error_of("just a sentence\n").find("at the top level, found 'just a sentence'"),
            std::string::npos);
  EXPECT_NE(error_of("42\n").find("found 42"), std::string::npos);
}

TEST(DocumentErrors, SeveralDocuments) {
  const std::string error = error_of(kBase + "---\nname: again\n");
  EXPECT_EQ(error, fmt::format("test.yaml:{}: expected one YAML document, found a second one",
                               kAfterBase + 1));
}

TEST(DocumentErrors, DuplicateKeys) {
  const std::string nested =
      error_of(replace_once(kBase, "  damping: 0.0\n", "  damping: 0.0\n  stiffness: 2.0e4\n"));
  EXPECT_EQ(nested,
            "test.yaml:18: contact.stiffness: duplicate key, expected each key once in a map "
            "(first at line 16)");
  const std::string top = error_of(kBase + "name: twice\n");
  EXPECT_EQ(top, fmt::format("test.yaml:{}: name: duplicate key, expected each key once in a map "
                             "(first at line 1)",
                             kAfterBase));
  const std::string flow =
      error_of(replace_once(kBase, "from: 0.5", "from: 0.5\n  nested: {a: 1, a: 2}"));
  const int nested_line = line_at(kBase, kBase.find("from: 0.5")) + 1;
  EXPECT_EQ(
      flow.rfind(fmt::format("test.yaml:{}: metrics.nested.a: duplicate key", nested_line), 0), 0u)
      << flow;
  const std::string in_list =
      error_of(replace_once(kBase, "    magnitude: 2.0\n", "    magnitude: 2.0\n    start: 1.0\n"));
  EXPECT_EQ(in_list.rfind("test.yaml:32: disturbances[0].start: duplicate key", 0), 0u) << in_list;
}

TEST(DocumentErrors, NonScalarKey) {
  const std::string error = error_of(replace_once(kBase, "name: test", "? [a, b]\n: 1\nname: t"));
  EXPECT_EQ(error.rfind("test.yaml:1: expected a key name, found a list of 2 items as a key", 0),
            0u)
      << error;
}

TEST(DocumentErrors, DeepNestingAndRecursiveAliases) {
  const std::string deep = "name: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  std::string error = error_of(deep);
  EXPECT_TRUE(one_line(error)) << error.substr(0, 200);
  EXPECT_EQ(error.rfind("test.yaml:1: ", 0), 0u) << error.substr(0, 200);

  error = error_of("name: &a [*a]\n");
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind("test.yaml:1: ", 0), 0u) << error;

  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  error = error_of(laughs);
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_NE(error.find("expected at most"), std::string::npos) << error;
}

TEST(DocumentErrors, UnknownKeyWithoutCloseMatchHasNoSuggestion) {
  const std::string error = error_of(kBase + "zzzzzz: 1\n");
  EXPECT_EQ(
      error.rfind(
          fmt::format("test.yaml:{}: zzzzzz: unknown key, expected one of name,", kAfterBase), 0),
      0u)
      << error;
  EXPECT_EQ(error.find("did you mean"), std::string::npos) << error;
}

TEST(DocumentErrors, MessageIsOneLineEvenForHostileText) {
  const std::string error = error_of(replace_once(kBase, "name: test", "name: \"a\\nb\""));
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_NE(error.find("control characters"), std::string::npos) << error;
  const std::string key = error_of(kBase + "\"bad\\nkey\": 1\n");
  EXPECT_TRUE(one_line(key)) << key;
  EXPECT_NE(key.find("bad\\nkey: unknown key"), std::string::npos) << key;
}

// ---- file errors -------------------------------------------------------------------------------

TEST(FileErrors, NonexistentPath) {
  const TempDir dir;
  const std::string path = (dir.path() / "nope.yaml").string();
  EXPECT_EQ(file_error_of(path),
            path + ": expected a scenario file, found no such file or directory");
  EXPECT_EQ(file_error_of(""),
            "(empty path): expected a scenario file path, found an empty string");
}

TEST(FileErrors, Directory) {
  const TempDir dir;
  EXPECT_EQ(file_error_of(dir.path().string()),
            dir.path().string() + ": expected a scenario file, found a directory");
}

TEST(FileErrors, EmptyFile) {
  const TempDir dir;
  const std::string path = dir.write("empty.yaml", "");
  const std::string error = file_error_of(path);
  EXPECT_EQ(error.rfind(path + ":1: expected a map of scenario keys", 0), 0u) << error;
}

TEST(FileErrors, TenMegabyteFile) {
  const TempDir dir;
  std::string big = kBase;
  big.reserve(10u << 20);
  while (big.size() < (10u << 20)) big += "# padding padding padding padding padding padding\n";
  const std::string path = dir.write("big.yaml", big);
  const std::string error = file_error_of(path);
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error, path + ": expected a scenario file of at most 1048576 bytes, found " +
                       std::to_string(big.size()) + " bytes");
  EXPECT_NE(error_of(big).find("expected a scenario of at most 1048576 bytes"), std::string::npos);
}

TEST(FileErrors, BinaryGarbage) {
  const TempDir dir;
  std::mt19937 rng(12345);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(rng() & 0xff);
  const std::string path = dir.write("garbage.yaml", garbage);
  const std::string error = file_error_of(path);
  EXPECT_TRUE(one_line(error)) << error;
  EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
  EXPECT_NE(error.find("found binary data (byte 0x"), std::string::npos) << error;

  // a nul byte on line 3
  constexpr char kNul[] = "name: test\nrobot:\n  type: \0x\n";
  const std::string nul = error_of(std::string(kNul, sizeof kNul - 1));
  EXPECT_EQ(nul, "test.yaml:3: expected a YAML text file, found binary data (byte 0x00)");
  // invalid utf-8 on line 2
  EXPECT_EQ(error_of("name: test\nrobot: \xff\xfe\n"),
            "test.yaml:2: expected a UTF-8 text file, found binary data (byte 0xff)");
  // valid utf-8 is fine in a name
  EXPECT_EQ(error_of(replace_once(kBase, "name: test", "name: t\xc3\xa9st")), "(no error)");
}

TEST(FileErrors, RandomInputNeverEscapesAsAnotherException) {
  std::mt19937 rng(7);
  const std::string alphabet = "abcxyz019 .:-[]{},&*!|>'\"#%@`?\n\t";
  for (int round = 0; round < 400; ++round) {
    std::string text;
    const std::size_t n = rng() % 200;
    for (std::size_t i = 0; i < n; ++i) {
      text += round % 2 ? static_cast<char>(rng() & 0xff) : alphabet[rng() % alphabet.size()];
    }
    const std::string error = error_of(text);
    ASSERT_TRUE(one_line(error)) << error;
    ASSERT_EQ(error.rfind("test.yaml", 0), 0u) << error;
  }
}

}  // namespace
}  // namespace fuzzyforce::loader_test
