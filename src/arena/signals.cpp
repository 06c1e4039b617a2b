#include "fuzzyforce/arena/signals.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzyforce::arena {

Overshoot first_contact_overshoot(const std::vector<double>& t, const std::vector<double>& fn,
                                  double f_dm, double window) {
  Overshoot o;
  const std::size_t n = std::min(t.size(), fn.size());
  std::size_t i = 0;
  while (i < n && !(fn[i] > 0.0)) ++i;
  if (i == n) return o;
  o.contact = true;
  o.t_contact = t[i];
  for (; i < n && t[i] <= o.t_contact + window; ++i) o.peak_N = std::max(o.peak_N, fn[i]);
  o.overshoot_N = std::max(0.0, o.peak_N - f_dm);
  o.overshoot_pct = f_dm > 0.0 ? 100.0 * o.overshoot_N / f_dm : 0.0;
  return o;
}

Stability stability(const std::vector<double>& t, const std::vector<double>& fn, double f_dm,
                    double from, double span, double tolerance, double growth, bool faulted) {
  Stability s;
  const std::size_t n = std::min(t.size(), fn.size());
  if (n == 0) return s;
  const double t_end = t[n - 1];
  for (std::size_t i = 0; i < n; ++i) {
    const double dev = std::isfinite(fn[i]) ? std::abs(fn[i] - f_dm) : HUGE_VAL;
    if (t[i] >= from && t[i] <= from + span) s.early_N = std::max(s.early_N, dev);
    if (t[i] >= t_end - span) s.late_N = std::max(s.late_N, dev);
  }
  s.stable = !faulted && s.late_N <= growth * std::max(s.early_N, tolerance);
  return s;
}

}  // namespace fuzzyforce::arena
