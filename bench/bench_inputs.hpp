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
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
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

/// The 7-joint 3-D scenario of the step rows: scenarios/panda-plane-circle.yaml (RK4 at
/// 1e-4 s, Kelvin-Voigt 1e4 N/m on a tilted plane, fuzzy_unidirectional on the pose task).
inline Scenario panda_plane_scenario(double duration) {
  Scenario sc =
      load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/panda-plane-circle.yaml");
  sc.simulation.duration = duration;
  return sc;
}

/// A URDF arm of robots/ as the 6- and 7-joint dynamics rows use it: the chain from `base` to
/// `tip`, a tool centre point at `tool` in the tip link's frame, the `pose` task, gravity
/// (0, 0, -9.81).
struct UrdfArm {
  std::string file;  ///< path of the URDF
  std::string base, tip;
  Transform tool;
};

/// The 7-joint Panda-class arm, panda_link0 -> panda_link8 (the flange), with the tool centre
/// point of Franka's hand: turned -45 deg about the flange's z axis and 0.1034 m along it
/// (franka_description's panda_hand and panda_hand_tcp joints).
inline UrdfArm panda_arm() {
  UrdfArm a{std::string(FF_SOURCE_DIR) + "/robots/panda.urdf", "panda_link0", "panda_link8", {}};
  a.tool.R = rpy_rotation(0.0, 0.0, -std::numbers::pi / 4.0);
  a.tool.t = {0.0, 0.0, 0.1034};
  return a;
}

/// The 6-joint UR5e-class arm, base_link -> tool0 (the flange), with a tool centre point 0.1 m
/// along the flange's z axis.
inline UrdfArm ur5e_arm() {
  UrdfArm a{std::string(FF_SOURCE_DIR) + "/robots/ur5e.urdf", "base_link", "tool0", {}};
  a.tool.t = {0.0, 0.0, 0.1};
  return a;
}

/// Our model of the arm (SerialChain through read_urdf_chain).
inline SerialChain urdf_chain(const UrdfArm& a) {
  UrdfChainOptions opt;
  opt.base = a.base;
  opt.tip = a.tip;
  opt.task = TaskKind::kPose;
  opt.tool = a.tool;
  opt.gravity = {0.0, 0.0, -9.81};
  return SerialChain(read_urdf_chain(a.file, opt));
}

/// Random joint states of a chain: q uniform within the joint limits (+-pi where there are
/// none), dq uniform in [-3, 3] rad/s.
struct ArmStates {
  std::vector<VectorQ> q, dq;
};

inline ArmStates arm_states(const SerialChain& arm, std::uint64_t seed = 0xbe7c0004) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> rate(-3.0, 3.0);
  const int n = arm.dof();
  ArmStates s;
  s.q.assign(kRing, VectorQ(n));
  s.dq.assign(kRing, VectorQ(n));
  for (std::size_t k = 0; k < kRing; ++k) {
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = arm.description().joints[static_cast<std::size_t>(i)].limits;
      const double lo = std::isfinite(l.lower) ? l.lower : -std::numbers::pi;
      const double hi = std::isfinite(l.upper) ? l.upper : std::numbers::pi;
      s.q[k][i] = std::uniform_real_distribution<double>(lo, hi)(rng);
      s.dq[k][i] = rate(rng);
    }
  }
  return s;
}

/// |a - b| / (1 + |b|) (Euclidean or Frobenius norm): how the peers' results are checked.
template <class A, class B>
double relative_error(const A& a, const B& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

}  // namespace fuzzyforce::bench
