// seeded random numbers of a sweep
#include "fuzzyforce/sweep/random.hpp"

#include <cmath>
#include <numbers>

namespace fuzzyforce {

namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
constexpr double kTwoPow53 = 9007199254740992.0;

std::uint64_t mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t SplitMix64::next() noexcept {
  state_ += kGolden;
  return mix(state_);
}

double SplitMix64::uniform01() noexcept { return static_cast<double>(next() >> 11) / kTwoPow53; }

double SplitMix64::uniform01_open_low() noexcept {
  return (static_cast<double>(next() >> 11) + 1.0) / kTwoPow53;
}

std::uint64_t sample_seed(std::uint64_t sweep_seed, std::uint64_t sample) noexcept {
  SplitMix64 rng(mix(sweep_seed) ^ mix(sample + kGolden));
  return rng.next();
}

double draw_uniform(SplitMix64& rng, double a, double b) noexcept {
  return a + (b - a) * rng.uniform01();
}

double draw_normal(SplitMix64& rng, double mean, double sd) noexcept {
  const double u1 = rng.uniform01_open_low();
  const double u2 = rng.uniform01();
  return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double draw_log_uniform(SplitMix64& rng, double a, double b) noexcept {
  return std::exp(draw_uniform(rng, std::log(a), std::log(b)));
}

}  // namespace fuzzyforce
