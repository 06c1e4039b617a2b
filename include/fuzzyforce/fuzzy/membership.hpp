#pragma once
/// \file membership.hpp
/// Membership functions of the paper's linguistic terms (Huang, Ge, Lee 2003, eq. 13-17).
///
/// All functions are noexcept, allocate nothing and never overflow: for every finite argument
/// the result is a finite number in [0, 1]; +-inf give the limits 0 or 1.
///
/// NaN policy: a NaN argument (or a NaN produced inside, e.g. 0 * inf) gives membership 0, never
/// NaN. A NaN sensor value therefore fires no rule through that input; the rule engine reports
/// it (EvalResult::nan_input) and, when no rule fires at all, falls back to the medium centres.

#include <cmath>

namespace fuzzyforce::fuzzy {

/// Logistic function 1 / (1 + exp(-z)), in the overflow-free form: exp is only ever taken of
/// -|z|. Returns 0 for NaN, 1 for +inf and 0 for -inf.
[[nodiscard]] inline double logistic(double z) noexcept {
  if (std::isnan(z)) return 0.0;
  if (z >= 0.0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

/// Membership of "positive", eq. 13: mu_positive(x) = 1 / (1 + exp(-k_p x)).
/// \param x the crisp input (n^T de_r, n^T e_r, s or a force difference)
/// \param k_p slope, > 0 for a proper membership function; larger k_p switches harder
/// \return a value in [0, 1]; 0 when x or k_p x is NaN (e.g. k_p = 0 and x = inf)
[[nodiscard]] inline double positive(double x, double k_p) noexcept { return logistic(k_p * x); }

/// Membership of "negative", eq. 14: mu_negative(x) = 1 / (1 + exp(k_n x)).
/// For k_n = k_p, positive(x, k) + negative(x, k) = 1 up to rounding.
/// \return a value in [0, 1]; 0 when x or k_n x is NaN
[[nodiscard]] inline double negative(double x, double k_n) noexcept { return logistic(-(k_n * x)); }

/// Membership of an output term, eq. 15-17: mu(y) = exp(-k (y - c)^2), with c = d_b, d_s or
/// d_med and k = k_b, k_s or k_med. Computed as exp(-(sqrt(k) (y - c))^2) so that a huge
/// (y - c) or a tiny k cannot overflow the square.
/// \param y the output value (d_m or k_m)
/// \param c centre of the term
/// \param k width parameter, >= 0
/// \return a value in [0, 1]; 0 when y, c or k is NaN, when k < 0, or for inf - inf
[[nodiscard]] inline double gaussian(double y, double c, double k) noexcept {
  if (!(k >= 0.0)) return 0.0;
  const double t = std::sqrt(k) * (y - c);
  if (std::isnan(t)) return 0.0;
  return std::exp(-(t * t));
}

}  // namespace fuzzyforce::fuzzy
