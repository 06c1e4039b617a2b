// Benchmarks of fuzzyforce's own real-time paths. The peer rows (KDL, MuJoCo, fuzzylite) are in
// the other files of this executable, so every pair is measured in the same process run on the
// same precomputed inputs (bench_inputs.hpp).

#include <benchmark/benchmark.h>

#include <array>
#include <exception>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "bench_inputs.hpp"
#include "fuzzyforce/control/fuzzy.hpp"
#include "fuzzyforce/fuzzy/rule_sets.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce::bench {
namespace {

// M, C dq, G, phi, J dq, J, Jdot dq at one state, through the RobotModel interface
void BM_Dynamics_Ours(benchmark::State& state) {
  const Planar2Link arm{Planar2LinkParams{}};
  const RobotModel& model = arm;
  RobotData d = make_data(model);
  std::vector<VectorQ> q(kRing), dq(kRing);
  const std::vector<JointState> states = joint_states();
  for (std::size_t i = 0; i < kRing; ++i) {
    q[i] = VectorQ(2);
    dq[i] = VectorQ(2);
    q[i] << states[i].q[0], states[i].q[1];
    dq[i] << states[i].dq[0], states[i].dq[1];
  }
  std::size_t i = 0;
  for (auto _ : state) {
    model.compute(q[i], dq[i], d);
    benchmark::DoNotOptimize(d.M.data());
    benchmark::DoNotOptimize(d.c.data());
    benchmark::DoNotOptimize(d.g.data());
    benchmark::DoNotOptimize(d.J.data());
    benchmark::DoNotOptimize(d.Jdot_dq.data());
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_Dynamics_Ours);

// M, C dq, G, the tool point, J (6 x n, pose task), J dq and Jdot dq of a URDF arm at one state,
// through the RobotModel interface
void dynamics_urdf_ours(benchmark::State& state, const UrdfArm& a) {
  std::optional<SerialChain> chain;
  try {
    chain.emplace(urdf_chain(a));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const RobotModel& model = *chain;
  RobotData d = make_data(model);
  const ArmStates s = arm_states(*chain);
  std::size_t i = 0;
  for (auto _ : state) {
    model.compute(s.q[i], s.dq[i], d);
    benchmark::DoNotOptimize(d.M.data());
    benchmark::DoNotOptimize(d.c.data());
    benchmark::DoNotOptimize(d.g.data());
    benchmark::DoNotOptimize(d.x.data());
    benchmark::DoNotOptimize(d.xdot.data());
    benchmark::DoNotOptimize(d.J.data());
    benchmark::DoNotOptimize(d.Jdot_dq.data());
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
}

void BM_Dynamics7_Ours(benchmark::State& state) { dynamics_urdf_ours(state, panda_arm()); }
BENCHMARK(BM_Dynamics7_Ours);

void BM_Dynamics6_Ours(benchmark::State& state) { dynamics_urdf_ours(state, ur5e_arm()); }
BENCHMARK(BM_Dynamics6_Ours);

void BM_RuleSet2_ClosedForm(benchmark::State& state) {
  const fuzzy::RuleSetParams params;
  const auto inputs = rule_set_2_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& x = inputs[i];
    auto r = fuzzy::rule_set_2_closed_form(x[0], x[1], x[2], params);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_RuleSet2_ClosedForm);

void BM_RuleSet2_Engine(benchmark::State& state) {
  const fuzzy::RuleBase rules = fuzzy::make_rule_set_2();
  const auto inputs = rule_set_2_inputs();
  std::array<double, 1> y{};
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = rules.evaluate(std::span<const double>(inputs[i]), std::span<double>(y));
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_RuleSet2_Engine);

// one whole controller update: nominal dynamics, task-space transform, Rule Set 2, eq. 7
void BM_FuzzyUpdate_Ours(benchmark::State& state) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const Planar2Link& arm = *model;
  FuzzyUnidirectionalController ctrl(model, kTargets, kInertia, fuzzy::RuleSetParams{});
  ctrl.activate();
  const std::vector<ControlInput> inputs = control_inputs(arm);
  ControlOutput out = make_control_output(arm);
  std::size_t i = 0;
  long failures = 0;
  for (auto _ : state) {
    failures += ctrl.update(inputs[i], out) != Status::kOk;
    benchmark::DoNotOptimize(out.tau.data());
    benchmark::ClobberMemory();
    i = (i + 1) & kMask;
  }
  if (failures > 0) state.SkipWithError("controller update failed");
}
BENCHMARK(BM_FuzzyUpdate_Ours);

// one RK4 step of the paper's scenario: Kelvin-Voigt contact, fuzzy_unidirectional evaluated at
// every integrator stage
void BM_SimStep_Ours(benchmark::State& state) {
  Scenario sc;
  try {
    sc = paper_fuzzy_scenario(1e5);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  Simulator sim(sc);
  long failures = 0;
  for (auto _ : state) {
    failures += sim.step() != Status::kOk;
    benchmark::DoNotOptimize(sim.sample().fn);
  }
  if (failures > 0) state.SkipWithError("simulator step failed");
  state.counters["sim_time_s"] = sim.time();
}
BENCHMARK(BM_SimStep_Ours);

// one RK4 step of panda-plane-circle: 7 joints, pose task (operational space, null space,
// orientation impedance), Kelvin-Voigt on a plane, fuzzy_unidirectional at every stage; the
// peer of BM_SimStep7_Mujoco
void BM_SimStep7_Ours(benchmark::State& state) {
  Scenario sc;
  try {
    // 20 s: far more than a repetition steps through (~1 s), and the constructor's workspace
    // check (inverse kinematics along the reference every millisecond) stays short
    sc = panda_plane_scenario(20.0);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  Simulator sim(sc);
  long failures = 0, contacts = 0, steps = 0;
  for (auto _ : state) {
    failures += sim.step() != Status::kOk;
    contacts += sim.sample().delta > 0.0;
    ++steps;
    benchmark::DoNotOptimize(sim.sample().fn);
  }
  if (failures > 0) state.SkipWithError("simulator step failed");
  state.counters["sim_time_s"] = sim.time();
  state.counters["contacts_per_step"] =
      steps > 0 ? static_cast<double>(contacts) / static_cast<double>(steps) : 0.0;
}
BENCHMARK(BM_SimStep7_Ours);

// the paper's scenario end to end (metrics, no file output); Arg = simulated duration in s
void BM_RunScenario(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  Scenario sc;
  try {
    sc = paper_fuzzy_scenario(duration);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  bool ok = true;
  long steps = 0;
  for (auto _ : state) {
    const Metrics m = run_scenario(sc);
    ok = ok && m.ok;
    steps = m.steps;
    benchmark::DoNotOptimize(&m);
  }
  if (!ok) state.SkipWithError("run_scenario failed");
  state.counters["steps"] = static_cast<double>(steps);
  // simulated seconds per wall-clock second
  state.counters["rtf"] =
      benchmark::Counter(duration, benchmark::Counter::kIsIterationInvariantRate);
}
// the short run gets more repetitions: the linearity check compares the fastest of each
BENCHMARK(BM_RunScenario)
    ->Arg(10)
    ->Repetitions(15)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RunScenario)
    ->Arg(100)
    ->Repetitions(5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// the same 10 s run exactly once, whatever --benchmark_repetitions says: bench/run.sh runs this
// one under callgrind for the instruction profile of a step
void BM_RunScenarioOnce(benchmark::State& state) { BM_RunScenario(state); }
BENCHMARK(BM_RunScenarioOnce)
    ->Arg(10)
    ->Repetitions(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace fuzzyforce::bench
