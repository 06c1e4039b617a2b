/// \file heightfield.cpp
/// The heightfield surface: the CSV reader, the natural bicubic spline, the Newton projection
/// (heightfield.hpp has the conventions).

#include "fuzzyforce/geometry/heightfield.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "frame3d.hpp"

namespace fuzzyforce {

namespace {

using geometry_detail::fill_curvature;
using geometry_detail::fill_frame;
using geometry_detail::fill_invalid3;
using geometry_detail::tangent_frame;

/// Largest CSV file read (a 2048 x 2048 grid of 12-character numbers is 50 MB).
constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t{64} << 20;
/// Iteration cap of the projection: it converges in 2 to 5 Newton steps near the surface.
constexpr int kMaxProjectionIterations = 64;
/// Halvings of a step before the line search gives up (the step is then below rounding).
constexpr int kMaxHalvings = 40;
/// Armijo constant of the backtracking line search.
constexpr double kArmijo = 1e-4;
/// A Newton step shorter than this many grid spacings is taken whole: so close to the solution
/// the squared distance changes by less than its rounding and cannot judge the step.
constexpr double kTrustedStep = 1e-7;
/// The projection stops once a step moves (x, y) by less than a few ulps.
constexpr double kStopStep = 4.0 * std::numeric_limits<double>::epsilon();

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string read_text(const std::string& path, std::uintmax_t max_bytes, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(
        fmt::format("{}: expected {}, found a file that cannot be read", path, what));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::uintmax_t>(size) > max_bytes) {
    throw std::invalid_argument(fmt::format("{}: expected {} of at most {} bytes, found {} bytes",
                                            path, what, max_bytes, static_cast<long long>(size)));
  }
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), size);
  if (!in)
    throw std::invalid_argument(fmt::format("{}: expected {}, found a read error", path, what));
  return text;
}

/// Slopes m of the natural cubic spline through n >= 2 equally spaced values f (spacing h):
/// 2 m_0 + m_1 = 3 (f_1 - f_0) / h, m_{i-1} + 4 m_i + m_{i+1} = 3 (f_{i+1} - f_{i-1}) / h,
/// m_{n-2} + 2 m_{n-1} = 3 (f_{n-1} - f_{n-2}) / h (second derivative 0 at both ends), by the
/// Thomas algorithm (the matrix is strictly diagonally dominant). `c` is scratch of size n.
void natural_slopes(const double* f, long stride, int n, double h, double* m, long mstride,
                    std::vector<double>& c) {
  const auto F = [&](int i) { return f[i * stride]; };
  const auto M = [&](int i) -> double& { return m[i * mstride]; };
  c.resize(static_cast<std::size_t>(n));
  // forward sweep: row i becomes m_i + c_i m_{i+1} = M(i)
  double diag = 2.0;
  c[0] = 1.0 / diag;
  M(0) = 3.0 * (F(1) - F(0)) / h / diag;
  for (int i = 1; i < n; ++i) {
    const bool last = i == n - 1;
    const double rhs = last ? 3.0 * (F(i) - F(i - 1)) / h : 3.0 * (F(i + 1) - F(i - 1)) / h;
    diag = (last ? 2.0 : 4.0) - c[static_cast<std::size_t>(i - 1)];
    c[static_cast<std::size_t>(i)] = last ? 0.0 : 1.0 / diag;
    M(i) = (rhs - M(i - 1)) / diag;
  }
  for (int i = n - 2; i >= 0; --i) M(i) -= c[static_cast<std::size_t>(i)] * M(i + 1);
}

