#include <gtest/gtest.h>

#include "fuzzyforce/report/markdown.hpp"
#include "fuzzyforce/report/reproduce.hpp"

namespace fuzzyforce {
namespace {

Metrics healthy() {
  Metrics m;
  m.min_normal_force_N = 6.0;
  m.min_normal_force_after_disturbance_N = 6.0;
  m.rms_force_error_N = 0.3;
  m.rms_position_error_m = 1e-3;
  m.max_abs_torque_Nm = 9.0;
  m.dm_min = m.dm_max = 15.0;
  return m;
}

TEST(JudgeClaims, EachCriterionTurnsOnItsOwnNumber) {
  FuzzySpec f;  // d_s = 5, d_b = 25: 10 % of the interval is 2 N s/m
  Metrics imp = healthy(), fz = healthy();
  auto col = judge_claims("x", imp, fz, f);
  ASSERT_EQ(col.cells.size(), 5u);
  EXPECT_FALSE(col.cells[0].holds);  // impedance never dropped to 0
  EXPECT_TRUE(col.cells[1].holds);   // fuzzy stayed positive
  EXPECT_FALSE(col.cells[2].holds);  // equal errors are not "better"
  EXPECT_TRUE(col.cells[3].holds);
  EXPECT_FALSE(col.cells[4].holds);

  imp.min_normal_force_after_disturbance_N = 0.0;
  fz.contact_lost_s = 1e-4;
  fz.rms_force_error_N = 0.2;
  fz.rms_position_error_m = 0.5e-3;
  fz.max_abs_torque_Nm = 18.5;
  fz.dm_min = 14.0;
  fz.dm_max = 16.0;
  col = judge_claims("x", imp, fz, f);
  EXPECT_TRUE(col.cells[0].holds);
  EXPECT_FALSE(col.cells[1].holds);
  EXPECT_TRUE(col.cells[2].holds);
  EXPECT_FALSE(col.cells[3].holds);  // more than twice the impedance peak
  EXPECT_TRUE(col.cells[4].holds);   // exactly 10 %
  EXPECT_NE(col.cells[0].evidence.find("0 N"), std::string::npos);
}

TEST(JudgeClaims, AFailedRunHoldsNoContactClaim) {
  Metrics imp = healthy(), fz = healthy();
  imp.ok = fz.ok = false;
  imp.min_normal_force_after_disturbance_N = -1.0;
  const auto col = judge_claims("x", imp, fz, FuzzySpec{});
  EXPECT_FALSE(col.cells[0].holds);
  EXPECT_FALSE(col.cells[1].holds);
}

TEST(FormatMargin, SaysWhatTheBracketMeans) {
  MarginResult r;
  r.opens_without_disturbance = true;
  EXPECT_EQ(format_margin(r), "0 (opens without disturbance)");
  r = MarginResult{};
  r.low = 4096;
  EXPECT_EQ(format_margin(r), "> 4096");
  r = MarginResult{};
  r.bracketed = true;
  r.margin = 9.4375;
  EXPECT_EQ(format_margin(r), "9.438");
}

}  // namespace
}  // namespace fuzzyforce
