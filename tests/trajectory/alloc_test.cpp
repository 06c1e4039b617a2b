// Zero allocation in Trajectory::evaluate, proven by counting (the scheme of
// tests/sim/alloc_test.cpp, reduced): while armed, the replaced operator new (plain and aligned;
// libstdc++'s array and nothrow forms call these) and malloc, calloc, realloc, aligned_alloc,
// posix_memalign and memalign (forwarded to glibc's own; left to the sanitizer under ASan)
// count every call. Every type, planar and spatial, projected and not.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <vector>

#include "fuzzyforce/geometry/surface.hpp"
#include "trajectory/check.hpp"
#include "trajectory/local_surfaces.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define FF_TRAJ_ALLOC_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FF_TRAJ_ALLOC_COUNT_MALLOC 0
#endif
#endif
#ifndef FF_TRAJ_ALLOC_COUNT_MALLOC
#define FF_TRAJ_ALLOC_COUNT_MALLOC 1
#endif

namespace {

std::atomic<bool> g_armed{false};
std::atomic<long> g_calls{0};

inline void count() noexcept {
  if (g_armed.load(std::memory_order_relaxed)) g_calls.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#if FF_TRAJ_ALLOC_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void __libc_free(void* p);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void free(void* p) noexcept { __libc_free(p); }
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace {

// the allocators behind operator new: glibc's directly, so a new is not also counted as a malloc
void* raw_alloc(std::size_t size, std::size_t alignment) noexcept {
  if (alignment < sizeof(void*)) alignment = sizeof(void*);
#if FF_TRAJ_ALLOC_COUNT_MALLOC
  return __libc_memalign(alignment, size == 0 ? 1 : size);
#else
  void* p = nullptr;
  return posix_memalign(&p, alignment, size == 0 ? 1 : size) == 0 ? p : nullptr;
#endif
}

void raw_free(void* p) noexcept {
#if FF_TRAJ_ALLOC_COUNT_MALLOC
  __libc_free(p);
#else
  std::free(p);
#endif
}

void* counted_new(std::size_t size, std::size_t alignment) {
  count();
  for (;;) {
    if (void* p = raw_alloc(size, alignment)) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}

}  // namespace

void* operator new(std::size_t size) { return counted_new(size, alignof(std::max_align_t)); }
void* operator new(std::size_t size, std::align_val_t al) {
  return counted_new(size, static_cast<std::size_t>(al));
}
void operator delete(void* p) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { raw_free(p); }

namespace fuzzyforce {
namespace {

// allocations between arm() and the returned count
class Counter {
 public:
  Counter() noexcept {
    g_calls.store(0);
    g_armed.store(true);
  }
  ~Counter() { g_armed.store(false); }
  Counter(const Counter&) = delete;
  Counter& operator=(const Counter&) = delete;
  long stop() noexcept {
    g_armed.store(false);
    return g_calls.load();
  }
};

template <class T>
void escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

// the counter sees what it must: new, new[], aligned new, a vector, malloc
TEST(TrajectoryAllocations, CounterSeesAllocations) {
  {
    Counter c;
    auto* p = new double[4];
    escape(p);
    const long n = c.stop();
    delete[] p;
    EXPECT_EQ(n, 1);
  }
  {
    Counter c;
    auto* p = new (std::align_val_t{64}) double[8];
    escape(p);
    const long n = c.stop();
    ::operator delete[](p, std::align_val_t{64});
    EXPECT_EQ(n, 1);
  }
  {
    Counter c;
    std::vector<double> v(100, 1.0);
    escape(v.data());
    EXPECT_GE(c.stop(), 1);
  }
#if FF_TRAJ_ALLOC_COUNT_MALLOC
  {
    Counter c;
    void* p = std::malloc(32);
    escape(p);
    const long n = c.stop();
    std::free(p);
    EXPECT_EQ(n, 1);
  }
#endif
}

TEST(TrajectoryAllocations, EvaluateAllocatesNothing) {
  const testing::LocalSphere sphere(Eigen::Vector3d(0.5, 0.0, 0.0), 0.2);
  const auto ellipse = make_ellipse({0.8, -0.4}, {0.3, 0.2}, 0.3, Solid::kInside);
  std::vector<TrajectorySpec> specs3, specs2;
  {
    TrajectorySpec s;
    s.type = TrajectoryType::kCircle;
    s.center = {0.5, 0.0, 0.15};
    s.radius = 0.1;
    s.angular_velocity = 1.0;
    specs3.push_back(s);
    s.normal = {0.1, 0.2, 1.0};
    specs3.push_back(s);
    s = TrajectorySpec{};
    s.type = TrajectoryType::kRaster;
    s.origin = {0.42, -0.08, 0.2};
    s.u = {1.0, 0.0, 0.0};
    s.v = {0.0, 1.0, 0.0};
    s.length = s.width = 0.16;
    s.lane_spacing = 0.04;
    s.speed = 0.05;
    s.ramp_time = 1.0;
    specs3.push_back(s);
    s = TrajectorySpec{};
    s.type = TrajectoryType::kWaypoints;
    s.points = {{0.5, 0.0, 0.25}, {0.6, 0.1, 0.18}, {0.45, 0.12, 0.2}};
    s.durations = {1.0, 2.0};
    specs3.push_back(s);
    s.durations.clear();
    s.time_law = TimeLaw::kTrapezoidal;
    s.max_velocity = 0.05;
    s.max_acceleration = 0.2;
    specs3.push_back(s);
    s = TrajectorySpec{};
    s.type = TrajectoryType::kLine;
    s.start = {0.4, -0.1, 0.22};
    s.velocity = {0.03, 0.02, 0.0};
    specs3.push_back(s);
    s = TrajectorySpec{};
    s.type = TrajectoryType::kHold;
    s.point = {0.52, 0.03, 0.25};
    specs3.push_back(s);
    s = TrajectorySpec{};
    s.center = {0.8, -0.4};
    s.radius = 0.25;
    s.angular_velocity = 1.0;
    specs2.push_back(s);
  }
  for (int dim : {2, 3}) {
    const Surface* surface = dim == 3 ? static_cast<const Surface*>(&sphere) : ellipse.get();
    for (TrajectorySpec spec : dim == 3 ? specs3 : specs2) {
      for (bool project : {false, true}) {
        spec.project = project;
        const Trajectory tr(spec, dim, surface);
        Reference ref = make_reference(dim);
        double sum = 0.0;
        Counter c;
        for (int i = 0; i < 2000; ++i) {
          tr.evaluate(0.01 * i - 1.0, ref);
          sum += ref.a.sum();
        }
        const long n = c.stop();
        EXPECT_EQ(n, 0) << "type " << static_cast<int>(spec.type) << " dim " << dim << " project "
                        << project;
        EXPECT_TRUE(std::isfinite(sum));
      }
    }
  }
}

}  // namespace
}  // namespace fuzzyforce
