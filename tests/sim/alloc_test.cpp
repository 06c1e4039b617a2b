// Zero allocation in the real-time steps, proven by counting.
//
// Allocations are counted by tests/support/allocation_counter.hpp (every operator new and, outside
// AddressSanitizer, every malloc-family call while an AllocationCounter is alive).

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/contact/registry.hpp"
#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/control/fuzzy.hpp"
#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/control/unidirectional.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/paper_scenario.hpp"

#include "support/allocation_counter.hpp"

namespace fuzzyforce {
namespace {

using testing::paper_scenario;
using testing::AllocationCounter;
using testing::escape;

TEST(AllocationCounter, SeesOperatorNewAndMallocWhileArmed) {
  {
    AllocationCounter counter;
    void* p = ::operator new(64);
    escape(p);
    counter.stop();
    ::operator delete(p);
    EXPECT_EQ(counter.new_calls(), 1);
  }
  {
    AllocationCounter counter;
    auto* p = new (std::align_val_t{64}) double[8];
    escape(p);
    counter.stop();
    ::operator delete[](p, std::align_val_t{64});
    EXPECT_EQ(counter.new_calls(), 1);
  }
  {
    AllocationCounter counter;
    std::vector<double> v(100, 1.0);
    escape(v.data());
    counter.stop();
    EXPECT_GE(counter.new_calls(), 1);
  }
#if FF_ALLOC_TEST_COUNT_MALLOC
  {
    AllocationCounter counter;
    void* p = std::malloc(32);
    escape(p);
    counter.stop();
    std::free(p);
    EXPECT_EQ(counter.malloc_calls(), 1);
  }
  {
    // a dynamic Eigen matrix allocates through std::malloc inside Eigen
    AllocationCounter counter;
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(20, 20);
    escape(m.data());
    counter.stop();
    EXPECT_GE(counter.malloc_calls(), 1);
  }
#endif
}

// an allocation inside the library is seen too (strength_names returns a vector of strings)
TEST(AllocationCounter, SeesAnAllocationInsideTheLibrary) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const FuzzyRuleSet1Controller ctrl(model, ForceTargets{10.0, 12.0, 1.0}, 1.2, {});
  AllocationCounter counter;
  const std::vector<std::string> names = ctrl.strength_names();
  counter.stop();
  EXPECT_EQ(names.size(), 9u);
  EXPECT_GE(counter.total(), 1);
}

TEST(AllocationCounter, IsDisarmedOutsideAScope) {
  { AllocationCounter counter; }
  void* p = ::operator new(16);
  escape(p);
  ::operator delete(p);
  EXPECT_EQ(g_new_calls.load(), 0);
}

constexpr int kUpdates = 10'000;
constexpr long kSteps = 10'000;

// random measured states around the paper's circle, with a few non-finite and singular inputs so
// the error paths run too
std::vector<ControlInput> random_inputs(const RobotModel& arm, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> force(-2.0, 20.0);
  std::vector<ControlInput> inputs;
  inputs.reserve(static_cast<std::size_t>(n));
  const Eigen::Vector2d c(0.8, -0.4);
  for (int k = 0; k < n; ++k) {
    ControlInput in = make_control_input(arm);
    const double th = angle(rng);
    const Eigen::Vector2d radial(std::cos(th), std::sin(th));
    const Eigen::Vector2d on_circle = c + 0.3 * radial;
    VectorX x(2);
    x << on_circle[0] + 0.01 * u(rng), on_circle[1] + 0.01 * u(rng);
    VectorQ q(2);
    if (!arm.inverse_kinematics(x, true, q)) q << -0.5, 1.2;
    in.t = 0.01 * k;
    in.q = q;
    in.dq << u(rng), u(rng);
    in.normal << radial[0], radial[1];
    in.force = force(rng) * in.normal;
    in.x_d << on_circle[0], on_circle[1];
    in.v_d << -0.3 * radial[0] * u(rng), 0.3 * radial[1] * u(rng);
    in.a_d << -0.3 * radial[0], -0.3 * radial[1];
    if (k % 97 == 13) in.force[0] = std::numeric_limits<double>::quiet_NaN();
    if (k % 89 == 7) in.q[1] = 0.0;  // stretched arm: singular Jacobian
    inputs.push_back(in);
  }
  return inputs;
}

void expect_update_allocates_nothing(Controller& ctrl, const RobotModel& arm) {
  const std::vector<ControlInput> inputs = random_inputs(arm, kUpdates, 0xa110c);
  ControlOutput out = make_control_output(arm);
  std::array<int, 8> by_status{};
  double checksum = 0.0;
  AllocationCounter counter;
  for (const ControlInput& in : inputs) {
    const Status st = ctrl.update(in, out);
    ctrl.advance(1e-3);  // a controller's internal state moves too (a no-op for eq. 7's)
    ++by_status[static_cast<std::size_t>(st)];
    checksum += out.tau[0] + out.d_m;
  }
  counter.stop();
  EXPECT_EQ(counter.new_calls(), 0) << ctrl.type_name();
  EXPECT_EQ(counter.malloc_calls(), 0) << ctrl.type_name();
  EXPECT_GT(by_status[static_cast<std::size_t>(Status::kOk)], kUpdates * 9 / 10)
      << ctrl.type_name();
  EXPECT_GT(by_status[static_cast<std::size_t>(Status::kNonFinite)], 0) << ctrl.type_name();
  EXPECT_GT(by_status[static_cast<std::size_t>(Status::kSingular)], 0) << ctrl.type_name();
  EXPECT_TRUE(std::isfinite(checksum));
}

// the dynamics of every shipped URDF arm, for every task kind: compute() touches no heap
TEST(ZeroAllocation, SerialChainCompute) {
  struct Arm {
    const char *file, *base, *tip;
  };
  for (const Arm& a : {Arm{"planar_2link.urdf", "base", "tool"}, Arm{"ur5e.urdf", "base_link", "tool0"},
                       Arm{"panda.urdf", "panda_link0", "panda_link8"}}) {
    for (TaskKind task : {TaskKind::kPlanar, TaskKind::kPosition, TaskKind::kPose}) {
      UrdfChainOptions o;
      o.base = a.base;
      o.tip = a.tip;
      o.task = task;
      const SerialChain chain(read_urdf_chain(std::string(FF_SOURCE_DIR) + "/robots/" + a.file, o));
      RobotData d = make_data(chain);
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      VectorQ q(chain.dof()), dq(chain.dof());
      double checksum = 0.0;
      AllocationCounter counter;
      for (int k = 0; k < 200; ++k) {
        for (int i = 0; i < chain.dof(); ++i) {
          q[i] = u(rng);
          dq[i] = u(rng);
        }
        chain.compute(q, dq, d);
        checksum += d.M(0, 0) + d.c[0] + d.J(0, 0);
      }
      counter.stop();
      EXPECT_EQ(counter.new_calls(), 0) << a.file;
      EXPECT_EQ(counter.malloc_calls(), 0) << a.file;
      EXPECT_TRUE(std::isfinite(checksum));
    }
  }
}

TEST(ZeroAllocation, ImpedanceUpdate) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const Planar2Link& arm = *model;
  ImpedanceController ctrl(model, ForceTargets{10.0, 12.0, 1.0}, 1.2, 15.0, 60.0);
  ctrl.activate();
  expect_update_allocates_nothing(ctrl, arm);
}

