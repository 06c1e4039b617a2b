// MuJoCo peers of BM_Dynamics_Ours and BM_SimStep_Ours, on the MJCF arm of
// tests/support/mujoco_arm.hpp
// (tests/model/mujoco_check.cpp proves its M, C dq + G and J equal to ours).

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <exception>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_inputs.hpp"
#include "fuzzyforce/sim/simulator.hpp"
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

// the timed loop of the step rows: 2000 warm-up steps (the contact settles), then one
// control() and one mj_step per iteration; the counter contacts_per_step is 1 when the tool
// stays on the workpiece as intended
template <class Control>
void time_mj_steps(benchmark::State& state, const mjModel* m, mjData* d, Control& control) {
  for (int k = 0; k < 2000; ++k) {
    control();
    mj_step(m, d);
  }
  long steps = 0, contacts = 0;
  for (auto _ : state) {
    control();
    mj_step(m, d);
    contacts += d->ncon;
    ++steps;
    benchmark::DoNotOptimize(d->qacc);
    benchmark::ClobberMemory();
  }
  state.counters["contacts_per_step"] =
      steps > 0 ? static_cast<double>(contacts) / static_cast<double>(steps) : 0.0;
}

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
  time_mj_steps(state, m.get(), d.get(), control);
}
BENCHMARK(BM_SimStep_Mujoco);

// the peer of BM_SimStep7_Ours: one mj_step (RK4, dt = 1e-4 s) of the Panda from the same URDF
// (MuJoCo's import, static bodies fused, tests/support/urdf_mujoco.hpp), started in the
// scenario's initial posture, a 10 mm tool sphere at the scenario's tool point held 1 mm into
// a plane geom parallel to the scenario's tilted plane (one frictionless contact, MuJoCo's
// default soft contact), under a joint PD toward that posture with gravity and bias
// compensation (qfrc_bias) and the feed-forward J^T f that presses f_dm along the inward
// normal, updated once per step. The links' own collision geoms are switched off, so the
// tool-plane pair is the only one MuJoCo's collision stage keeps.
void BM_SimStep7_Mujoco(benchmark::State& state) {
  Scenario sc;
  try {
    sc = panda_plane_scenario(1.0);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const Simulator sim(sc);
  const auto* chain = dynamic_cast<const SerialChain*>(&sim.plant());
  if (chain == nullptr || sc.surface.type != "plane") {
    state.SkipWithError("panda-plane-circle is not a URDF arm on a plane");
    return;
  }
  const int n = chain->dof();
  const VectorQ q0 = sim.sample().q;
  const Eigen::Vector3d p(sc.surface.point[0], sc.surface.point[1], sc.surface.point[2]);
  const Eigen::Vector3d nrm =
      Eigen::Vector3d(sc.surface.normal[0], sc.surface.normal[1], sc.surface.normal[2])
          .normalized();
  constexpr double kRadius = 0.01, kDepth = 0.001;
  // the plane a sphere of kRadius about the tool point enters by kDepth when the tool point is
  // on the scenario's plane; zaxis is the plane geom's normal
  const Eigen::Vector3d at = p + (kDepth - kRadius) * nrm;
  std::ostringstream world, tool;
  world << std::setprecision(17) << "<geom name=\"workpiece\" type=\"plane\" size=\"1 1 0.01\" pos=\""
        << at.x() << ' ' << at.y() << ' ' << at.z() << "\" zaxis=\"" << nrm.x() << ' ' << nrm.y()
        << ' ' << nrm.z() << "\" condim=\"1\"/>";
  const Transform& X = chain->description().tool;
  tool << std::setprecision(17) << "<geom name=\"tool\" type=\"sphere\" size=\"" << kRadius
       << "\" pos=\"" << X.t.x() << ' ' << X.t.y() << ' ' << X.t.z() << "\" condim=\"1\"/>";
  std::string error;
  const MjModelPtr m = testing::load_urdf_with_site(
      read_text(sc.robot.file), chain->description().joints.back().name, X, "tool",
      error, tool.str(), world.str());
  if (!m || m->nq != n || m->nv != n) {
    state.SkipWithError(m ? "MuJoCo's model has other joints" : error.c_str());
    return;
  }
  const int tool_geom = mj_name2id(m.get(), mjOBJ_GEOM, "tool");
  const int plane_geom = mj_name2id(m.get(), mjOBJ_GEOM, "workpiece");
  for (int g = 0; g < m->ngeom; ++g) {
    if (g != tool_geom && g != plane_geom) m->geom_contype[g] = m->geom_conaffinity[g] = 0;
  }
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = chain->description().gravity[k];
  m->opt.timestep = sc.simulation.dt;
  m->opt.integrator = mjINT_RK4;
  MjDataPtr d(mj_makeData(m.get()));
  for (int j = 0; j < n; ++j) d->qpos[j] = q0[j];
  mj_forward(m.get(), d.get());
  // the feed-forward torque at the start posture: J^T (-f_dm n), J of the tool site
  std::array<mjtNum, 3 * kMaxDof> jacp{};
  mj_jacSite(m.get(), d.get(), jacp.data(), nullptr, mj_name2id(m.get(), mjOBJ_SITE, "tool"));
  VectorQ tau_ff = VectorQ::Zero(n);
  for (int j = 0; j < n; ++j) {
    for (int r = 0; r < 3; ++r) tau_ff[j] -= jacp[r * n + j] * sc.force.desired * nrm[r];
  }
  constexpr double kp = 200.0, kd = 20.0;
  auto control = [&] {
    for (int j = 0; j < n; ++j) {
      d->qfrc_applied[j] =
          kp * (q0[j] - d->qpos[j]) - kd * d->qvel[j] + d->qfrc_bias[j] + tau_ff[j];
    }
  };
  time_mj_steps(state, m.get(), d.get(), control);
}
BENCHMARK(BM_SimStep7_Mujoco);

}  // namespace
}  // namespace fuzzyforce::bench
