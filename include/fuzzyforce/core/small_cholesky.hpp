#pragma once
/// \file small_cholesky.hpp
/// Cholesky factorisation and triangular solves for the small symmetric positive definite
/// matrices of the simulation step (the joint-space inertia M, at most kMaxDof x kMaxDof, and
/// the operational-space inverse inertia J M^-1 J^T, at most kMaxTask x kMaxTask), as plain
/// loops over the run-time size. Eigen's LLT on these bounded-dynamic matrices goes through its
/// blocked, cache-oriented kernels (level-3 blocking, a generic panel product), which cost a
/// 7 x 7 factorisation several times its 7^3 / 6 multiply-adds; these loops do only those.
/// noexcept, no heap; the matrices are any Eigen dense types indexed by (i, j).

#include <cmath>

namespace fuzzyforce {

/// A = L L^T in place: L is written into the lower triangle of A (the strict upper triangle is
/// neither read nor written). Returns false, with A partly overwritten, when A is not positive
/// definite to working precision (a pivot that is not > 0, or a non-finite entry).
template <class Mat>
bool cholesky_in_place(Mat& A) noexcept {
  const auto n = A.rows();
  for (decltype(A.rows()) j = 0; j < n; ++j) {
    double pivot = A(j, j);
    for (decltype(A.rows()) k = 0; k < j; ++k) pivot -= A(j, k) * A(j, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double ljj = std::sqrt(pivot);
    const double r = 1.0 / ljj;
    A(j, j) = ljj;
    for (auto i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (decltype(A.rows()) k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s * r;
    }
  }
  return true;
}

/// X := L^-1 X for every column of X, L the lower triangle of `L` (forward substitution, row
/// by row: one reciprocal of each pivot serves every column).
template <class Mat, class Rhs>
void lower_solve_in_place(const Mat& L, Rhs& X) noexcept {
  const auto n = L.rows();
  for (decltype(L.rows()) i = 0; i < n; ++i) {
    const double r = 1.0 / L(i, i);
    for (decltype(X.cols()) c = 0; c < X.cols(); ++c) {
      double s = X(i, c);
      for (decltype(L.rows()) k = 0; k < i; ++k) s -= L(i, k) * X(k, c);
      X(i, c) = s * r;
    }
  }
}

/// X := L^-T X for every column of X, L the lower triangle of `L` (back substitution, row by
/// row from the last).
template <class Mat, class Rhs>
void lower_transpose_solve_in_place(const Mat& L, Rhs& X) noexcept {
  const auto n = L.rows();
  for (auto i = n - 1; i >= 0; --i) {
    const double r = 1.0 / L(i, i);
    for (decltype(X.cols()) c = 0; c < X.cols(); ++c) {
      double s = X(i, c);
      for (auto k = i + 1; k < n; ++k) s -= L(k, i) * X(k, c);
      X(i, c) = s * r;
    }
  }
}

}  // namespace fuzzyforce
