// MuJoCo peers of BM_Dynamics_Ours and BM_SimStep_Ours, on the MJCF arm of
// tests/support/mujoco_arm.hpp
// (tests/model/mujoco_check.cpp proves its M, C dq + G and J equal to ours).

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <exception>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_inputs.hpp"
#include "support/mujoco_arm.hpp"
#include "support/urdf_mujoco.hpp"

namespace fuzzyforce::bench {
namespace {

using testing::kTipRadius;
using testing::load_mjcf;
using testing::mjcf_arm;
using testing::MjDataPtr;
using testing::MjModelPtr;

// the goal row: mj_forward (the whole forward pipeline: it computes more than we do, e.g. the
// factorised inertia, actuation, passive forces, constraints, qacc) + mj_fullM + mj_jacSite
void BM_Dynamics_Mujoco(benchmark::State& state) {
  MjModelPtr m;
  try {
    m = load_mjcf(mjcf_arm(Planar2LinkParams{}, false, 1e-4));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  MjDataPtr d(mj_makeData(m.get()));
  const int tip = mj_name2id(m.get(), mjOBJ_SITE, "tip");
  const std::vector<JointState> s = joint_states();
  std::array<mjtNum, 4> full_m{};
  std::array<mjtNum, 6> jacp{};
  std::size_t i = 0;
  for (auto _ : state) {
    d->qpos[0] = s[i].q[0];
    d->qpos[1] = s[i].q[1];
    d->qvel[0] = s[i].dq[0];
    d->qvel[1] = s[i].dq[1];
    mj_forward(m.get(), d.get());
    mj_fullM(m.get(), full_m.data(), d->qM);
    mj_jacSite(m.get(), d.get(), jacp.data(), nullptr, tip);
    benchmark::DoNotOptimize(full_m.data());
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(d->qfrc_bias);
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_Dynamics_Mujoco);

// informative: only the MuJoCo stages that produce what we compute (kinematics, com frames,
// composite rigid body inertia, com velocities, RNE bias forces), + mj_fullM + mj_jacSite
void BM_Dynamics_MujocoMinimal(benchmark::State& state) {
  MjModelPtr m;
  try {
    m = load_mjcf(mjcf_arm(Planar2LinkParams{}, false, 1e-4));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  MjDataPtr d(mj_makeData(m.get()));
  const int tip = mj_name2id(m.get(), mjOBJ_SITE, "tip");
  const std::vector<JointState> s = joint_states();
  std::array<mjtNum, 4> full_m{};
  std::array<mjtNum, 6> jacp{};
  std::size_t i = 0;
  for (auto _ : state) {
    d->qpos[0] = s[i].q[0];
    d->qpos[1] = s[i].q[1];
    d->qvel[0] = s[i].dq[0];
    d->qvel[1] = s[i].dq[1];
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    mj_crb(m.get(), d.get());
    mj_comVel(m.get(), d.get());
    mj_rne(m.get(), d.get(), 0, d->qfrc_bias);
    mj_fullM(m.get(), full_m.data(), d->qM);
    mj_jacSite(m.get(), d.get(), jacp.data(), nullptr, tip);
    benchmark::DoNotOptimize(full_m.data());
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(d->qfrc_bias);
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_Dynamics_MujocoMinimal);

// inputs of the ring checked against ours before timing; the tolerance is the cross-check
// test's for MuJoCo's model as imported (its compiler diagonalises each URDF inertia tensor to
// a round-off of ~1e-6 of the tensor, tests/model/urdf_mujoco_check.cpp)
constexpr std::size_t kChecked = 32;
constexpr double kImportTol = 1e-5;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// the peer of BM_Dynamics7_Ours / BM_Dynamics6_Ours: the URDF loaded into MuJoCo (static bodies
// fused, a site at our tool point, tests/support/urdf_mujoco.hpp) and only the stages that
// produce M, C dq + G and the Jacobian: mj_kinematics, mj_comPos, mj_crb, mj_comVel, mj_rne,
// mj_fullM, mj_jacSite (both rows, the pose task). MuJoCo 2.2.2 has no dJ/dt dq.
void dynamics_urdf_mujoco_minimal(benchmark::State& state, const UrdfArm& a) {
  std::optional<SerialChain> arm;
  try {
    arm.emplace(urdf_chain(a));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::string error;
  const MjModelPtr m = testing::load_urdf_with_site(
      read_text(a.file), arm->description().joints.back().name, arm->description().tool, "tool",
      error);
  if (!m) {
    state.SkipWithError(error.c_str());
    return;
  }
  const int n = arm->dof();
  // MuJoCo's joints are the chain's, in the same order (nothing else moves)
  if (m->nq != n || m->nv != n) {
    state.SkipWithError("MuJoCo's model has other joints");
    return;
  }
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = arm->description().gravity[k];
  MjDataPtr d(mj_makeData(m.get()));
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "tool");
  const ArmStates s = arm_states(*arm);
  std::array<mjtNum, kMaxDof * kMaxDof> full_m{};
  std::array<mjtNum, 3 * kMaxDof> jacp{}, jacr{};
  const auto stages = [&](std::size_t k) {
    for (int j = 0; j < n; ++j) {
      d->qpos[j] = s.q[k][j];
      d->qvel[j] = s.dq[k][j];
    }
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    mj_crb(m.get(), d.get());
    mj_comVel(m.get(), d.get());
    mj_rne(m.get(), d.get(), 0, d->qfrc_bias);
    mj_fullM(m.get(), full_m.data(), d->qM);
    mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), site);
  };

  // the peer must compute the same thing: M, C dq + G, J (row-major n x n and 3 x n)
  RobotData rd = make_data(*arm);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (std::size_t k = 0; k < kChecked; ++k) {
    stages(k);
    arm->compute(s.q[k], s.dq[k], rd);
    Eigen::MatrixXd J(6, n);
    J << Eigen::Map<const RowMajor>(jacp.data(), 3, n),
        Eigen::Map<const RowMajor>(jacr.data(), 3, n);
    const double worst = std::max(
        {relative_error(rd.M, Eigen::Map<const RowMajor>(full_m.data(), n, n)),
         relative_error(rd.c + rd.g, Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, n)),
         relative_error(rd.J, J)});
    if (!(worst <= kImportTol)) {
      state.SkipWithError("MuJoCo and SerialChain disagree");
      return;
    }
  }

  std::size_t i = 0;
  for (auto _ : state) {
    stages(i);
    benchmark::DoNotOptimize(full_m.data());
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(jacr.data());
    benchmark::DoNotOptimize(d->qfrc_bias);
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
}

void BM_Dynamics7_MujocoMinimal(benchmark::State& state) {
  dynamics_urdf_mujoco_minimal(state, panda_arm());
}
BENCHMARK(BM_Dynamics7_MujocoMinimal);

void BM_Dynamics6_MujocoMinimal(benchmark::State& state) {
  dynamics_urdf_mujoco_minimal(state, ur5e_arm());
}
BENCHMARK(BM_Dynamics6_MujocoMinimal);

// one mj_step with the RK4 integrator at dt = 1e-4 s, the tool sphere pressed onto the
// workpiece sphere (one frictionless contact) by a joint PD with gravity compensation, updated
// once per step
void BM_SimStep_Mujoco(benchmark::State& state) {
  MjModelPtr m;
  try {
    m = load_mjcf(mjcf_arm(Planar2LinkParams{}, true, 1e-4));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  MjDataPtr d(mj_makeData(m.get()));
  const Planar2Link arm{Planar2LinkParams{}};
  // start with the tool 1 mm into the workpiece at the top of the circle, aim 10 mm deeper
  VectorX start(2), goal(2);
  start << 0.8, -0.4 + 0.3 + kTipRadius - 0.001;
  goal << 0.8, -0.4 + 0.3 + kTipRadius - 0.010;
  VectorQ q0(2), qt(2);
  if (!arm.inverse_kinematics(start, true, q0) || !arm.inverse_kinematics(goal, true, qt)) {
    state.SkipWithError("inverse kinematics failed");
    return;
  }
  d->qpos[0] = q0[0];
  d->qpos[1] = q0[1];
  constexpr double kp = 20.0, kd = 2.0;
  auto control = [&] {
    for (int j = 0; j < 2; ++j) {
      d->qfrc_applied[j] = kp * (qt[j] - d->qpos[j]) - kd * d->qvel[j] + d->qfrc_bias[j];
    }
  };
  mj_forward(m.get(), d.get());
  for (int k = 0; k < 2000; ++k) {
    control();
    mj_step(m.get(), d.get());
  }
  long steps = 0, contacts = 0;
  for (auto _ : state) {
    control();
    mj_step(m.get(), d.get());
    contacts += d->ncon;
    ++steps;
    benchmark::DoNotOptimize(d->qacc);
    benchmark::ClobberMemory();
  }
  // active contacts per step: 1 when the tool stays on the workpiece as intended
  state.counters["contacts_per_step"] =
      steps > 0 ? static_cast<double>(contacts) / static_cast<double>(steps) : 0.0;
}
BENCHMARK(BM_SimStep_Mujoco);

}  // namespace
}  // namespace fuzzyforce::bench
