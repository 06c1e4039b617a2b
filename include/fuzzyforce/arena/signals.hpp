#pragma once
/// \file signals.hpp
/// The arena's metrics that are functions of a recorded normal force f_n(t) alone: the
/// first-contact overshoot and the stability detector. Pure functions on sampled signals, so
/// that tests can feed them signals with known answers.

#include <cstddef>
#include <vector>

namespace fuzzyforce::arena {

/// First contact of an approach (the tool starts off the surface and moves toward it).
struct Overshoot {
  bool contact = false;    ///< f_n > 0 at some sample
  double t_contact = 0.0;  ///< s: the first sample with f_n > 0
  double peak_N = 0.0;     ///< N: the largest f_n in [t_contact, t_contact + window]
  /// N: peak_N - f_dm when positive, else 0: how far the first impact overshoots the target
  double overshoot_N = 0.0;
  double overshoot_pct = 0.0;  ///< 100 overshoot_N / f_dm
};

/// The overshoot of the first contact over f_dm within `window` seconds of it. `t` and `fn`
/// have the same length, t increasing. No contact: Overshoot{} (contact = false).
Overshoot first_contact_overshoot(const std::vector<double>& t, const std::vector<double>& fn,
                                  double f_dm, double window);

/// Stability over a run [from, t_end] (t_end: the last sample): the envelope
/// A(a, b) = max |f_n - f_dm| over samples with a <= t <= b; the run is stable when it did not
/// fault and A(t_end - span, t_end) <= growth * max(A(from, from + span), tolerance): a growing
/// oscillation makes the late envelope many times wider than the early one, a decaying or
/// steady one does not. The factor `growth` (> 1) leaves room for a force error that follows
/// the pose along the path (the arm's apparent mass changes along the paper's circle), and the
/// tolerance in N keeps a run that settles to nearly nothing from being judged on noise.
struct Stability {
  double early_N = 0.0;  ///< A(from, from + span)
  double late_N = 0.0;   ///< A(t_end - span, t_end)
  bool stable = false;
};
Stability stability(const std::vector<double>& t, const std::vector<double>& fn, double f_dm,
                    double from, double span, double tolerance, double growth, bool faulted);

}  // namespace fuzzyforce::arena