/// Cubic Hermite basis on [0, 1] in the order (value at 0, slope at 0, value at 1, slope at 1)
/// and its first two derivatives.
void hermite(double t, double* b0, double* b1, double* b2) noexcept {
  const double t2 = t * t;
  const double t3 = t2 * t;
  b0[0] = 2.0 * t3 - 3.0 * t2 + 1.0;
  b0[1] = t3 - 2.0 * t2 + t;
  b0[2] = -2.0 * t3 + 3.0 * t2;
  b0[3] = t3 - t2;
  b1[0] = 6.0 * t2 - 6.0 * t;
  b1[1] = 3.0 * t2 - 4.0 * t + 1.0;
  b1[2] = -6.0 * t2 + 6.0 * t;
  b1[3] = 3.0 * t2 - 2.0 * t;
  b2[0] = 12.0 * t - 6.0;
  b2[1] = 6.0 * t - 4.0;
  b2[2] = -12.0 * t + 6.0;
  b2[3] = 6.0 * t - 2.0;
}

}  // namespace

HeightGrid read_height_csv(const std::string& path) {
  constexpr std::string_view kWhat = "a CSV grid of heights (m)";
  const std::string text = read_text(path, kMaxCsvBytes, kWhat);
  HeightGrid grid;
  int first_line = 0;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = trim(std::string_view(text).substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    int count = 0;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string_view field = trim(line.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      ++count;
      std::string_view digits = field;
      if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (field.empty()) {
        throw std::invalid_argument(
            fmt::format("{}:{}: column {}: expected a number (a height in m), found an empty field",
                        path, line_no, count));
      }
      if (ec != std::errc() || ptr != digits.data() + digits.size() || !std::isfinite(value)) {
        throw std::invalid_argument(
            fmt::format("{}:{}: column {}: expected a finite number (a height in m), found '{}'",
                        path, line_no, count, field));
      }
      grid.heights.push_back(value);
      if (static_cast<long>(grid.heights.size()) > kMaxHeightNodes) {
        throw std::invalid_argument(fmt::format("{}:{}: expected at most {} heights, found more",
                                                path, line_no, kMaxHeightNodes));
      }
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (grid.rows == 0) {
      grid.columns = count;
      first_line = line_no;
    } else if (count != grid.columns) {
      throw std::invalid_argument(
          fmt::format("{}:{}: expected {} comma-separated heights (as many as the first row, line "
                      "{}), found {}",
                      path, line_no, grid.columns, first_line, count));
    }
    ++grid.rows;
  }
  if (grid.rows < 2 || grid.columns < 2) {
    throw std::invalid_argument(fmt::format(
        "{}: expected a grid of at least 2 x 2 heights (lines of comma-separated numbers), found "
        "{} row(s) of {}",
        path, grid.rows, grid.columns));
  }
  return grid;
}

Heightfield::Heightfield(const HeightGrid& grid, const Eigen::Vector3d& origin,
                         const Eigen::Vector2d& spacing, Solid solid)
    : nx_(grid.columns),
      ny_(grid.rows),
      origin_(origin),
      dx_(spacing.x()),
      dy_(spacing.y()),
      side_(solid == Solid::kInside ? 1.0 : -1.0) {
  constexpr std::string_view kWhere = "make_heightfield";
  if (grid.columns < 2 || grid.rows < 2 ||
      static_cast<long>(grid.columns) * grid.rows > kMaxHeightNodes) {
    throw SpecError(std::string(kWhere),
                    fmt::format("grid must have at least 2 columns and 2 rows and at most {} "
                                "nodes (got {} x {})",
                                kMaxHeightNodes, grid.columns, grid.rows));
  }
  const std::size_t nodes = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (grid.heights.size() != nodes) {
    throw SpecError(std::string(kWhere),
                    fmt::format("heights must have columns x rows = {} values (got {})", nodes,
                                grid.heights.size()));
  }
  for (std::size_t k = 0; k < nodes; ++k) {
    if (!std::isfinite(grid.heights[k])) {
      throw SpecError(std::string(kWhere),
                      fmt::format("heights must be finite (got {} at column {}, row {})",
                                  grid.heights[k], k % static_cast<std::size_t>(nx_),
                                  k / static_cast<std::size_t>(nx_)));
    }
  }
  geometry_detail::require_finite3(kWhere, "origin", origin);
  geometry_detail::require_positive3(kWhere, "spacing dx", spacing.x());
  geometry_detail::require_positive3(kWhere, "spacing dy", spacing.y());
  geometry_detail::require_solid3(kWhere, solid);

  // the tensor-product spline: slopes along the rows, along the columns, then the twist as the
  // column spline of the row slopes (the two orders give the same twist: the fits commute)
  f_ = grid.heights;
  fx_.assign(nodes, 0.0);
  fy_.assign(nodes, 0.0);
  fxy_.assign(nodes, 0.0);
  std::vector<double> scratch;
  for (int j = 0; j < ny_; ++j) {
    const long row = static_cast<long>(j) * nx_;
    natural_slopes(f_.data() + row, 1, nx_, dx_, fx_.data() + row, 1, scratch);
  }
  for (int i = 0; i < nx_; ++i) {
    natural_slopes(f_.data() + i, nx_, ny_, dy_, fy_.data() + i, nx_, scratch);
    natural_slopes(fx_.data() + i, nx_, ny_, dy_, fxy_.data() + i, nx_, scratch);
  }
}

void Heightfield::patch(double u, double v, double* d) const noexcept {
  const int i = std::min(static_cast<int>(u), nx_ - 2);
  const int j = std::min(static_cast<int>(v), ny_ - 2);
  const double t = u - i;
  const double w = v - j;
  double a[3][4], b[3][4];
  hermite(t, a[0], a[1], a[2]);
  hermite(w, b[0], b[1], b[2]);
  // coefficients C[k][l] of the basis products: k along x (value, dx slope at i; at i + 1), l
  // along y likewise
  double C[4][4];
  for (int k = 0; k < 4; ++k) {
    for (int l = 0; l < 4; ++l) {
      const std::size_t node = static_cast<std::size_t>(j + l / 2) * static_cast<std::size_t>(nx_) +
                               static_cast<std::size_t>(i + k / 2);
      const bool sx = k % 2 == 1;
      const bool sy = l % 2 == 1;
      C[k][l] =
          sx ? (sy ? fxy_[node] * dx_ * dy_ : fx_[node] * dx_) : (sy ? fy_[node] * dy_ : f_[node]);
    }
  }
  // derivative (ax, by) = sum_kl C_kl a^(ax)_k b^(by)_l / (dx^ax dy^by)
  const double per_x[3] = {1.0, 1.0 / dx_, 1.0 / (dx_ * dx_)};
  const double per_y[3] = {1.0, 1.0 / dy_, 1.0 / (dy_ * dy_)};
  const auto derivative = [&](int ax, int by) {
    double s = 0.0;
    for (int k = 0; k < 4; ++k) {
      double row = 0.0;
      for (int l = 0; l < 4; ++l) row += C[k][l] * b[by][l];
      s += a[ax][k] * row;
    }
    return s * per_x[ax] * per_y[by];
  };
  d[0] = derivative(0, 0);
  d[1] = derivative(1, 0);
  d[2] = derivative(0, 1);
  d[3] = derivative(1, 1);
  d[4] = derivative(2, 0);
  d[5] = derivative(0, 2);
  d[6] = derivative(2, 1);
  d[7] = derivative(1, 2);
}

HeightSample Heightfield::height(double x, double y) const noexcept {
  const double u = (x - origin_.x()) / dx_;
  const double v = (y - origin_.y()) / dy_;
  // nearest grid point (a NaN goes to 0 and stays NaN through the offsets)
  const double umax = nx_ - 1;
  const double vmax = ny_ - 1;
  const double uc = u > 0.0 ? (u < umax ? u : umax) : 0.0;
  const double vc = v > 0.0 ? (v < vmax ? v : vmax) : 0.0;
  const bool in_x = u == uc;
  const bool in_y = v == vc;
  const double ox = in_x ? 0.0 : (u - uc) * dx_;
  const double oy = in_y ? 0.0 : (v - vc) * dy_;
  double P[8];
  patch(uc, vc, P);
  // P, P_x, P_y, P_xy, P_xx, P_yy, P_xxy, P_xyy; beyond an edge the first-order expansion across it
  HeightSample s;
  s.z = origin_.z() + P[0] + P[1] * ox + P[2] * oy + P[3] * ox * oy;
  s.hx = P[1] + P[3] * oy;
  s.hy = P[2] + P[3] * ox;
  s.hxy = P[3];
  s.hxx = in_x ? P[4] + P[6] * oy : 0.0;
  s.hyy = in_y ? P[5] + P[7] * ox : 0.0;
  return s;
}

void Heightfield::query(const VectorX& p, SurfaceQuery& out) const noexcept {
  if (p.size() != 3 || !p.allFinite()) {
    fill_invalid3(out);
    return;
  }
  const double px = p(0), py = p(1), pz = p(2);
  const double scale = std::max(dx_, dy_);
  // minimise phi = |(x, y, z(x, y)) - p|^2 / 2 from the vertical foot
  double x = px, y = py;
  HeightSample s = height(x, y);
  double e = s.z - pz;
  double phi = 0.5 * e * e;
  for (int it = 0; it < kMaxProjectionIterations; ++it) {
    const double gx = (x - px) + e * s.hx;
    const double gy = (y - py) + e * s.hy;
    // Newton matrix of phi; where it is not positive definite, the Gauss-Newton one (always is)
    double a = 1.0 + s.hx * s.hx + e * s.hxx;
    double b = s.hx * s.hy + e * s.hxy;
    double c = 1.0 + s.hy * s.hy + e * s.hyy;
    double det = a * c - b * b;
    if (!(a > 0.0 && det > 1e-12 * a * c)) {
      a = 1.0 + s.hx * s.hx;
      b = s.hx * s.hy;
      c = 1.0 + s.hy * s.hy;
      det = a * c - b * b;
    }
    const double sx = -(c * gx - b * gy) / det;
    const double sy = -(a * gy - b * gx) / det;
    const double slope = gx * sx + gy * sy;
    const double length = std::hypot(sx, sy);
    const bool trusted = length <= kTrustedStep * scale;
    double t = 1.0;
    bool accepted = false;
    double xn = x, yn = y, en = e, phin = phi;
    HeightSample sn = s;
    for (int k = 0; k < kMaxHalvings; ++k) {
      xn = x + t * sx;
      yn = y + t * sy;
      sn = height(xn, yn);
      en = sn.z - pz;
      phin = 0.5 * ((xn - px) * (xn - px) + (yn - py) * (yn - py) + en * en);
      if (trusted || phin <= phi + kArmijo * t * slope) {
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    if (!accepted) break;  // no decrease left to find: converged to rounding
    x = xn;
    y = yn;
    s = sn;
    e = en;
    phi = phin;
    if (t * length <= kStopStep * (scale + std::abs(x) + std::abs(y))) break;
  }

  // outward normal: the graph's upward normal (-h_x, -h_y, 1) / W, flipped for a solid above
  const double W = std::hypot(1.0, s.hx, s.hy);
  const Eigen::Vector3d n = side_ * Eigen::Vector3d(-s.hx / W, -s.hy / W, 1.0 / W);
  const Eigen::Vector3d c(x, y, s.z);
  const double d = n.dot(c - p.head<3>());
  out.distance = d;
  out.closest.resize(3);
  out.closest = c;
  Eigen::Vector3d t1, t2;
  tangent_frame(n, side_, t1, t2);
  fill_frame(n, t1, t2, out);
  // shape operator in the tangent basis: a tangent t has graph coordinates (t_x, t_y), and its
  // normal curvature is -n^T r_tt = -side t_xy^T Hess(h) t_xy / W
  const double k = -side_ / W;
  const auto form = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return k * (s.hxx * u.x() * v.x() + s.hxy * (u.x() * v.y() + u.y() * v.x()) +
                s.hyy * u.y() * v.y());
  };
  fill_curvature(form(t1, t1), form(t1, t2), form(t2, t2), d, out);
}

std::unique_ptr<Surface> make_heightfield(const HeightGrid& grid, const Eigen::Vector3d& origin,
                                          const Eigen::Vector2d& spacing, Solid solid) {
  return std::make_unique<Heightfield>(grid, origin, spacing, solid);
}

}  // namespace fuzzyforce