TEST(ZeroAllocation, FuzzyUnidirectionalUpdate) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const Planar2Link& arm = *model;
  FuzzyUnidirectionalController ctrl(model, ForceTargets{10.0, 12.0, 1.0}, 1.2, {});
  ctrl.activate();
  expect_update_allocates_nothing(ctrl, arm);
}

TEST(ZeroAllocation, FuzzyRuleSet1Update) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const Planar2Link& arm = *model;
  FuzzyRuleSet1Controller ctrl(model, ForceTargets{10.0, 12.0, 1.0}, 1.2, {});
  ctrl.activate();
  expect_update_allocates_nothing(ctrl, arm);
}

// the classic controllers (control/classic.hpp) with their defaults; update and advance
TEST(ZeroAllocation, ClassicUpdateAndAdvance) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  for (ControllerType t : {ControllerType::kForcePi, ControllerType::kImpedanceForceTracking,
                           ControllerType::kAdmittance, ControllerType::kHybrid,
                           ControllerType::kParallel}) {
    ControllerSpec spec;
    spec.type = t;
    spec.inertia = 1.2;
    spec.damping = 15.0;
    spec.stiffness = 60.0;
    spec.singular_threshold = 0.0;  // the singular inputs give kSingular, as for the others
    auto ctrl = make_controller(spec, model, ForceTargets{10.0, 12.0, 1.0});
    ctrl->activate();
    expect_update_allocates_nothing(*ctrl, *model);
  }
}

