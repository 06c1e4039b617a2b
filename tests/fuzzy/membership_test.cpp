#include "fuzzyforce/fuzzy/membership.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace fuzzyforce::fuzzy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr double kTiny = std::numeric_limits<double>::min();
constexpr double kEps = std::numeric_limits<double>::epsilon();

// reference logistic in long double, accurate where exp(-z) is representable
double logistic_ref(double z) {
  const long double e = std::exp(-static_cast<long double>(z));
  return static_cast<double>(1.0L / (1.0L + e));
}

struct Case {
  double x;
  double k;
  double expected;
  double rel_tol;  // 0 means exact
};

void expect_case(double got, const Case& c) {
  EXPECT_TRUE(std::isfinite(got)) << "x=" << c.x << " k=" << c.k;
  EXPECT_GE(got, 0.0);
  EXPECT_LE(got, 1.0);
  if (c.rel_tol == 0.0) {
    EXPECT_EQ(got, c.expected) << "x=" << c.x << " k=" << c.k;
  } else {
    EXPECT_NEAR(got, c.expected, c.rel_tol * std::abs(c.expected)) << "x=" << c.x << " k=" << c.k;
  }
}

TEST(Membership, PositiveTable) {
  const std::vector<Case> cases = {
      {0.0, 1.0, 0.5, 0.0},
      {-0.0, 1.0, 0.5, 0.0},
      {1.0, 1.0, 0.7310585786300049, 1e-15},
      {-1.0, 1.0, 0.2689414213699951, 1e-15},
      {2.0, 0.5, 0.7310585786300049, 1e-15},
      {-50.0, 1.0, std::exp(-50.0) / (1.0 + std::exp(-50.0)), 1e-14},
      {-700.0, 1.0, std::exp(-700.0), 1e-13},
      {-800.0, 1.0, 0.0, 0.0},
      {40.0, 1.0, 1.0, 0.0},
      {1e300, 1.0, 1.0, 0.0},
      {-1e300, 1.0, 0.0, 0.0},
      {1e300, 1e300, 1.0, 0.0},   // k x overflows to +inf
      {-1e300, 1e300, 0.0, 0.0},  // k x overflows to -inf
      {kInf, 1.0, 1.0, 0.0},
      {-kInf, 1.0, 0.0, 0.0},
      {kInf, 1e-300, 1.0, 0.0},
      {kDenorm, 1.0, 0.5, 0.0},
      {-kDenorm, 1.0, 0.5, 0.0},
      {kTiny, 1e300, logistic_ref(kTiny * 1e300), 1e-15},
      {5.0, 0.0, 0.5, 0.0},   // k = 0: constant 1/2 for finite x
      {kNaN, 1.0, 0.0, 0.0},  // nan policy: membership 0
      {kInf, 0.0, 0.0, 0.0},  // 0 * inf is nan: membership 0
      {1.0, kNaN, 0.0, 0.0},
  };
  for (const Case& c : cases) expect_case(positive(c.x, c.k), c);
}

TEST(Membership, NegativeTable) {
  const std::vector<Case> cases = {
      {0.0, 1.0, 0.5, 0.0},
      {1.0, 1.0, 0.2689414213699951, 1e-15},
      {-1.0, 1.0, 0.7310585786300049, 1e-15},
      {700.0, 1.0, std::exp(-700.0), 1e-13},
      {800.0, 1.0, 0.0, 0.0},
      {1e300, 1.0, 0.0, 0.0},
      {-1e300, 1.0, 1.0, 0.0},
      {1e300, 1e300, 0.0, 0.0},
      {-1e300, 1e300, 1.0, 0.0},
      {kInf, 1.0, 0.0, 0.0},
      {-kInf, 1.0, 1.0, 0.0},
      {kDenorm, 1.0, 0.5, 0.0},
      {kNaN, 1.0, 0.0, 0.0},
      {-kInf, 0.0, 0.0, 0.0},
  };
  for (const Case& c : cases) expect_case(negative(c.x, c.k), c);
}

TEST(Membership, MatchesLongDoubleReferenceOverModerateRange) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> z_dist(-30.0, 30.0);
  std::uniform_real_distribution<double> log_k(-3.0, 3.0);
  for (int n = 0; n < 20000; ++n) {
    const double k = std::pow(10.0, log_k(rng));
    const double x = z_dist(rng) / k;
    EXPECT_NEAR(positive(x, k), logistic_ref(k * x), 4 * kEps * logistic_ref(k * x));
    EXPECT_NEAR(negative(x, k), logistic_ref(-(k * x)), 4 * kEps * logistic_ref(-(k * x)));
  }
}

