#include "link_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "fuzzyforce/core/types.hpp"

namespace fuzzyforce::link_geometry {

// the link-workpiece check: samples along a link, then golden-section steps around the best
constexpr int kLinkSamples = 9;
constexpr int kGoldenSteps = 24;

double signed_distance(const Surface& surface, const Eigen::Vector3d& p, SurfaceQuery& q) noexcept {
  VectorX x(surface.dim());
  for (int i = 0; i < surface.dim(); ++i) x[i] = p[i];
  surface.query(x, q);
  return q.distance;
}

// The largest d(p) + r over the segment a..b (d the signed distance, 1-Lipschitz): a value
// <= 0 when the capsule stays out; refined (golden section around the best of kLinkSamples
// samples) only where it could exceed `need`, else a lower bound of it.
double capsule_depth(const Surface& surface, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     double r, double need, SurfaceQuery& q) noexcept {
  const double len = (b - a).norm();
  const auto at = [&](double u) { return signed_distance(surface, a + u * (b - a), q); };
  const double mid = at(0.5);
  if (mid + r + 0.5 * len <= std::min(0.0, need)) return mid + r;  // nowhere near the part
  int best = 0;
  double f_best = -HUGE_VAL;
  for (int j = 0; j < kLinkSamples; ++j) {
    const double f = j == (kLinkSamples - 1) / 2 ? mid : at(double(j) / (kLinkSamples - 1));
    if (f > f_best) f_best = f, best = j;
  }
  const double h = len / (kLinkSamples - 1);
  const double d = f_best + r;
  // between samples d rises at most h / 2 above them: refine for the sign or a deeper maximum
  if (!((d <= 0.0 && d + 0.5 * h > 0.0) || d + 0.5 * h > need)) return d;
  constexpr double kGolden = 0.6180339887498949;
  double lo = std::max(0.0, double(best - 1) / (kLinkSamples - 1));
  double hi = std::min(1.0, double(best + 1) / (kLinkSamples - 1));
  double u1 = hi - kGolden * (hi - lo), u2 = lo + kGolden * (hi - lo);
  double f1 = at(u1), f2 = at(u2);
  for (int k = 0; k < kGoldenSteps; ++k) {
    if (f1 < f2) {
      lo = u1, u1 = u2, f1 = f2;
      u2 = lo + kGolden * (hi - lo);
      f2 = at(u2);
    } else {
      hi = u2, u2 = u1, f2 = f1;
      u1 = hi - kGolden * (hi - lo);
      f1 = at(u1);
    }
  }
  return std::max({f_best, f1, f2}) + r;
}

// Whether the capsule a..b of radius r reaches into the solid (d + r > 0 somewhere on the axis,
// d 1-Lipschitz), by bisection: a piece whose midpoint is farther out than its half-length is
// pruned, the first point inside ends the search; pieces shorter than 2^-kSignLevels of the
// link count as out (a graze of less than that). `seen` gets the largest d + r evaluated (a
// lower bound of the depth). Few queries far from the part (one) and inside it (the first hit).
constexpr int kSignLevels = 14;
bool capsule_inside(const Surface& surface, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    double r, SurfaceQuery& q, double& seen) noexcept {
  const double len = (b - a).norm();
  std::array<std::pair<double, int>, 2 * kSignLevels + 4> stack;  // (piece start, level)
  int top = 0;
  stack[top++] = {0.0, 0};
  while (top > 0) {
    const auto [lo, level] = stack[--top];
    const double w = std::ldexp(1.0, -level);  // the piece's length, in link lengths
    const double d = signed_distance(surface, a + (lo + 0.5 * w) * (b - a), q) + r;
    seen = std::max(seen, d);
    if (d > 0.0) return true;
    if (d + 0.5 * w * len <= 0.0 || level >= kSignLevels) continue;
    stack[top++] = {lo + 0.5 * w, level + 1};
    stack[top++] = {lo, level + 1};
  }
  return false;
}

// Whether the solid is bounded (a disc, a ball, a closed mesh): no kind that extends without end
// (a line, a plane, a heightfield, a cylinder) and outside the solid far away in each of the 26
// directions of a cube's neighbours. A link below an unbounded solid (a robot's base under a
// tilted plane) is inside the model, not inside a real part.
bool bounded_solid(const Surface& surface, SurfaceQuery& q) {
  for (const char* kind : {"line", "plane", "heightfield", "cylinder"}) {
    if (std::string(surface.type_name()) == kind) return false;
  }
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        if ((i != 0 || j != 0 || k != 0) && (surface.dim() == 3 || k == 0) &&
            signed_distance(surface, 1e3 * Eigen::Vector3d(i, j, k), q) > 0.0) {
          return false;
        }
      }
    }
  }
  return true;
}

}  // namespace fuzzyforce::link_geometry
