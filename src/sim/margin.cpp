#include "fuzzyforce/sim/margin.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzyforce/core/bisect.hpp"
#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {

MarginResult contact_margin(const Scenario& base, const MarginOptions& opt) {
  if (opt.disturbance >= base.disturbances.size()) {
    throw ScenarioError(fmt::format("{}: disturbances[{}]: the margin needs this disturbance, "
                                    "found {} disturbances",
                                    base.source, opt.disturbance, base.disturbances.size()));
  }
  const auto& d = base.disturbances[opt.disturbance];
  Scenario sc = base;
  sc.disturbances[opt.disturbance].magnitude = 0.0;
  Simulator sim(sc);
  double t_first = std::numeric_limits<double>::infinity();
  for (const auto& x : sc.disturbances) t_first = std::min(t_first, x.start);
  MetricsAccumulator acc(sc.metrics.from, sc.force.desired, sc.force.max, t_first);
  acc.add(sim.sample(), 0.0);
  const double dt = sc.simulation.dt;
  const long k_pulse = std::min(sim.total_steps(), static_cast<long>(std::floor(d.start / dt)));
  const long k_end = std::min(sim.total_steps(),
                              std::lround((d.start + d.duration + opt.settle) / dt));
  MarginResult r;
  // the prefix before the pulse is the same for every trial: simulate it once
  if (step_until(sim, k_pulse, &acc) != Status::kOk) {
    r.failed = true;
    r.opens_without_disturbance = true;
    r.bracketed = true;
    return r;
  }
  if (acc.separations() > 0) {
    r.opens_without_disturbance = true;
    r.bracketed = true;
    return r;
  }
  const Simulator::Snapshot snap = sim.snapshot();
  const MetricsAccumulator acc0 = acc;
  auto opens = [&](double magnitude) {
    sim.restore(snap);
    sim.set_disturbance_magnitude(opt.disturbance, magnitude);
    MetricsAccumulator a = acc0;
    ++r.runs;
    bool separated = false;
    const Status st = step_until(sim, k_end, &a, [&](const Simulator&) {
      separated = a.separations() > 0;
      return !separated;
    });
    if (st != Status::kOk) {
      r.failed = true;
      return true;
    }
    return separated;
  };
  if (opens(0.0)) {
    r.opens_without_disturbance = true;
    r.bracketed = true;
    return r;
  }
  double lo = 0.0, hi = opt.first_guess;
  while (!opens(hi)) {
    lo = hi;
    hi *= 2.0;
    if (hi > opt.max_magnitude) {
      r.low = lo;
      r.high = std::numeric_limits<double>::infinity();
      r.margin = std::numeric_limits<double>::infinity();
      return r;
    }
  }
  // the doubling leaves lo = 0 or lo = hi / 2, so hi - lo stays exact and every probe is the
  // correctly rounded midpoint, (lo + hi) / 2 to the bit (see the contract of bisect)
  const BisectResult b = bisect(opens, lo, hi, {.rel_tol = opt.rel_tol});
  r.low = b.lo;
  r.high = b.hi;
  r.margin = b.hi;
  r.bracketed = true;
  return r;
}

}  // namespace fuzzyforce
