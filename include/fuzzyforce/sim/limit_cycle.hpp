#pragma once
/// \file limit_cycle.hpp
/// Chatter after the transient: a sustained oscillation of the normal force, or repeated
/// separations, anywhere in the metrics window (docs/outputs.md, `limit_cycle`).
///
/// The window is cut into segments of kSpan seconds from its start; each is kept as the extremes
/// of 1 ms bins (a fixed array: nothing is allocated while a run adds samples) and judged when it
/// ends. Left out: the samples from a disturbance's first sample to kSettle seconds after its
/// last (a pulse's own bounce and ringing is its response, not a limit cycle). A segment has a
/// limit cycle when, over its kept bins,
///  - the contact separates at least twice (repeated separations), or
///  - the force oscillates: its peak-to-peak p is at least kMinRelative f_dm (and kMinAbsolute);
///    counted with a hysteresis of p/4 about the middle of its range, it alternates high and low
///    at least kMinHalfPeriods times, half of them in each half of the segment (an oscillation that
///    starts or dies inside it is judged in the next), at half-periods whose coefficient of
///    variation is at most kMaxIrregularity (a periodic motion: noise alternates at irregular
///    intervals); and the later half swings at least kMinSustain times as far as the earlier half
///    (a ring that decays faster than about 1.4 1/s is not sustained).
/// A slow force error that follows the pose along the path (a period of seconds) gives too few
/// alternations in a segment to count. A segment shorter than kMinSpan (the window's end) is
/// judged on its separations only. The run's verdict: any segment.

#include <array>
#include <limits>

namespace fuzzyforce {

struct LimitCycle {
  bool limit_cycle = false;
  long separations = 0;     ///< separations counted (outside the disturbances' spans)
  double amplitude_N = 0.0; ///< half the peak-to-peak of f_n over the (first flagged) segment
  double period_s = 0.0;    ///< the oscillation's mean period there (0: none found)
  double t_s = std::numeric_limits<double>::quiet_NaN();  ///< start of the first flagged segment
  double span_s = 0.0;      ///< time judged (the kept bins)
};

/// Extremes of f_n over one bin, in the order they came (so one alternation inside a bin is
/// kept).
struct LimitCycleBin {
  long index = -1;  ///< bin number floor(t / width); -1: empty (skipped)
  double min_N = 0.0, max_N = 0.0;
  bool max_last = true;  ///< the maximum came after the minimum
  int separations = 0;
};

/// The verdict on one segment's bins in time order, for a target f_dm. Pure, allocation-free:
/// tests feed it bins of known signals.
LimitCycle classify_limit_cycle(const LimitCycleBin* bins, int n, double bin_width,
                                double f_dm) noexcept;

class LimitCycleDetector {
 public:
  static constexpr double kSpan = 1.0;        ///< s per segment
  static constexpr double kBinWidth = 1e-3;   ///< s
  static constexpr int kBins = 1000;          ///< kSpan / kBinWidth
  static constexpr double kSettle = 0.5;      ///< s after a disturbance left out
  static constexpr double kMinRelative = 0.1;  ///< peak-to-peak / f_dm
  static constexpr double kMinAbsolute = 0.1;  ///< peak-to-peak, N
  static constexpr int kMinHalfPeriods = 6;    ///< alternations (3 periods)
  static constexpr double kMaxIrregularity = 0.35;  ///< std / mean of the half-periods
  static constexpr double kMinSustain = 0.5;   ///< later half's peak-to-peak / earlier half's
  static constexpr double kMinSpan = 0.2;      ///< s: shorter segments judge separations only

  explicit LimitCycleDetector(double f_dm = 0.0) noexcept : f_dm_(f_dm) {}
  /// One sample at time t (s) of the metrics window, in time order; `separation` when the
  /// contact opened at this sample, `disturbed` when a disturbance force acts on it. noexcept,
  /// no heap.
  void add(double t, double fn, bool separation, bool disturbed) noexcept;
  /// The verdict over every segment (the last one judged as it stands).
  LimitCycle finish() const noexcept;

 private:
  static void merge(LimitCycle& into, const LimitCycle& segment) noexcept;
  double f_dm_;
  std::array<LimitCycleBin, kBins> bins_{};  // the current segment's, by index - first
  long segment_ = -1;        // the current segment's number
  double t0_ = std::numeric_limits<double>::quiet_NaN();  // the window's first sample
  double quiet_from_ = -std::numeric_limits<double>::infinity();  // end of the last left-out span
  LimitCycle verdict_;       // over the segments judged so far
};

}  // namespace fuzzyforce
