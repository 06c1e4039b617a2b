#include "fuzzyforce/core/small_cholesky.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "fuzzyforce/core/fixed_size.hpp"
#include "fuzzyforce/core/types.hpp"

namespace fuzzyforce {
namespace {

// a random symmetric positive definite n x n matrix with condition number about `cond`
MatrixQ random_spd(int n, double cond, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  MatrixQ A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  // an orthogonal Q from the QR of A, eigenvalues spread log-uniformly over [1, cond]
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr{Eigen::MatrixXd(A)};
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = std::pow(cond, n > 1 ? double(i) / (n - 1) : 0.0);
  return Q * lambda.asDiagonal() * Q.transpose();
}

// the factor reproduces A and is lower triangular, and the two triangular solves give M^-1 b,
// for every size 1..kMaxDof, in the bounded-dynamic and the fixed-size types alike
TEST(SmallCholesky, FactorAndSolvesMatchTheDefinitionForEverySize) {
  std::mt19937_64 rng(7);
  for (int n = 1; n <= kMaxDof; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const MatrixQ A = random_spd(n, 1e4, rng);
      MatrixQ L = A;
      // poison the strict upper triangle: it must be neither read nor needed
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) L(i, j) = std::numeric_limits<double>::quiet_NaN();
      ASSERT_TRUE(cholesky_in_place(L)) << n;
      const MatrixQ Lower = L.triangularView<Eigen::Lower>();
      EXPECT_LT((Lower * Lower.transpose() - A).norm(), 1e-13 * A.norm()) << n;
      for (int i = 0; i < n; ++i) EXPECT_GT(L(i, i), 0.0);

      MatrixQX B = MatrixQX::Random(n, std::min(n, kMaxTask));
      const Eigen::MatrixXd expected = Eigen::LLT<Eigen::MatrixXd>(A).solve(Eigen::MatrixXd(B));
      MatrixQX X = B;
      lower_solve_in_place(L, X);
      // the half-way point is L^-1 B
      EXPECT_LT((Lower * X - B).norm(), 1e-12 * (1.0 + B.norm())) << n;
      lower_transpose_solve_in_place(L, X);
      EXPECT_LT((X - expected).norm(), 1e-9 * (1.0 + expected.norm())) << n;
      EXPECT_LT((A * X - B).norm(), 1e-10 * (1.0 + B.norm())) << n;
    }
  }
  // a compile-time size runs the same loops
  Eigen::Matrix<double, 7, 7> F = random_spd(7, 1e3, rng);
  const Eigen::Matrix<double, 7, 7> A7 = F;
  ASSERT_TRUE(cholesky_in_place(F));
  Eigen::Matrix<double, 7, 1> b = Eigen::Matrix<double, 7, 1>::Random(), x = b;
  lower_solve_in_place(F, x);
  lower_transpose_solve_in_place(F, x);
  EXPECT_LT((A7 * x - b).norm(), 1e-11 * (1.0 + b.norm()));
}

// not positive definite (an eigenvalue <= 0, or a NaN) is refused, never a NaN factor
TEST(SmallCholesky, RefusesWhatIsNotPositiveDefinite) {
  std::mt19937_64 rng(11);
  for (int n = 1; n <= kMaxDof; ++n) {
    MatrixQ A = random_spd(n, 10.0, rng);
    // make one eigenvalue negative: A - 2 lambda_max v v^T
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(A)};
    const Eigen::VectorXd v = es.eigenvectors().col(n - 1);
    MatrixQ indefinite = A - 2.0 * es.eigenvalues()[n - 1] * v * v.transpose();
    EXPECT_FALSE(cholesky_in_place(indefinite)) << n;
    MatrixQ singular = MatrixQ::Zero(n, n);
    EXPECT_FALSE(cholesky_in_place(singular)) << n;
    MatrixQ nan = A;
    nan(n - 1, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(cholesky_in_place(nan)) << n;
  }
}

}  // namespace
}  // namespace fuzzyforce
