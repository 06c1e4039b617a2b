#pragma once
/// \file random.hpp
/// The random numbers of a sweep: a SplitMix64 stream (Steele, Lea, Flood 2014) and the three
/// draw distributions, written out here rather than taken from <random> so that a sweep file
/// gives the same values with any standard library.

#include <cstdint>

namespace fuzzyforce {

/// SplitMix64: a 64-bit state advanced by the golden-ratio increment and hashed on output.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  /// The next 64 random bits.
  std::uint64_t next() noexcept;
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() noexcept;
  /// Uniform in (0, 1] (never 0, so log() of it is finite).
  double uniform01_open_low() noexcept;

 private:
  std::uint64_t state_;
};

/// The seed of sample `sample` of a sweep seeded with `sweep_seed`: the first output of a
/// SplitMix64 stream started at a hash of both, so nearby samples get unrelated streams.
std::uint64_t sample_seed(std::uint64_t sweep_seed, std::uint64_t sample) noexcept;

/// Uniform on [a, b): a + (b - a) u.
double draw_uniform(SplitMix64& rng, double a, double b) noexcept;
/// Normal with mean `mean` and standard deviation `sd`, by Box-Muller (two uniforms per draw,
/// no value cached between draws, so every draw consumes the same amount of the stream).
double draw_normal(SplitMix64& rng, double mean, double sd) noexcept;
/// Log-uniform on [a, b), 0 < a < b: exp(U(log a, log b)).
double draw_log_uniform(SplitMix64& rng, double a, double b) noexcept;

}  // namespace fuzzyforce
