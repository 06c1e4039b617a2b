#include "fuzzyforce/core/error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <vector>

namespace fuzzyforce {
namespace {

ErrorParts parts(std::string source, int line, std::string path, std::string expected,
                 std::string found) {
  ErrorParts p;
  p.source = std::move(source);
  p.line = line;
  p.path = std::move(path);
  p.expected = std::move(expected);
  p.found = std::move(found);
  return p;
}

static_assert(std::is_nothrow_copy_constructible_v<ScenarioError>);
static_assert(std::is_nothrow_copy_constructible_v<SpecError>);

TEST(ScenarioError, FormatsItsPartsIntoTheOneLine) {
  EXPECT_EQ(ScenarioError(parts("s.yaml", 7, "surface.radius", "a number > 0 (m)", "-1")).what(),
            std::string("s.yaml:7: surface.radius: expected a number > 0 (m), found -1"));
  EXPECT_EQ(format_error(parts("s.yaml", 0, "", "a scenario file", "a directory")),
            "s.yaml: expected a scenario file, found a directory");
  EXPECT_EQ(format_error(parts("s.yaml", 3, "", "valid YAML", "a tab")),
            "s.yaml:3: expected valid YAML, found a tab");
  ErrorParts set = parts("s.yaml", 0, "contact.stiffness", "a number > 0 (N/m)", "'x'");
  set.from_set = true;
  EXPECT_EQ(format_error(set),
            "s.yaml: contact.stiffness (from --set): expected a number > 0 (N/m), found 'x'");
  set.line = 9;  // an override has no line
  EXPECT_EQ(format_error(set),
            "s.yaml: contact.stiffness (from --set): expected a number > 0 (N/m), found 'x'");
  ErrorParts detail = parts("s.yaml", 2, "axis", "", "");
  detail.detail = "unknown key, expected one of base, set, axes";
  EXPECT_EQ(detail.message(), "unknown key, expected one of base, set, axes");
  EXPECT_EQ(format_error(detail), "s.yaml:2: axis: unknown key, expected one of base, set, axes");
}

TEST(ScenarioError, EveryPartIsMadeOneLine) {
  EXPECT_EQ(one_line("a\nb\rc\td\x01\x7f\xc3\xa9"), "a\\nb\\rc\\td\\x01\\x7f\xc3\xa9");
  EXPECT_EQ(format_error(parts("dir\n/s.yaml", 1, "name", "a name", "'a\tb'")),
            "dir\\n/s.yaml:1: name: expected a name, found 'a\\tb'");
}

TEST(ScenarioError, KeepsItsPartsAndCopies) {
  const ScenarioError e(parts("s.yaml", 4, "force.max", "a number > 1 (N)", "0"));
  ASSERT_TRUE(e.structured());
  const ScenarioError copy = e;
  EXPECT_EQ(copy.parts().source, "s.yaml");
  EXPECT_EQ(copy.parts().line, 4);
  EXPECT_EQ(copy.parts().path, "force.max");
  EXPECT_EQ(copy.parts().expected, "a number > 1 (N)");
  EXPECT_EQ(copy.parts().found, "0");
  EXPECT_EQ(copy.parts().kind, ErrorKind::kValue);
  EXPECT_STREQ(copy.what(), e.what());
}

TEST(ScenarioError, AWholeMessageIsKeptAsIs) {
  const ScenarioError e("run.yaml: approach: the start is out of reach\n(sic)");
  EXPECT_FALSE(e.structured());
  EXPECT_STREQ(e.what(), "run.yaml: approach: the start is out of reach\n(sic)");
  EXPECT_EQ(e.parts().detail, e.what());
  EXPECT_TRUE(e.parts().source.empty());
  EXPECT_TRUE(e.parts().path.empty());
}

TEST(SpecError, IsTheBuildersInvalidArgumentWithItsSubjectApart) {
  const SpecError e("make_mesh", "expected a watertight mesh, found 3 open edges");
  const std::invalid_argument& base = e;
  EXPECT_STREQ(base.what(), "make_mesh: expected a watertight mesh, found 3 open edges");
  EXPECT_EQ(e.subject(), "make_mesh");
  EXPECT_EQ(e.message(), "expected a watertight mesh, found 3 open edges");

  const SpecError file(parts("arm.urdf", 0, "robot.tip", "one of the URDF's links (a, b)", "'c'"));
  EXPECT_STREQ(file.what(), "arm.urdf: robot.tip: expected one of the URDF's links (a, b), found 'c'");
  EXPECT_EQ(file.subject(), "robot.tip");
  EXPECT_EQ(file.parts().source, "arm.urdf");
  EXPECT_EQ(file.parts().found, "'c'");
  EXPECT_STREQ(SpecError(parts("arm.urdf", 0, "", "a URDF", "text")).what(),
               "arm.urdf: expected a URDF, found text");
}

}  // namespace
}  // namespace fuzzyforce
