// Zero allocation in Trajectory::evaluate, proven by counting (tests/support/allocation_counter.hpp:
// every operator new and, outside ASan, every malloc-family call while armed). Every type, planar
// and spatial, projected and not.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <vector>

#include "fuzzyforce/geometry/surface.hpp"
#include "trajectory/check.hpp"
#include "trajectory/local_surfaces.hpp"

#include "support/allocation_counter.hpp"

namespace fuzzyforce {
namespace {

using testing::escape;

// allocations between construction and stop() (new and, outside ASan, malloc alike)
class Counter {
 public:
  long stop() noexcept {
    c_.stop();
    return c_.total();
  }

 private:
  testing::AllocationCounter c_;
};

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
#if FF_ALLOC_TEST_COUNT_MALLOC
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
