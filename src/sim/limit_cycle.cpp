#include "fuzzyforce/sim/limit_cycle.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzyforce {

namespace {

using D = LimitCycleDetector;

struct Range {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  void add(const LimitCycleBin& b) noexcept {
    lo = std::min(lo, b.min_N);
    hi = std::max(hi, b.max_N);
  }
  double span() const noexcept { return hi > lo ? hi - lo : 0.0; }
};

// the mean and the coefficient of variation of the intervals between successive times, online
struct Intervals {
  long turns = 0;
  double last = 0.0, mean = 0.0, m2 = 0.0;  // Welford over the intervals
  void add(double t) noexcept {
    if (turns++ > 0) {
      const double d = t - last;
      const double k = static_cast<double>(turns - 1);
      const double delta = d - mean;
      mean += delta / k;
      m2 += delta * (d - mean);
    }
    last = t;
  }
  double cv() const noexcept {
    const long k = turns - 1;
    if (k < 1 || !(mean > 0.0)) return HUGE_VAL;
    return std::sqrt(m2 / static_cast<double>(k)) / mean;
  }
};

}  // namespace

LimitCycle classify_limit_cycle(const LimitCycleBin* bins, int n, double w, double f_dm) noexcept {
  LimitCycle out;
  long first = -1, last = -1, kept = 0;
  for (int i = 0; i < n; ++i) {
    if (bins[i].index < 0) continue;
    if (first < 0) first = bins[i].index;
    last = bins[i].index;
    ++kept;
  }
  if (kept == 0) return out;
  out.span_s = static_cast<double>(kept) * w;
  Range all, early, late;
  const double t_mid = 0.5 * static_cast<double>(first + last + 1) * w;
  for (int i = 0; i < n; ++i) {
    const LimitCycleBin& b = bins[i];
    if (b.index < 0) continue;
    out.separations += b.separations;
    all.add(b);
    (static_cast<double>(b.index) * w < t_mid ? early : late).add(b);
  }
  out.amplitude_N = 0.5 * all.span();
  const bool repeated_separations = out.separations >= 2;
  if (out.span_s < D::kMinSpan) {
    out.limit_cycle = repeated_separations;
    return out;
  }
  // alternations between above mid + h and below mid - h, the extremes of each bin in their order
  const double p = all.span();
  const double mid = 0.5 * (all.lo + all.hi), h = 0.25 * p;
  int state = 0;  // +1 high, -1 low, 0 not yet either
  Intervals turns;
  long early_turns = 0;  // before t_mid: the oscillation fills both halves
  const auto visit = [&](double v, double t) {
    const int now = v > mid + h ? 1 : (v < mid - h ? -1 : 0);
    if (now == 0 || now == state) return;
    if (state != 0) {
      turns.add(t);
      early_turns += t < t_mid ? 1 : 0;
    }
    state = now;
  };
  for (int i = 0; i < n; ++i) {
    const LimitCycleBin& b = bins[i];
    if (b.index < 0) continue;
    const double t0 = static_cast<double>(b.index) * w;
    visit(b.max_last ? b.min_N : b.max_N, t0 + 0.25 * w);
    visit(b.max_last ? b.max_N : b.min_N, t0 + 0.75 * w);
  }
  const long half = D::kMinHalfPeriods / 2;
  const bool oscillates = p >= std::max(D::kMinRelative * std::abs(f_dm), D::kMinAbsolute) &&
                          early_turns >= half && turns.turns - early_turns >= half &&
                          late.span() >= D::kMinSustain * early.span() &&
                          turns.cv() <= D::kMaxIrregularity;
  if (oscillates) out.period_s = 2.0 * turns.mean;
  out.limit_cycle = repeated_separations || oscillates;
  if (out.limit_cycle) out.t_s = static_cast<double>(first) * w;
  return out;
}

void LimitCycleDetector::merge(LimitCycle& into, const LimitCycle& s) noexcept {
  into.separations += s.separations;
  into.span_s += s.span_s;
  if (s.limit_cycle && !into.limit_cycle) {
    into.limit_cycle = true;
    into.amplitude_N = s.amplitude_N;
    into.period_s = s.period_s;
    into.t_s = s.t_s;
  }
}

void LimitCycleDetector::add(double t, double fn, bool separation, bool disturbed) noexcept {
  if (std::isnan(t0_)) t0_ = t;
  const long segment = static_cast<long>(std::floor((t - t0_) / kSpan));
  if (segment != segment_) {
    if (segment_ >= 0) merge(verdict_, classify_limit_cycle(bins_.data(), kBins, kBinWidth, f_dm_));
    bins_.fill(LimitCycleBin{});
    segment_ = segment;
  }
  if (disturbed) quiet_from_ = t + kSettle;
  if (disturbed || t < quiet_from_) return;
  // bins counted from the segment's start, numbered on the absolute time axis
  const double t_seg = t0_ + static_cast<double>(segment) * kSpan;
  const int slot = std::clamp(static_cast<int>((t - t_seg) / kBinWidth), 0, kBins - 1);
  LimitCycleBin& b = bins_[static_cast<std::size_t>(slot)];
  if (b.index < 0) {
    b = LimitCycleBin{static_cast<long>(std::floor(t_seg / kBinWidth)) + slot, fn, fn, true, 0};
  } else if (fn > b.max_N) {
    b.max_N = fn;
    b.max_last = true;
  } else if (fn < b.min_N) {
    b.min_N = fn;
    b.max_last = false;
  }
  b.separations += separation ? 1 : 0;
}

LimitCycle LimitCycleDetector::finish() const noexcept {
  LimitCycle v = verdict_;
  if (segment_ >= 0) merge(v, classify_limit_cycle(bins_.data(), kBins, kBinWidth, f_dm_));
  return v;
}

}  // namespace fuzzyforce
