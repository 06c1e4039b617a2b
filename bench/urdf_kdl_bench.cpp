// Orocos KDL peers of BM_Dynamics7_Ours and BM_Dynamics6_Ours: the same URDF read by kdl_parser,
// the chain from base to tip plus a fixed segment at the tool (tests/support/urdf_kdl.hpp;
// tests/model/urdf_kdl_check.cpp proves it equal to SerialChain to 1e-9). Before timing, the
// benchmark checks on the first inputs of the ring that KDL and ours give the same M, C dq, G,
// J and Jdot dq.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_inputs.hpp"
#include "support/urdf_kdl.hpp"

namespace fuzzyforce::bench {
namespace {

// inputs of the ring checked against ours before timing, and the tolerance (as the test's)
constexpr std::size_t kChecked = 32;
constexpr double kTol = 1e-9;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ChainDynParam (JntToMass, JntToCoriolis, JntToGravity) + ChainJntToJacSolver +
// ChainJntToJacDotSolver (hybrid: [linear; angular] of the tool point in base coordinates, as
// ours), on the chain to the tool frame
void dynamics_urdf_kdl(benchmark::State& state, const UrdfArm& a) {
  std::optional<SerialChain> arm;
  try {
    arm.emplace(urdf_chain(a));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  KDL::Chain chain;
  std::string error;
  if (!testing::kdl_urdf_chain(read_text(a.file), a.base, a.tip, a.tool, std::nullopt, chain,
                               error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const int n = arm->dof();
  const auto un = static_cast<unsigned>(n);
  if (static_cast<int>(chain.getNrOfJoints()) != n) {
    state.SkipWithError("KDL's chain has another number of joints");
    return;
  }
  const Eigen::Vector3d& g = arm->description().gravity;
  KDL::ChainDynParam dyn(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::ChainJntToJacDotSolver jac_dot_solver(chain);
  jac_dot_solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);

  const ArmStates s = arm_states(*arm);
  std::vector<KDL::JntArray> q(kRing, KDL::JntArray(un));
  std::vector<KDL::JntArrayVel> qv(kRing, KDL::JntArrayVel(un));
  for (std::size_t k = 0; k < kRing; ++k) {
    q[k].data = s.q[k];
    qv[k].q.data = s.q[k];
    qv[k].qdot.data = s.dq[k];
  }
  KDL::JntSpaceInertiaMatrix mass(un);
  KDL::JntArray coriolis(un), gravity(un);
  KDL::Jacobian jac(un);
  KDL::Twist jac_dot_dq;
  int err = 0;

  // the peer must compute the same thing
  RobotData d = make_data(*arm);
  for (std::size_t k = 0; k < kChecked; ++k) {
    err |= dyn.JntToMass(q[k], mass);
    err |= dyn.JntToCoriolis(q[k], qv[k].qdot, coriolis);
    err |= dyn.JntToGravity(q[k], gravity);
    err |= jac_solver.JntToJac(q[k], jac);
    err |= jac_dot_solver.JntToJacDot(qv[k], jac_dot_dq);
    arm->compute(s.q[k], s.dq[k], d);
    Eigen::Matrix<double, 6, 1> jdq;
    jdq << jac_dot_dq.vel.x(), jac_dot_dq.vel.y(), jac_dot_dq.vel.z(), jac_dot_dq.rot.x(),
        jac_dot_dq.rot.y(), jac_dot_dq.rot.z();
    const double worst =
        std::max({relative_error(d.M, mass.data), relative_error(d.c, coriolis.data),
                  relative_error(d.g, gravity.data), relative_error(d.J, jac.data),
                  relative_error(d.Jdot_dq, jdq)});
    if (err != 0 || !(worst <= kTol)) {
      state.SkipWithError("KDL and SerialChain disagree");
      return;
    }
  }

  std::size_t i = 0;
  for (auto _ : state) {
    err |= dyn.JntToMass(q[i], mass);
    err |= dyn.JntToCoriolis(q[i], qv[i].qdot, coriolis);
    err |= dyn.JntToGravity(q[i], gravity);
    err |= jac_solver.JntToJac(q[i], jac);
    err |= jac_dot_solver.JntToJacDot(qv[i], jac_dot_dq);
    benchmark::DoNotOptimize(mass.data.data());
    benchmark::DoNotOptimize(coriolis.data.data());
    benchmark::DoNotOptimize(gravity.data.data());
    benchmark::DoNotOptimize(jac.data.data());
    benchmark::DoNotOptimize(jac_dot_dq);
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
  if (err != 0) state.SkipWithError("a KDL solver returned an error");
}

void BM_Dynamics7_Kdl(benchmark::State& state) { dynamics_urdf_kdl(state, panda_arm()); }
BENCHMARK(BM_Dynamics7_Kdl);

void BM_Dynamics6_Kdl(benchmark::State& state) { dynamics_urdf_kdl(state, ur5e_arm()); }
BENCHMARK(BM_Dynamics6_Kdl);

}  // namespace
}  // namespace fuzzyforce::bench
