// the loader's errors keep their parts (ScenarioError::parts): where (file, line or --set), the
// key path, what was expected and what was found, and the kind of fault; what() is their line
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

const std::string kDir = std::string(FF_SOURCE_DIR) + "/scenarios/";

std::string text_of(const std::string& name) {
  std::ifstream in(kDir + name);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// the error of loading `text` (as kDir/NAME, so relative files resolve) with `sets`
ScenarioError rejection(const std::string& text, const std::string& name,
                        const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  try {
    load_scenario_from_string(text, kDir + name, overrides);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded";
  return ScenarioError("");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// the 1-based line of the first `what` in `text`
int line_of(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(LoaderErrorParts, AValueOfTheFile) {
  const std::string text = replaced(text_of("huang2003-fuzzy.yaml"), "radius: 0.3", "radius: -2");
  const ScenarioError e = rejection(text, "x.yaml");
  ASSERT_TRUE(e.structured());
  const ErrorParts& p = e.parts();
  EXPECT_EQ(p.source, kDir + "x.yaml");
  EXPECT_EQ(p.line, line_of(text, "radius: -2"));
  EXPECT_FALSE(p.from_set);
  EXPECT_EQ(p.path, "surface.radius");
  EXPECT_EQ(p.expected, "a number > 0 (m)");
  EXPECT_EQ(p.found, "-2");
  EXPECT_EQ(p.kind, ErrorKind::kValue);
  EXPECT_EQ(std::string(e.what()), kDir + "x.yaml:" + std::to_string(p.line) +
                                       ": surface.radius: expected a number > 0 (m), found -2");
}

TEST(LoaderErrorParts, AValueFromSet) {
  const ScenarioError e =
      rejection(text_of("huang2003-fuzzy.yaml"), "x.yaml", {"contact.stiffness=soft"});
  const ErrorParts& p = e.parts();
  EXPECT_TRUE(p.from_set);
  EXPECT_EQ(p.line, 0);
  EXPECT_EQ(p.path, "contact.stiffness");
  EXPECT_EQ(p.found, "'soft'");
  EXPECT_EQ(std::string(e.what()), kDir + "x.yaml: contact.stiffness (from --set): expected " +
                                       p.expected + ", found 'soft'");
}

TEST(LoaderErrorParts, UnknownKeysAndKeysOfAnotherVariant) {
  const std::string base = text_of("huang2003-fuzzy.yaml");
  const ScenarioError unknown = rejection(replaced(base, "radius: 0.3", "radios: 0.3"), "x.yaml");
  EXPECT_EQ(unknown.parts().path, "surface.radios");
  EXPECT_EQ(unknown.parts().kind, ErrorKind::kUnknownKey);
  EXPECT_TRUE(unknown.parts().expected.empty());
  EXPECT_EQ(unknown.parts().detail.rfind("unknown key, expected one of ", 0), 0u);
  const ScenarioError other =
      rejection(base, "x.yaml", {"surface.type=line", "surface.point=[0, 0]",
                                 "surface.normal=[0, 1]"});
  EXPECT_EQ(other.parts().kind, ErrorKind::kOtherVariantKey) << other.what();
  EXPECT_NE(std::string(other.what()).find("applies to"), std::string::npos) << other.what();
}

TEST(LoaderErrorParts, ASurfaceFilesProblemIsAtItsFileKey) {
  // a file that is no CSV grid: the reader's message, naming the file and its line
  const std::string text = replaced(text_of("panda-heightfield-raster.yaml"),
                                    "../workpieces/plate.csv", "../robots/../robots/panda.urdf");
  const ScenarioError e = rejection(text, "x.yaml");
  const ErrorParts& p = e.parts();
  EXPECT_EQ(p.path, "surface.file");
  EXPECT_EQ(p.line, line_of(text, "../robots/../robots/panda.urdf"));
  EXPECT_TRUE(p.expected.empty());
  EXPECT_NE(p.detail.find("panda.urdf:1: column 1: expected a finite number"), std::string::npos)
      << e.what();
}

TEST(LoaderErrorParts, AChainProblemIsAtItsRobotKey) {
  const std::string text =
      replaced(text_of("panda-plane-circle.yaml"), "tip: panda_link8", "tip: panda_link99");
  const ScenarioError e = rejection(text, "x.yaml");
  const ErrorParts& p = e.parts();
  EXPECT_EQ(p.path, "robot.tip");
  EXPECT_EQ(p.line, line_of(text, "tip: panda_link99"));
  EXPECT_EQ(p.expected.rfind("one of the URDF's links (", 0), 0u) << e.what();
  EXPECT_EQ(p.found, "'panda_link99'");
  // a file urdfdom cannot parse: robot.file's, in parts, the file named after what was found
  const ScenarioError file = rejection(replaced(text_of("panda-plane-circle.yaml"),
                                                "file: ../robots/panda.urdf",
                                                "file: ../robots/README.md"),
                                       "x.yaml");
  EXPECT_EQ(file.parts().path, "robot.file") << file.what();
  EXPECT_EQ(file.parts().expected, "a URDF robot description");
  EXPECT_EQ(file.parts().found,
            "text urdfdom cannot parse (urdfdom: Error document empty.) in '" +
                std::string(FF_SOURCE_DIR) + "/robots/README.md'");
}

}  // namespace
}  // namespace fuzzyforce
