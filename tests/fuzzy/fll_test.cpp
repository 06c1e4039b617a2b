#include "fuzzyforce/fuzzy/fll.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/fuzzy/rule_sets.hpp"

namespace fuzzyforce::fuzzy {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool has_line(const std::vector<std::string>& lines, const std::string& wanted) {
  for (const std::string& l : lines) {
    if (l == wanted) return true;
  }
  return false;
}

int count_prefix(const std::vector<std::string>& lines, const std::string& prefix) {
  int n = 0;
  for (const std::string& l : lines) n += l.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

TEST(Fll, RuleSet2Text) {
  RuleSetParams p;
  p.k_p = 2.0;
  p.k_n = 0.5;
  const auto lines = lines_of(to_fll(make_rule_set_2(p), "rule_set_2"));
  EXPECT_EQ(lines.front(), "Engine: rule_set_2");
  EXPECT_EQ(count_prefix(lines, "InputVariable: "), 3);
  EXPECT_EQ(count_prefix(lines, "OutputVariable: "), 1);
  EXPECT_EQ(count_prefix(lines, "  rule: "), 5);
  EXPECT_TRUE(has_line(lines, "InputVariable: s"));
  EXPECT_TRUE(has_line(lines, "  range: -1000000000 1000000000"));
  EXPECT_TRUE(has_line(lines, "  lock-range: false"));
  EXPECT_TRUE(has_line(lines, "  term: positive Sigmoid 0 2"));
  EXPECT_TRUE(has_line(lines, "  term: negative Sigmoid 0 -0.5"));
  EXPECT_TRUE(has_line(lines, "  defuzzifier: WeightedAverage TakagiSugeno"));
  EXPECT_TRUE(has_line(lines, "  default: 15"));
  EXPECT_TRUE(has_line(lines, "  term: small Constant 5"));
  EXPECT_TRUE(has_line(lines, "  term: medium Constant 15"));
  EXPECT_TRUE(has_line(lines, "  term: big Constant 25"));
  EXPECT_TRUE(has_line(lines, "  conjunction: AlgebraicProduct"));
  EXPECT_TRUE(has_line(lines, "  rule: if s is positive and A is positive then d_m is small"));
  EXPECT_TRUE(has_line(lines, "  rule: if s is positive and B is negative then d_m is big"));
  EXPECT_TRUE(has_line(lines, "  rule: if s is negative and A is positive then d_m is big"));
  EXPECT_TRUE(has_line(lines, "  rule: if s is negative and B is negative then d_m is small"));
  EXPECT_TRUE(has_line(lines, "  rule: if A is negative and B is positive then d_m is medium"));
}

TEST(Fll, RuleSet1HasTwoConsequentsPerRule) {
  const auto lines = lines_of(to_fll(make_rule_set_1(), "rs1"));
  EXPECT_EQ(count_prefix(lines, "  rule: "), 9);
  EXPECT_TRUE(has_line(lines,
                       "  rule: if n_de is positive and n_e is negative and A is positive then "
                       "d_m is small and k_m is big"));
  EXPECT_TRUE(has_line(lines,
                       "  rule: if A is negative and B is positive then d_m is medium and "
                       "k_m is medium"));
  EXPECT_TRUE(has_line(lines, "  term: big Constant 125"));
}

TEST(Fll, NumbersRoundTripAndNameIsSanitised) {
  RuleSetParams p;
  p.d_small = 0.1;
  p.k_p = 1.0 / 3.0;
  const std::string fll = to_fll(make_rule_set_2(p), "a#b\nc");
  EXPECT_EQ(lines_of(fll).front(), "Engine: a_b_c");
  EXPECT_NE(fll.find("term: small Constant 0.1\n"), std::string::npos);
  EXPECT_NE(fll.find("term: positive Sigmoid 0 0.3333333333333333\n"), std::string::npos);
}

}  // namespace
}  // namespace fuzzyforce::fuzzy
