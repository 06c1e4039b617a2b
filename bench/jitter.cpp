// Worst-case timing of the controller: 10^6 FuzzyUnidirectionalController::update calls on a
// ring of random inputs, each timed alone with std::chrono::steady_clock. Prints a summary and
// writes it as JSON to argv[1] (if given). No real-time priority or CPU pinning is requested, so
// the tail includes whatever the OS does to an ordinary process.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "bench_inputs.hpp"
#include "fuzzyforce/control/fuzzy.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::int64_t ns(Clock::duration d) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
}

// value at quantile p of sorted samples (nearest rank)
std::int64_t quantile(const std::vector<std::int64_t>& sorted, double p) {
  const auto n = static_cast<double>(sorted.size());
  auto k = static_cast<std::size_t>(p * n);
  if (k >= sorted.size()) k = sorted.size() - 1;
  return sorted[k];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fuzzyforce;
  constexpr std::size_t kUpdates = 1'000'000;
  constexpr std::size_t kWarmup = 10'000;
  const auto model = std::make_shared<const Planar2Link>(Planar2LinkParams{});
  const Planar2Link& arm = *model;
  FuzzyUnidirectionalController ctrl(model, bench::kTargets, bench::kInertia,
                                     fuzzy::RuleSetParams{});
  ctrl.activate();
  const std::vector<ControlInput> inputs = bench::control_inputs(arm);
  ControlOutput out = make_control_output(arm);
  std::vector<std::int64_t> t(kUpdates);
  long failures = 0;
  double sink = 0.0;

  for (std::size_t k = 0; k < kWarmup; ++k) {
    failures += ctrl.update(inputs[k & bench::kMask], out) != Status::kOk;
  }
  failures = 0;
  for (std::size_t k = 0; k < kUpdates; ++k) {
    const ControlInput& in = inputs[k & bench::kMask];
    const auto t0 = Clock::now();
    failures += ctrl.update(in, out) != Status::kOk;
    const auto t1 = Clock::now();
    sink += out.tau[0];
    t[k] = ns(t1 - t0);
  }
  // the cost of the timing itself: two back-to-back clock reads
  std::vector<std::int64_t> overhead(100'000);
  for (auto& o : overhead) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    o = ns(t1 - t0);
  }
  std::sort(overhead.begin(), overhead.end());

  const double mean =
      static_cast<double>(std::accumulate(t.begin(), t.end(), std::int64_t{0})) / kUpdates;
  std::vector<std::int64_t> sorted = t;
  std::sort(sorted.begin(), sorted.end());
  const std::int64_t p50 = quantile(sorted, 0.5), p99 = quantile(sorted, 0.99),
                     p999 = quantile(sorted, 0.999), p9999 = quantile(sorted, 0.9999);
  const std::int64_t mn = sorted.front(), mx = sorted.back();
  const auto over_10us =
      std::count_if(t.begin(), t.end(), [](std::int64_t v) { return v > 10'000; });
  const std::int64_t clock_overhead = quantile(overhead, 0.5);

  std::printf("fuzzy_unidirectional update, %zu calls (after %zu warm-up calls)\n", kUpdates,
              kWarmup);
  std::printf(
      "  min %lld ns, median %lld ns, mean %.1f ns, p99 %lld ns, p99.9 %lld ns, "
      "p99.99 %lld ns, max %lld ns\n",
      static_cast<long long>(mn), static_cast<long long>(p50), mean, static_cast<long long>(p99),
      static_cast<long long>(p999), static_cast<long long>(p9999), static_cast<long long>(mx));
  std::printf(
      "  updates over 10 us: %lld; clock read pair overhead (median) %lld ns; "
      "failures %ld; checksum %.3g\n",
      static_cast<long long>(over_10us), static_cast<long long>(clock_overhead), failures, sink);

  if (argc > 1) {
    std::ofstream f(argv[1]);
    f << "{\n"
      << "  \"controller\": \"fuzzy_unidirectional\",\n"
      << "  \"updates\": " << kUpdates << ",\n"
      << "  \"warmup\": " << kWarmup << ",\n"
      << "  \"min_ns\": " << mn << ",\n"
      << "  \"median_ns\": " << p50 << ",\n"
      << "  \"mean_ns\": " << mean << ",\n"
      << "  \"p99_ns\": " << p99 << ",\n"
      << "  \"p999_ns\": " << p999 << ",\n"
      << "  \"p9999_ns\": " << p9999 << ",\n"
      << "  \"max_ns\": " << mx << ",\n"
      << "  \"over_10us\": " << over_10us << ",\n"
      << "  \"clock_overhead_ns\": " << clock_overhead << ",\n"
      << "  \"failures\": " << failures << "\n"
      << "}\n";
    if (!f) {
      std::fprintf(stderr, "cannot write %s\n", argv[1]);
      return 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
