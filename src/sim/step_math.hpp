#pragma once
// Small numerical helpers of the simulation step (src/sim/simulator.cpp): M^-1 b with the
// mass matrix of an evaluation, and the bit equality of two states.

#include <cstring>

#include "fuzzyforce/core/small_cholesky.hpp"
#include "fuzzyforce/core/types.hpp"

namespace fuzzyforce::detail {

// x = M^-1 b for a 2x2 symmetric positive definite M (checked in evaluate): Cramer's rule;
// x may alias b
template <class Vec>
inline void cramer_2x2(const MatrixQ& M, double b0, double b1, Vec& x) noexcept {
  const double m00 = M(0, 0), m01 = M(0, 1), m11 = M(1, 1);
  const double det = m00 * m11 - m01 * m01;
  x[0] = (m11 * b0 - m01 * b1) / det;
  x[1] = (m00 * b1 - m01 * b0) / det;
}

// b := M^-1 b: Cramer's rule for 2 joints, else the Cholesky factor L of M (lower triangle)
inline void solve_mass(const MatrixQ& M, const MatrixQ& factor, VectorQ& b) noexcept {
  if (b.size() == 2) {
    cramer_2x2(M, b[0], b[1], b);
    return;
  }
  lower_solve_in_place(factor, b);
  lower_transpose_solve_in_place(factor, b);
}

// a and b hold the same doubles, bit for bit (so that a model evaluated at one is the model at
// the other)
inline bool same_bits(const VectorQ& a, const VectorQ& b) noexcept {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

}  // namespace fuzzyforce::detail
