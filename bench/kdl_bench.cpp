// Orocos KDL peer of BM_Dynamics_Ours: the same arm as a chain of two RotZ segments, inertia in
// each segment's tip frame (tests/support/kdl_chain.hpp; tests/model/kdl_check.cpp proves the
// results equal).

#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <vector>

#include "bench_inputs.hpp"
#include "support/kdl_chain.hpp"

namespace fuzzyforce::bench {
namespace {

KDL::Chain paper_chain() { return testing::kdl_chain(Planar2LinkParams{}); }

struct KdlStates {
  std::vector<KDL::JntArray> q, dq;
  std::vector<KDL::JntArrayVel> qv;
};

KdlStates kdl_states() {
  KdlStates s;
  for (const JointState& js : joint_states()) {
    KDL::JntArray q(2), dq(2);
    q(0) = js.q[0];
    q(1) = js.q[1];
    dq(0) = js.dq[0];
    dq(1) = js.dq[1];
    s.q.push_back(q);
    s.dq.push_back(dq);
    s.qv.emplace_back(q, dq);
  }
  return s;
}

// ChainDynParam (mass, Coriolis, gravity) + ChainJntToJacSolver, as the goal row specifies
void BM_Dynamics_Kdl(benchmark::State& state) {
  const KDL::Chain chain = paper_chain();
  KDL::ChainDynParam dyn(chain, KDL::Vector(0.0, -9.81, 0.0));
  KDL::ChainJntToJacSolver jac_solver(chain);
  const KdlStates s = kdl_states();
  KDL::JntSpaceInertiaMatrix mass(2);
  KDL::JntArray coriolis(2), gravity(2);
  KDL::Jacobian jac(2);
  std::size_t i = 0;
  int err = 0;
  for (auto _ : state) {
    err |= dyn.JntToMass(s.q[i], mass);
    err |= dyn.JntToCoriolis(s.q[i], s.dq[i], coriolis);
    err |= dyn.JntToGravity(s.q[i], gravity);
    err |= jac_solver.JntToJac(s.q[i], jac);
    benchmark::DoNotOptimize(mass.data.data());
    benchmark::DoNotOptimize(coriolis.data.data());
    benchmark::DoNotOptimize(gravity.data.data());
    benchmark::DoNotOptimize(jac.data.data());
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
  if (err != 0) state.SkipWithError("a KDL solver returned an error");
}
BENCHMARK(BM_Dynamics_Kdl);

// the same plus ChainJntToJacDotSolver, so KDL also gives Jdot dq (all that ours computes)
void BM_Dynamics_KdlWithJacDot(benchmark::State& state) {
  const KDL::Chain chain = paper_chain();
  KDL::ChainDynParam dyn(chain, KDL::Vector(0.0, -9.81, 0.0));
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::ChainJntToJacDotSolver jac_dot_solver(chain);
  const KdlStates s = kdl_states();
  KDL::JntSpaceInertiaMatrix mass(2);
  KDL::JntArray coriolis(2), gravity(2);
  KDL::Jacobian jac(2);
  KDL::Twist jac_dot_dq;
  std::size_t i = 0;
  int err = 0;
  for (auto _ : state) {
    err |= dyn.JntToMass(s.q[i], mass);
    err |= dyn.JntToCoriolis(s.q[i], s.dq[i], coriolis);
    err |= dyn.JntToGravity(s.q[i], gravity);
    err |= jac_solver.JntToJac(s.q[i], jac);
    err |= jac_dot_solver.JntToJacDot(s.qv[i], jac_dot_dq);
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
BENCHMARK(BM_Dynamics_KdlWithJacDot);

}  // namespace
}  // namespace fuzzyforce::bench