// update, advance (the integral and the period), save and load, and under torque limits (the
// scaled normal effort)
TEST(ZeroAllocation, UnidirectionalUpdateAdvanceSaveLoad) {
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const Planar2Link& arm = *model;
  for (bool limited : {false, true}) {
    UnidirectionalController ctrl(model, ForceTargets{10.0, 12.0, 1.0}, UnidirectionalSpec{});
    if (limited) ctrl.set_torque_limits({5.0, 5.0});
    ctrl.activate();
    expect_update_allocates_nothing(ctrl, arm);
    const std::vector<ControlInput> inputs = random_inputs(arm, 1000, 0x5eed);
    ControlOutput out = make_control_output(arm);
    ControllerState st;
    double checksum = 0.0;
    AllocationCounter counter;
    for (const ControlInput& in : inputs) {
      ctrl.advance(1e-3);
      (void)ctrl.update(in, out);
      ctrl.save(st);
      ctrl.load(st);
      checksum += out.tau[0] + ctrl.integral();
    }
    counter.stop();
    EXPECT_EQ(counter.new_calls(), 0);
    EXPECT_EQ(counter.malloc_calls(), 0);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

enum class Variant { kPaper, kStrongPulse, kSampledStrongPulse };

const char* to_string(Variant v) {
  switch (v) {
    case Variant::kPaper:
      return "paper";
    case Variant::kStrongPulse:
      return "strong_pulse";
    case Variant::kSampledStrongPulse:
      return "sampled_1ms_strong_pulse";
  }
  return "?";
}

Scenario scenario(const char* controller, ContactModelType cm, Variant v) {
  Scenario sc = paper_scenario(cm, static_cast<double>(kSteps) * 1e-4);
  sc.controller.type = controller_type_from_name(controller).value();
  if (sc.controller.type == ControllerType::kFuzzyRuleBase) {
    // a rule base declared as data: Rule Set 1 over all four of its signals
    sc.controller.rule_base = fuzzyforce::testing::declared_rule_base(
        fuzzy::make_rule_set_1(make_rule_set_params(sc.controller.fuzzy)), 5.0);
  }
  if (cm == ContactModelType::kHuntCrossley) {
    sc.contact.stiffness = 1e6;  // N/m^1.5
    sc.contact.damping = 0.5;    // s/m
  }
  if (v != Variant::kPaper) {
    // an outward pulse strong enough to pull the tool off, inside the counted steps
    sc.disturbances = {
        DisturbanceSpec{0.3, 0.06, 30.0, DisturbanceDirection::kOutwardNormal, {0, 0}}};
  } else {
    sc.disturbances = {
        DisturbanceSpec{0.3, 0.06, 2.0, DisturbanceDirection::kOutwardNormal, {0, 0}}};
  }
  if (v == Variant::kSampledStrongPulse) sc.simulation.control_period = 1e-3;
  return sc;
}

struct StepCase {
  const char* controller;
  ContactModelType contact;
};

// a readable and stable test name suffix (the default prints the bytes, a pointer among them)
void PrintTo(const StepCase& c, std::ostream* os) {
  *os << c.controller << '/' << fuzzyforce::to_string(c.contact);
}

class SimulatorStepAllocation : public ::testing::TestWithParam<StepCase> {};

TEST_P(SimulatorStepAllocation, TenThousandStepsAllocateNothing) {
  const StepCase c = GetParam();
  for (Variant v : {Variant::kPaper, Variant::kStrongPulse, Variant::kSampledStrongPulse}) {
    Simulator sim(scenario(c.controller, c.contact, v));
    ASSERT_GE(sim.total_steps(), kSteps);
    long failed_at = -1;
    bool flew = false;
    AllocationCounter counter;
    for (long k = 0; k < kSteps; ++k) {
      if (sim.step() != Status::kOk) {
        failed_at = k;
        break;
      }
      flew = flew || (is_rigid(c.contact) && !sim.sample().contact_mode) ||
             (!is_rigid(c.contact) && sim.sample().fn == 0.0);
    }
    counter.stop();
    const std::string what =
        std::string(c.controller) + " / " + fuzzyforce::to_string(c.contact) + " / " + to_string(v);
    ASSERT_EQ(failed_at, -1) << what << ": " << sim.failure();
    EXPECT_EQ(counter.new_calls(), 0) << what;
    EXPECT_EQ(counter.malloc_calls(), 0) << what;
    if (c.contact == ContactModelType::kRigidUnilateral && v != Variant::kPaper) {
      // the pulse opens the contact and the arm comes back through an impact, all counted
      EXPECT_TRUE(flew) << what;
      EXPECT_GE(sim.openings(), 1) << what;
      EXPECT_GE(sim.impacts(), 1) << what;
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<StepCase>& info) {
  return std::string(info.param.controller) + "_" + fuzzyforce::to_string(info.param.contact);
}


std::vector<StepCase> all_cases() {
  std::vector<StepCase> cases;
  // every controller kind of the registry (control/registry.hpp) on every contact kind of its
  // registry (contact/registry.hpp)
  for (const ControllerKind& k : controller_kinds()) {
    for (const ContactKind& cm : contact_kinds()) cases.push_back({k.name.c_str(), cm.type});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryControllerAndContact, SimulatorStepAllocation,
                         ::testing::ValuesIn(all_cases()), case_name);


// the 3-D scenarios (6- and 7-joint arms, pose tasks, plane with regularized friction, sphere
// with stick-slip friction, heightfield, mesh) under every contact model and the paper's
// controllers: a thousand steps through the first contact transient allocate nothing
struct SpatialCase {
  const char* scenario;
  const char* contact;
  const char* controller;
};

void PrintTo(const SpatialCase& c, std::ostream* os) {
  *os << c.scenario << '/' << c.contact << '/' << c.controller;
}

// the allocations of `steps` steps of sim, and the step that failed (-1: none)
struct CountedSteps {
  long failed_at = -1, new_calls = 0, malloc_calls = 0;
};

CountedSteps count_steps(Simulator& sim, long steps) {
  CountedSteps out;
  AllocationCounter counter;
  for (long k = 0; k < steps; ++k) {
    if (sim.step() != Status::kOk) {
      out.failed_at = k;
      break;
    }
  }
  counter.stop();
  out.new_calls = counter.new_calls();
  out.malloc_calls = counter.malloc_calls();
  return out;
}

class SpatialStepAllocation : public ::testing::TestWithParam<SpatialCase> {};

TEST_P(SpatialStepAllocation, ThousandStepsAllocateNothing) {
  const SpatialCase c = GetParam();
  std::vector<Override> o{{"simulation.duration", "0.2"}, {"metrics.from", "0"}};
  const std::string contact = c.contact;
  if (contact == "hunt_crossley") {
    o.push_back({"contact", "{model: hunt_crossley, stiffness: 1.0e5, exponent: 1.5, damping: 0.2}"});
  } else if (contact != "kelvin_voigt") {
    o.push_back({"contact", "{model: " + contact + "}"});
  }
  if (std::string(c.scenario) == "ur5e-sphere-polish") {
    o.push_back({"contact.friction", "{coefficient: 0.3, model: stick_slip}"});
  }
  if (std::string(c.scenario) == "panda-plane-circle") {
    o.push_back({"contact.friction", "{coefficient: 0.3, model: regularized}"});
  }
  if (std::string(c.scenario) == "ur5e-mesh-contour" && contact.rfind("rigid", 0) == 0) {
    // a constraint starts on the surface: the planned path projected onto the mesh (the shipped
    // file plans it 1.4 mm inside the part for the compliant contact)
    o.push_back({"trajectory.project", "true"});
  }
  const std::string ctrl = c.controller;
  if (ctrl == "impedance") {
    o.push_back({"controller", "{type: impedance, inertia: 1.2, damping: 15, stiffness: 60}"});
  } else if (ctrl == "fuzzy_rule_set_1") {
    o.push_back({"controller", "{type: fuzzy_rule_set_1, inertia: 1.2}"});
  }
  Simulator sim(load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/" + c.scenario + ".yaml", o));
  const CountedSteps counted = count_steps(sim, 1000);
  ASSERT_EQ(counted.failed_at, -1) << sim.failure();
  EXPECT_EQ(counted.new_calls, 0);
  EXPECT_EQ(counted.malloc_calls, 0);
}

std::vector<SpatialCase> spatial_cases() {
  std::vector<SpatialCase> cases;
  for (const char* sc : {"panda-plane-circle", "ur5e-sphere-polish", "panda-heightfield-raster",
                         "ur5e-mesh-contour"}) {
    for (const char* cm : {"kelvin_voigt", "hunt_crossley", "rigid_bilateral", "rigid_unilateral"}) {
      for (const char* ctrl : {"impedance", "fuzzy_unidirectional", "fuzzy_rule_set_1"}) {
        cases.push_back({sc, cm, ctrl});
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EverySpatialScenario, SpatialStepAllocation,
                         ::testing::ValuesIn(spatial_cases()),
                         [](const ::testing::TestParamInfo<SpatialCase>& i) {
                           std::string n = std::string(i.param.scenario) + "_" + i.param.contact +
                                           "_" + i.param.controller;
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });


// the MuJoCo plant's step (plant.engine: mujoco, docs/plants.md): MuJoCo works in the arena and
// stack mjData allocated at load, so after the constructor the step allocates nothing, on the
// paper's arm and the Panda, with continuous and sampled control and with sensing on
class MujocoStepAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(MujocoStepAllocation, AllocatesNothingAfterLoad) {
  const std::string file = std::string(FF_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml";
  for (const char* period : {"0.0", "1.0e-3"}) {
    const std::vector<Override> o{{"plant.engine", "mujoco"},
                                  {"simulation.control_period", period},
                                  {"sensor", "{force_noise: 0.05, force_cutoff: 200}"}};
    Simulator sim(load_scenario(file, o));
    const CountedSteps c = count_steps(sim, 1000);
    ASSERT_EQ(c.failed_at, -1) << sim.failure();
    EXPECT_GT(sim.sample().fn, 0.0) << GetParam() << " " << period;  // the contact ran too
    EXPECT_EQ(c.new_calls, 0) << GetParam() << " " << period;
    EXPECT_EQ(c.malloc_calls, 0) << GetParam() << " " << period;
  }
}

INSTANTIATE_TEST_SUITE_P(TwoLinkAndPanda, MujocoStepAllocation,
                         ::testing::Values("huang2003-fuzzy", "panda-plane-circle"));

// the task supervisor's step (sim/supervisor.hpp): from a standoff through the approach, the
// contact, the ramp, tracking, a pulse that opens the contact, the brake and the re-approach,
// and the retract, on the planar 2-link arm (joint space) and the Panda (operational space),
// under continuous and sampled control, allocates nothing
class SupervisedStepAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(SupervisedStepAllocation, EveryPhaseAllocatesNothing) {
  const std::string file = std::string(FF_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml";
  for (const char* period : {"0.0", "1.0e-3"}) {
    const std::vector<Override> o{
        {"initial.at", "standoff"},
        {"initial.standoff", "0.002"},
        {"phases", "{approach: {speed: 0.01}, retract: {at: 1.3, speed: 0.05, distance: 0.005}}"},
        {"safety", "{max_force: 1.0e4}"},
        {"disturbances", "[{start: 0.8, duration: 0.05, magnitude: 30.0, direction: outward_normal}]"},
        {"simulation.duration", "1.5"},
        {"simulation.control_period", period},
        {"metrics.from", "0"}};
    Simulator sim(load_scenario(file, o));
    std::array<bool, kPhaseCount> seen{};
    long failed_at = -1;
    AllocationCounter counter;
    while (sim.step_index() < sim.total_steps()) {
      if (sim.step() != Status::kOk) {
        failed_at = sim.step_index();
        break;
      }
      seen[static_cast<std::size_t>(sim.sample().phase)] = true;
    }
    counter.stop();
    ASSERT_EQ(failed_at, -1) << sim.failure();
    EXPECT_EQ(counter.new_calls(), 0) << GetParam() << " " << period;
    EXPECT_EQ(counter.malloc_calls(), 0) << GetParam() << " " << period;
    for (Phase p : {Phase::kApproach, Phase::kRamp, Phase::kTrack, Phase::kBrake, Phase::kRetract,
                    Phase::kHold}) {
      EXPECT_TRUE(seen[static_cast<std::size_t>(p)])
          << GetParam() << " " << period << ": never in " << kPhaseNames[static_cast<std::size_t>(p)];
    }
    EXPECT_GE(sim.supervisor()->state().reapproaches, 1) << GetParam() << " " << period;
  }
}

INSTANTIATE_TEST_SUITE_P(TwoLinkAndPanda, SupervisedStepAllocation,
                         ::testing::Values("huang2003-fuzzy", "panda-plane-circle"));

// the metrics' sample with the link-workpiece check (set_links) allocates nothing, on the paper's
// arm (whose forearm crosses the disc: the refined path runs) and on every shipped 3-D arm
TEST(ZeroAllocation, MetricsWithLinkCheck) {
  for (const char* name : {"huang2003-fuzzy", "panda-plane-circle", "ur5e-sphere-polish",
                           "panda-heightfield-raster", "ur5e-mesh-contour"}) {
    Simulator sim(load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                                {{"metrics.from", "0"}}));
    MetricsAccumulator acc(0.0, 10.0, 12.0, 1.0);
    acc.set_links(sim.plant(), sim.surface());
    AllocationCounter counter;
    const Status st = step_until(sim, 300, &acc);
    counter.stop();
    ASSERT_EQ(st, Status::kOk) << sim.failure();
    EXPECT_EQ(counter.new_calls(), 0) << name;
    EXPECT_EQ(counter.malloc_calls(), 0) << name;
  }
}

}  // namespace
}  // namespace fuzzyforce
