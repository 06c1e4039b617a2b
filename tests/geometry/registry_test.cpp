// The surface registry's built-in rows: the documented kinds in order, each with its space, its
// keys documented where users read them, a builder that gives a surface of the right kind.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/geometry/registry.hpp"

namespace {

using namespace fuzzyforce;

TEST(SurfaceRegistry, BuiltInRowsInOrderWithTheirSpace) {
  const auto& kinds = surface_kinds();
  const std::vector<std::pair<std::string, int>> expected{
      {"circle", 2}, {"line", 2}, {"ellipse", 2}, {"plane", 3},
      {"sphere", 3}, {"cylinder", 3}, {"heightfield", 3}, {"mesh", 3}};
  ASSERT_GE(kinds.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(kinds[i].name, expected[i].first);
    EXPECT_EQ(kinds[i].space, expected[i].second) << kinds[i].name;
    EXPECT_FALSE(kinds[i].doc.empty()) << kinds[i].name;
    EXPECT_TRUE(kinds[i].read && kinds[i].build && kinds[i].describe) << kinds[i].name;
    EXPECT_EQ(find_surface_kind(kinds[i].name), &kinds[i]);
  }
  EXPECT_EQ(surface_kind_list(), "circle, line, ellipse, plane, sphere, cylinder, heightfield or mesh");
}

TEST(SurfaceRegistry, EveryKindAndKeyIsDocumented) {
  std::ifstream in(std::string(FF_SOURCE_DIR) + "/docs/scenario.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty());
  for (const SurfaceKind& k : surface_kinds()) {
    EXPECT_NE(doc.find("`" + k.name + "`"), std::string::npos) << k.name;
    for (const std::string& key : k.keys) {
      EXPECT_NE(doc.find("`" + key + "`"), std::string::npos) << k.name << ": " << key;
    }
  }
}

// the rows build what they describe: the circle of the paper, in the row's space
TEST(SurfaceRegistry, RowsBuildTheirSurface) {
  SurfaceSpec s;
  s.type = "circle";
  s.center = {0.8, -0.4};
  s.radius = 0.3;
  const auto c = make_surface(s);
  EXPECT_EQ(find_surface_kind("circle")->describe(s), "circle, centre (0.8, -0.4), radius 0.3 m");
  s.type = "nope";
  try {
    make_surface(s);
    FAIL() << "an unknown type was built";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "surface.type: expected circle, line, ellipse, plane, sphere, cylinder, heightfield "
              "or mesh, got nope");
  }
  ASSERT_NE(c, nullptr);
  EXPECT_STREQ(c->type_name(), "circle");
  EXPECT_EQ(c->dim(), find_surface_kind("circle")->space);
}

}  // namespace
