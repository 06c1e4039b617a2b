#pragma once
/// \file signals.hpp
/// The signals a fuzzy rule base of the paper reads (Huang, Ge, Lee 2003, Section 3), by the
/// names a scenario file uses for them. With e = r_d - r, n the contact normal, f_m = n^T f:
///
///   n_de = n^T e_dot                      normal velocity error (Rule Set 1)
///   n_e  = n^T e                          normal position error (Rule Set 1)
///   s    = n^T e_dot + lambda n^T e       eq. 18 (Rule Set 2)
///   A    = e_fm - e_fmax = f_min - f_m    positive: the force is below f_min (eq. 11-12)
///   B    = e_fm - e_fmin = f_max - f_m    negative: the force is above f_max (eq. 11-12)

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fuzzyforce::fuzzy {

/// One input signal of a rule base.
enum class Signal : std::uint8_t {
  kNormalVelocityError,  ///< "n_de"
  kNormalPositionError,  ///< "n_e"
  kSlidingVariable,      ///< "s", eq. 18
  kForceBelowMin,        ///< "A"
  kForceAboveMax,        ///< "B"
};

/// Number of signals.
inline constexpr std::size_t kNumSignals = 5;

/// Scenario names of the signals, in enum order.
inline constexpr std::array<std::string_view, kNumSignals> kSignalNames = {"n_de", "n_e", "s", "A",
                                                                           "B"};

/// Scenario name of a signal.
[[nodiscard]] constexpr std::string_view to_string(Signal s) noexcept {
  return kSignalNames[static_cast<std::size_t>(s)];
}

/// The signal with this scenario name, or nullopt.
[[nodiscard]] constexpr std::optional<Signal> parse_signal(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kNumSignals; ++i) {
    if (kSignalNames[i] == name) return static_cast<Signal>(i);
  }
  return std::nullopt;
}

/// The values of every signal at one update, indexed by Signal.
using SignalValues = std::array<double, kNumSignals>;

/// The value of one signal.
[[nodiscard]] constexpr double value(const SignalValues& v, Signal s) noexcept {
  return v[static_cast<std::size_t>(s)];
}

/// Computes every signal from the normal errors and the force, in the paper's form (eq. 11-12,
/// 18): A = e_fm - e_fmax and B = e_fm - e_fmin with e_fm = f_dm - f_m, e_fmax = f_dm - f_min,
/// e_fmin = f_dm - f_max (equal to f_min - f_m and f_max - f_m up to rounding; every controller
/// computes them this one way, so a rule base declared in a scenario reproduces a built-in one
/// bit for bit).
/// \param n_de n^T e_dot, m/s
/// \param n_e n^T e, m
/// \param lambda lambda of eq. 18, 1/s
/// \param f_m measured normal force n^T f, N
/// \param f_dm desired normal force, N
/// \param f_min lower force bound, N
/// \param f_max upper force bound, N
[[nodiscard]] constexpr SignalValues signal_values(double n_de, double n_e, double lambda,
                                                   double f_m, double f_dm, double f_min,
                                                   double f_max) noexcept {
  const double e_fm = f_dm - f_m;
  const double e_fmin = f_dm - f_max;
  const double e_fmax = f_dm - f_min;
  SignalValues v{};
  v[static_cast<std::size_t>(Signal::kNormalVelocityError)] = n_de;
  v[static_cast<std::size_t>(Signal::kNormalPositionError)] = n_e;
  v[static_cast<std::size_t>(Signal::kSlidingVariable)] = n_de + lambda * n_e;
  v[static_cast<std::size_t>(Signal::kForceBelowMin)] = e_fm - e_fmax;
  v[static_cast<std::size_t>(Signal::kForceAboveMax)] = e_fm - e_fmin;
  return v;
}

}  // namespace fuzzyforce::fuzzy
