// Zero allocation in the real-time steps, proven by counting.
//
// What is counted, while the counter is armed (a global flag, so any thread counts):
//  - every replaceable global operator new: plain, array, nothrow, aligned and aligned nothrow
//    (the matching operator deletes are replaced too, so the pairs stay consistent);
//  - every call of malloc, calloc, realloc, aligned_alloc, posix_memalign and memalign, replaced
//    here by counting forwarders to glibc's own allocator (__libc_malloc and friends), so
//    allocations inside Eigen (which uses std::malloc) or any C library are seen as well.
//    Under AddressSanitizer the malloc family is left to the sanitizer and only operator new is
//    counted (operator new then forwards to malloc).
// The replacements are program-wide (the C++ rules allow one definition per executable), but
// they only count when armed and otherwise behave exactly like the default ones, so the other
// tests of test_sim are unaffected.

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
#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/fuzzy.hpp"
#include "fuzzyforce/control/unidirectional.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/paper_scenario.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define FF_ALLOC_TEST_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FF_ALLOC_TEST_COUNT_MALLOC 0
#endif
#endif
#ifndef FF_ALLOC_TEST_COUNT_MALLOC
#define FF_ALLOC_TEST_COUNT_MALLOC 1
#endif

namespace {

std::atomic<bool> g_armed{false};
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};

inline void count_new() noexcept {
  if (g_armed.load(std::memory_order_relaxed)) g_new_calls.fetch_add(1, std::memory_order_relaxed);
}

[[maybe_unused]] inline void count_malloc() noexcept {
  if (g_armed.load(std::memory_order_relaxed)) {
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace

#if FF_ALLOC_TEST_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void __libc_free(void* p);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  count_malloc();
  return __libc_malloc(size);
}
void free(void* p) noexcept { __libc_free(p); }
void* calloc(std::size_t n, std::size_t size) noexcept {
  count_malloc();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_malloc();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_malloc();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_malloc();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_malloc();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace {

// the raw allocators behind operator new: glibc's directly, so a new is not also a malloc
void* raw_alloc(std::size_t size) noexcept {
#if FF_ALLOC_TEST_COUNT_MALLOC
  return __libc_malloc(size == 0 ? 1 : size);
#else
  return std::malloc(size == 0 ? 1 : size);
#endif
}

void* raw_aligned_alloc(std::size_t size, std::size_t alignment) noexcept {
  if (alignment < sizeof(void*)) alignment = sizeof(void*);
#if FF_ALLOC_TEST_COUNT_MALLOC
  return __libc_memalign(alignment, size == 0 ? 1 : size);
#else
  void* p = nullptr;
  return posix_memalign(&p, alignment, size == 0 ? 1 : size) == 0 ? p : nullptr;
#endif
}

void raw_free(void* p) noexcept {
#if FF_ALLOC_TEST_COUNT_MALLOC
  __libc_free(p);
#else
  std::free(p);
#endif
}

void* throwing_new(std::size_t size) {
  count_new();
  for (;;) {
    if (void* p = raw_alloc(size)) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}

void* throwing_aligned_new(std::size_t size, std::align_val_t al) {
  count_new();
  for (;;) {
    if (void* p = raw_aligned_alloc(size, static_cast<std::size_t>(al))) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}

void* nothrow_new(std::size_t size) noexcept {
  try {
    return throwing_new(size);
  } catch (...) {
    return nullptr;
  }
}

void* nothrow_aligned_new(std::size_t size, std::align_val_t al) noexcept {
  try {
    return throwing_aligned_new(size, al);
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

void* operator new(std::size_t size) { return throwing_new(size); }
void* operator new[](std::size_t size) { return throwing_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return nothrow_new(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return nothrow_new(size); }
void* operator new(std::size_t size, std::align_val_t al) { return throwing_aligned_new(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) {
  return throwing_aligned_new(size, al);
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return nothrow_aligned_new(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return nothrow_aligned_new(size, al);
}

void operator delete(void* p) noexcept { raw_free(p); }
void operator delete[](void* p) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t) noexcept { raw_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { raw_free(p); }

namespace fuzzyforce {
namespace {

using testing::paper_scenario;

// allocations seen between construction and destruction
class AllocationCounter {
 public:
  AllocationCounter() noexcept {
    g_new_calls.store(0);
    g_malloc_calls.store(0);
    g_armed.store(true);
  }
  ~AllocationCounter() { stop(); }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  void stop() noexcept { g_armed.store(false); }
  long new_calls() const noexcept { return g_new_calls.load(); }
  long malloc_calls() const noexcept { return g_malloc_calls.load(); }
  long total() const noexcept { return new_calls() + malloc_calls(); }
};

// keeps the compiler from removing an allocation whose result is unused
template <class T>
void escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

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

constexpr std::array<const char*, 5> kControllers = {"impedance", "fuzzy_unidirectional",
                                                     "fuzzy_rule_set_1", "fuzzy_rule_base",
                                                     "unidirectional"};
constexpr std::array<ContactModelType, 4> kContacts = {
    ContactModelType::kKelvinVoigt, ContactModelType::kHuntCrossley,
    ContactModelType::kRigidBilateral, ContactModelType::kRigidUnilateral};

std::vector<StepCase> all_cases() {
  std::vector<StepCase> cases;
  for (const char* ctrl : kControllers) {
    for (ContactModelType cm : kContacts) cases.push_back({ctrl, cm});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryControllerAndContact, SimulatorStepAllocation,
                         ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace fuzzyforce
