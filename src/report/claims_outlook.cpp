// "What would make the claims hold" of report.md, computed from the margin studies and the slope
// runs of `fuzzyforce reproduce huang2003`; markdown.cpp only formats it
#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzyforce/report/markdown.hpp"
#include "fuzzyforce/report/study.hpp"
#include "markdown_detail.hpp"

namespace fuzzyforce {

using namespace report_detail;

ClaimsOutlook claims_outlook(const ReportData& rd) {
  ClaimsOutlook o;
  o.pulse = rd.fuzzy.disturbances.at(0).magnitude;
  o.m_m = main_mm(rd, "impedance");
  o.inertia_grid = st::inertia_grid(o.m_m);
  const double pulse = o.pulse, mm0 = o.m_m;
  const auto& grid_i = o.inertia_grid;
  // claim 1: the impedance margin at the printed m_m against the printed pulse
  for (const auto& v : rd.variants) {
    const MarginResult* r = find_margin(rd, "impedance", v.key, "m_m", mm0);
    if (!r || !r->bracketed || r->opens_without_disturbance) continue;
    if (r->margin <= pulse) o.any_below = true;
    // margin x m_m is constant on a rigid contact (the closed form); the m_m that brings the
    // margin down to the pulse under that scaling, with the measured products as evidence
    InertiaNeeded n;
    n.variant = v.key;
    n.margin = r->margin;
    for (double mm : grid_i) {
      const MarginResult* q = find_margin(rd, "impedance", v.key, "m_m", mm);
      if (q && q->bracketed && std::isfinite(q->margin)) n.products.push_back(q->margin * mm);
    }
    n.m_m = mm0 * r->margin / pulse;
    o.needed.push_back(std::move(n));
  }
  // claims 1 and 2 together: the fuzzy margin must exceed the impedance one
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const auto grid_f = st::inertia_grid(main_mm(rd, "fuzzy"));
  const auto ratio = [&](const MarginResult* a, const MarginResult* b) {
    if (a && b && a->bracketed && b->bracketed && a->margin > 0 && std::isfinite(a->margin) &&
        std::isfinite(b->margin)) {
      lo = std::min(lo, b->margin / a->margin);
      hi = std::max(hi, b->margin / a->margin);
    }
  };
  for (const auto& v : rd.variants) {
    for (std::size_t i = 0; i < grid_i.size(); ++i) {
      ratio(find_margin(rd, "impedance", v.key, "m_m", grid_i[i]),
            find_margin(rd, "fuzzy", v.key, "m_m", grid_f[i]));
    }
    for (double k : st::kSlopes) {
      ratio(find_margin(rd, "impedance", v.key, "m_m", mm0),
            find_margin(rd, "fuzzy", v.key, "k_p", k));
    }
  }
  o.ratio_lo = lo;
  o.ratio_hi = hi;
  // claim 5: where d_m covers at least 10 % of [d_s, d_b]
  const auto& z = rd.fuzzy.controller.fuzzy;
  for (const auto& v : rd.variants) {
    for (const auto& c : slope_cases(rd, v.key)) {
      const Metrics& m = metrics_of(rd, c.run);
      if (m.dm_max - m.dm_min >= 0.1 * (z.d_big - z.d_small)) {
        o.adapting.push_back({v.key, c.label, m.dm_min, m.dm_max});
      }
    }
  }
  return o;
}

}  // namespace fuzzyforce
