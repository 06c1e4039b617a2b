#pragma once
/// \file fixed_size.hpp
/// Compile-time sized views of the bounded-dynamic vectors and matrices of core/types.hpp, for
/// the fixed-size fast paths of the simulation step. One templated expression serves both a
/// small fixed size (the planar 2-link arm: 2 joints, 2 task rows, which Eigen unrolls with no
/// run-time size loop and no generic matrix-vector kernel) and the general case (size
/// Eigen::Dynamic: the object's run-time size), so a fast path is the general code
/// instantiated for that size, not a copy of it.

#include <Eigen/Core>

namespace fuzzyforce {

/// Size of a dimension known at compile time, or Eigen::Dynamic.
inline constexpr int kAnySize = Eigen::Dynamic;

/// v as a vector of compile-time size N (kAnySize: v.size()); for a fixed N, v.size() == N.
template <int N, class V>
auto sized(V& v) noexcept {
  return v.template head<N>(v.size());
}

/// A as a matrix of compile-time size R x C (kAnySize: A's run-time rows or columns); for a
/// fixed size it must be A's.
template <int R, int C, class Mat>
auto sized(Mat& A) noexcept {
  return A.template topLeftCorner<R, C>(A.rows(), A.cols());
}

/// dst = src for vectors of compile-time size N: a fixed N copies N entries (dst is given
/// size N); kAnySize is the ordinary assignment (dst takes src's size).
template <int N, class D, class S>
void assign(D& dst, const S& src) noexcept {
  if constexpr (N == kAnySize) {
    dst = src;
  } else {
    dst.resize(N);
    dst.template head<N>() = src.template head<N>();
  }
}

/// A vector of at most kMax entries whose size is N when N is fixed: the type of a temporary
/// of a sized() expression.
template <int N, int kMax>
using SizedVector = Eigen::Matrix<double, N, 1, Eigen::ColMajor, N == kAnySize ? kMax : N, 1>;

/// A matrix of at most kMaxR x kMaxC entries whose size is R x C where R and C are fixed.
template <int R, int C, int kMaxR, int kMaxC>
using SizedMatrix = Eigen::Matrix<double, R, C, Eigen::ColMajor, R == kAnySize ? kMaxR : R,
                                  C == kAnySize ? kMaxC : C>;

}  // namespace fuzzyforce