TEST(Membership, PositivePlusNegativeIsOne) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_mag(-320.0, 300.0);
  std::uniform_real_distribution<double> log_k(-6.0, 6.0);
  std::bernoulli_distribution sign(0.5);
  for (int n = 0; n < 100000; ++n) {
    const double x = (sign(rng) ? 1.0 : -1.0) * std::pow(10.0, log_mag(rng));
    const double k = std::pow(10.0, log_k(rng));
    const double sum = positive(x, k) + negative(x, k);
    ASSERT_NEAR(sum, 1.0, 2 * kEps) << "x=" << x << " k=" << k;
  }
  for (double x : {0.0, kDenorm, -kDenorm, 1e300, -1e300, kInf, -kInf}) {
    EXPECT_NEAR(positive(x, 1.0) + negative(x, 1.0), 1.0, 2 * kEps) << x;
  }
}

TEST(Membership, NegativeIsMirroredPositive) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x_dist(-1e3, 1e3);
  for (int n = 0; n < 10000; ++n) {
    const double x = x_dist(rng);
    EXPECT_EQ(negative(x, 2.5), positive(-x, 2.5));
  }
}

TEST(Membership, PositiveIsMonotone) {
  double prev = positive(-kInf, 1.0);
  for (double x = -800.0; x <= 800.0; x += 0.37) {
    const double m = positive(x, 1.0);
    ASSERT_GE(m, prev) << x;
    prev = m;
  }
  EXPECT_GE(positive(kInf, 1.0), prev);
}

TEST(Membership, StableFormKeepsSubnormalTail) {
  // the naive 1 / (1 + exp(-z)) is exactly 0 once exp(-z) overflows (z < -709.8)
  const double m = positive(-740.0, 1.0);
  EXPECT_GT(m, 0.0);
  EXPECT_LT(m, kTiny);
}

TEST(Gaussian, Table) {
  const double c = 15.0;
  EXPECT_EQ(gaussian(c, c, 1.0), 1.0);
  EXPECT_NEAR(gaussian(c + 1.0, c, 1.0), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(gaussian(c - 2.0, c, 0.25), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(gaussian(c + 3.0, c, 0.1), std::exp(-0.9), 1e-15);
  EXPECT_EQ(gaussian(c + 40.0, c, 1.0), 0.0);
  EXPECT_EQ(gaussian(1e300, -1e300, 1.0), 0.0);  // y - c overflows to inf
  EXPECT_EQ(gaussian(1e200, 0.0, 1e200), 0.0);
  EXPECT_EQ(gaussian(kInf, c, 1.0), 0.0);
  EXPECT_EQ(gaussian(-kInf, c, 1.0), 0.0);
  EXPECT_EQ(gaussian(kDenorm, 0.0, 1.0), 1.0);
  EXPECT_EQ(gaussian(7.0, c, 0.0), 1.0);   // k = 0: flat
  EXPECT_EQ(gaussian(kNaN, c, 1.0), 0.0);  // nan policy
  EXPECT_EQ(gaussian(c, kNaN, 1.0), 0.0);
  EXPECT_EQ(gaussian(c, c, kNaN), 0.0);
  EXPECT_EQ(gaussian(c, c, -1.0), 0.0);       // not a membership function
  EXPECT_EQ(gaussian(kInf, kInf, 1.0), 0.0);  // inf - inf
  EXPECT_EQ(gaussian(kInf, c, 0.0), 0.0);     // 0 * inf
}

TEST(Gaussian, NoOverflowInTheSquare) {
  // k (y - c)^2 = 1 with (y - c)^2 = 1e310 > DBL_MAX: the naive form gives exp(-inf) = 0
  EXPECT_NEAR(gaussian(1e155, 0.0, 1e-310), std::exp(-1.0), 1e-9);
  // tiny offset, huge k
  EXPECT_NEAR(gaussian(1e-150, 0.0, 1e300), std::exp(-1.0), 1e-14);
}

TEST(Gaussian, SymmetricAndBounded) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d_dist(-10.0, 10.0);
  std::uniform_real_distribution<double> log_k(-4.0, 4.0);
  for (int n = 0; n < 10000; ++n) {
    const double d = d_dist(rng);
    const double k = std::pow(10.0, log_k(rng));
    const double g = gaussian(5.0 + d, 5.0, k);
    EXPECT_NEAR(g, gaussian(5.0 - d, 5.0, k), 1e-15);
    EXPECT_GE(g, 0.0);
    EXPECT_LE(g, 1.0);
    EXPECT_NEAR(g, std::exp(-k * d * d), 1e-13);
  }
}

TEST(Membership, IsNoexcept) {
  static_assert(noexcept(positive(1.0, 1.0)));
  static_assert(noexcept(negative(1.0, 1.0)));
  static_assert(noexcept(gaussian(1.0, 1.0, 1.0)));
  static_assert(noexcept(logistic(1.0)));
}

}  // namespace
}  // namespace fuzzyforce::fuzzy
