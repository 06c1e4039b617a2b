#pragma once
// Inputs shared by every benchmark: precomputed arrays of seeded random states, identical for our
// code and for each peer library, cycled through so that nothing is constant-folded.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce::bench {

/// Size of every input ring (a power of two: the index wraps with a mask).
inline constexpr std::size_t kRing = 1024;
inline constexpr std::size_t kMask = kRing - 1;

/// The paper's force targets (f_dm, f_max, f_min), N.
inline constexpr ForceTargets kTargets{10.0, 12.0, 1.0};
/// The paper's target inertia m_m, kg.
inline constexpr double kInertia = 1.2;

struct JointState {
  std::array<double, 2> q{};
  std::array<double, 2> dq{};
};

/// Random joint states: angles uniform in [-pi, pi], rates uniform in [-3, 3] rad/s.
inline std::vector<JointState> joint_states(std::uint64_t seed = 0xbe7c0001) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> rate(-3.0, 3.0);
  std::vector<JointState> states(kRing);
  for (JointState& s : states) {
    s.q = {angle(rng), angle(rng)};
    s.dq = {rate(rng), rate(rng)};
  }
  return states;
}

/// Random Rule Set 2 inputs (s, A, B) as the controller sees them near the paper's operating
/// point: s in [-2, 2], f_m in [0, 15] N, A = f_min - f_m, B = f_max - f_m.
inline std::vector<std::array<double, 3>> rule_set_2_inputs(std::uint64_t seed = 0xbe7c0002) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> s(-2.0, 2.0);
  std::uniform_real_distribution<double> f(0.0, 15.0);
  std::vector<std::array<double, 3>> in(kRing);
  for (auto& x : in) {
    const double f_m = f(rng);
    x = {s(rng), kTargets.f_min - f_m, kTargets.f_max - f_m};
  }
  return in;
}

/// Random controller inputs around the paper's circle (x - 0.8)^2 + (y + 0.4)^2 = 0.09.
inline std::vector<ControlInput> control_inputs(const RobotModel& arm,
                                                std::uint64_t seed = 0xbe7c0003) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> force(0.0, 15.0);
  std::vector<ControlInput> inputs;
  inputs.reserve(kRing);
  for (std::size_t k = 0; k < kRing; ++k) {
    ControlInput in = make_control_input(arm);
    const double th = angle(rng);
    const double nx = std::cos(th), ny = std::sin(th);
    VectorX x(2);
    x << 0.8 + 0.3 * nx + 0.005 * u(rng), -0.4 + 0.3 * ny + 0.005 * u(rng);
    VectorQ q(2);
    if (!arm.inverse_kinematics(x, true, q)) q << -0.5, 1.2;
    in.t = 1e-4 * static_cast<double>(k);
    in.q = q;
    in.dq << 0.5 * u(rng), 0.5 * u(rng);
    in.normal << nx, ny;
    in.force = force(rng) * in.normal;
    in.x_d << 0.8 + 0.3 * nx, -0.4 + 0.3 * ny;
    in.v_d << -0.3 * ny, 0.3 * nx;
    in.a_d << -0.3 * nx, -0.3 * ny;
    inputs.push_back(in);
  }
  return inputs;
}

/// The paper's fuzzy scenario, from the repository's YAML (the one place for its numbers).
inline Scenario paper_fuzzy_scenario(double duration) {
  Scenario sc = load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml");
  sc.simulation.duration = duration;
  return sc;
}

}  // namespace fuzzyforce::bench
