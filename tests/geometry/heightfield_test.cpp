/// \file heightfield_test.cpp
/// The heightfield: the CSV reader and its errors, interpolation of the grid, planes reproduced
/// exactly (inside and outside the grid), a smooth plate against its defining function (height,
/// slopes, distance, normal, curvature), C2 continuity across cells and edges, derivatives
/// against central differences, the solid side, no allocation, make_surface and the shipped plate.

#include "fuzzyforce/geometry/heightfield.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/geometry/surface3d.hpp"
#include "support/temp_dir.hpp"
#include "geometry/allocations.hpp"
#include "geometry/check3d.hpp"

namespace fuzzyforce {
namespace {

namespace fs = std::filesystem;
using test::expect_derivatives;
using test::expect_well_formed;
using test::h3;
using test::n3;
using test::query3;

constexpr std::uint64_t kSeed = 20240612;

using fuzzyforce::testing::TempDir;

std::string error_of_csv(const std::string& path) {
  try {
    read_height_csv(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

/// The defining function of the test plate: three Gaussian bumps (+3, -2, +2.5 mm) well inside
/// a 0.4 m square, with its derivatives.
struct Bumps {
  struct Bump {
    double cx, cy, a, sigma;
  };
  std::vector<Bump> bumps{
      {0.15, 0.15, 3e-3, 0.03}, {0.26, 0.22, -2e-3, 0.03}, {0.2, 0.28, 2.5e-3, 0.025}};
  HeightSample at(double x, double y) const {
    HeightSample s;
    s.z = 0.0;
    for (const Bump& b : bumps) {
      const double u = x - b.cx, v = y - b.cy, s2 = b.sigma * b.sigma;
      const double g = b.a * std::exp(-(u * u + v * v) / (2.0 * s2));
      s.z += g;
      s.hx += -u / s2 * g;
      s.hy += -v / s2 * g;
      s.hxx += (u * u / s2 - 1.0) / s2 * g;
      s.hyy += (v * v / s2 - 1.0) / s2 * g;
      s.hxy += u * v / (s2 * s2) * g;
    }
    return s;
  }
  /// The grid of n x n nodes over [0, 0.4]^2.
  HeightGrid grid(int n) const {
    HeightGrid g;
    g.columns = g.rows = n;
    const double h = 0.4 / (n - 1);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) g.heights.push_back(at(i * h, j * h).z);
    }
    return g;
  }
};

const Eigen::Vector3d kOrigin(0.3, -0.2, 0.05);

/// The closest point of p on the graph z = z0 + f by the test's own Gauss-Newton on the defining
/// function (started at `start`), returned with its distance.
Eigen::Vector3d project_on_function(const Bumps& f, const Eigen::Vector3d& p, Eigen::Vector2d xy) {
  for (int it = 0; it < 100; ++it) {
    const HeightSample s = f.at(xy.x() - kOrigin.x(), xy.y() - kOrigin.y());
    const double e = kOrigin.z() + s.z - p.z();
    const Eigen::Vector2d g(xy.x() - p.x() + e * s.hx, xy.y() - p.y() + e * s.hy);
    Eigen::Matrix2d K;
    K << 1 + s.hx * s.hx + e * s.hxx, s.hx * s.hy + e * s.hxy, s.hx * s.hy + e * s.hxy,
        1 + s.hy * s.hy + e * s.hyy;
    const Eigen::Vector2d step = -K.ldlt().solve(g);
    xy += step;
    if (step.norm() < 1e-16) break;
  }
  const HeightSample s = f.at(xy.x() - kOrigin.x(), xy.y() - kOrigin.y());
  return {xy.x(), xy.y(), kOrigin.z() + s.z};
}

// ---- the CSV file
// --------------------------------------------------------------------------------

TEST(HeightfieldCsv, ReadsRowsAlongY) {
  TempDir dir;
  const std::string path =
      dir.write("grid.csv", "# heights in m\n\n0, 0.001, +2e-3\r\n  1e-3 ,0.0,-0.004\n\n# end\n");
  const HeightGrid g = read_height_csv(path);
  EXPECT_EQ(g.columns, 3);
  EXPECT_EQ(g.rows, 2);
  const std::vector<double> expected{0.0, 0.001, 0.002, 0.001, 0.0, -0.004};
  EXPECT_EQ(g.heights, expected);
}

TEST(HeightfieldCsv, EachProblemIsOneLineWithItsPlace) {
  TempDir dir;
  struct Bad {
    const char* text;
    const char* message;  // after "PATH"
  };
  const Bad cases[] = {
      {"0,1\n0,x\n", ":2: column 2: expected a finite number (a height in m), found 'x'"},
      {"0,1\n0,\n", ":2: column 2: expected a number (a height in m), found an empty field"},
      {"0,1,2\n# c\n0,1\n",
       ":3: expected 3 comma-separated heights (as many as the first row, line 1), found 2"},
      {"0,1\nnan,1\n", ":2: column 1: expected a finite number (a height in m), found 'nan'"},
      {"0,1\n1e999,1\n", ":2: column 1: expected a finite number (a height in m), found '1e999'"},
      {"0;1\n0;1\n", ":1: column 1: expected a finite number (a height in m), found '0;1'"},
      {"0,1,2\n",
       ": expected a grid of at least 2 x 2 heights (lines of comma-separated numbers), "
       "found 1 row(s) of 3"},
      {"0\n1\n2\n",
       ": expected a grid of at least 2 x 2 heights (lines of comma-separated "
       "numbers), found 3 row(s) of 1"},
      {"",
       ": expected a grid of at least 2 x 2 heights (lines of comma-separated numbers), found 0 "
       "row(s) of 0"},
  };
  for (const Bad& b : cases) {
    const std::string path = dir.write("bad.csv", b.text);
    const std::string message = error_of_csv(path);
    EXPECT_EQ(message, path + b.message) << b.text;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_EQ(error_of_csv("/nonexistent/plate.csv"),
            "/nonexistent/plate.csv: expected a CSV grid of heights (m), found a file that cannot "
            "be read");
}

// ---- the spline
// ----------------------------------------------------------------------------------

TEST(HeightfieldSpline, InterpolatesTheGrid) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  HeightGrid g;
  g.columns = 7;
  g.rows = 5;
  for (int k = 0; k < 35; ++k) g.heights.push_back(0.01 * unit(rng));
  const Heightfield hf(g, kOrigin, {0.02, 0.03}, Solid::kInside);
  for (int j = 0; j < g.rows; ++j) {
    for (int i = 0; i < g.columns; ++i) {
      const HeightSample s = hf.height(kOrigin.x() + 0.02 * i, kOrigin.y() + 0.03 * j);
      EXPECT_NEAR(s.z, kOrigin.z() + g.heights[static_cast<std::size_t>(j * 7 + i)], 1e-16)
          << i << ", " << j;
    }
  }
}

// a plane sampled on the grid is reproduced exactly, inside the grid and beyond it
TEST(HeightfieldSpline, ReproducesPlanesEverywhere) {
  const double a = 0.01, b = 0.2, c = -0.35;  // h = a + b x + c y (grid coordinates from x0, y0)
  HeightGrid g;
  g.columns = 6;
  g.rows = 4;
  const Eigen::Vector2d spacing(0.05, 0.04);
  for (int j = 0; j < g.rows; ++j) {
    for (int i = 0; i < g.columns; ++i) g.heights.push_back(a + b * i * 0.05 + c * j * 0.04);
  }
  for (Solid solid : {Solid::kInside, Solid::kOutside}) {
    const Heightfield hf(g, kOrigin, spacing, solid);
    // the same plane: through the origin's height a, normal (-b, -c, 1) for a solid below
    const auto plane = make_plane(kOrigin + Eigen::Vector3d(0, 0, a), {-b, -c, 1.0}, solid);
    std::mt19937_64 rng(kSeed + 1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 400; ++i) {
      // the grid covers [0, 0.25] x [0, 0.12]; sample from -0.2 to 0.45 and -0.2 to 0.32
      const Eigen::Vector3d p =
          kOrigin + Eigen::Vector3d(0.125 + 0.325 * unit(rng), 0.06 + 0.26 * unit(rng),
                                    0.01 + 0.05 * unit(rng));
      const SurfaceQuery q = query3(hf, p);
      const SurfaceQuery r = query3(*plane, p);
      expect_well_formed(q, p);
      EXPECT_NEAR(q.distance, r.distance, 1e-15) << p.transpose();
      EXPECT_LE((q.closest - r.closest).norm(), 1e-14);
      EXPECT_LE((q.normal - r.normal).norm(), 1e-14);
      EXPECT_NEAR(q.curvature, 0.0, 1e-12);
      EXPECT_LE(q.hessian.norm(), 1e-11);
    }
  }
}

// the plate against the function it samples
TEST(HeightfieldSpline, FollowsItsDefiningFunction) {
  const Bumps f;
  constexpr int kNodes = 161;  // 2.5 mm spacing
  const double h = 0.4 / (kNodes - 1);
  const Heightfield hf(f.grid(kNodes), kOrigin, {h, h}, Solid::kInside);
  std::mt19937_64 rng(kSeed + 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // the spline's error: (5/384) h^4 f'''' ~ 1e-8 m, h^3 f'''' / 24 ~ 4e-6 on slopes, h^2 f'''' / 12
  // ~ 1e-2 1/m on second derivatives (f'''' ~ 3 a / sigma^4 = 2.3e4 1/m^3)
  double worst_z = 0.0, worst_slope = 0.0, worst_second = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double x = 0.4 * unit(rng), y = 0.4 * unit(rng);
    const HeightSample s = hf.height(kOrigin.x() + x, kOrigin.y() + y);
    const HeightSample e = f.at(x, y);
    worst_z = std::max(worst_z, std::abs(s.z - kOrigin.z() - e.z));
    worst_slope = std::max({worst_slope, std::abs(s.hx - e.hx), std::abs(s.hy - e.hy)});
    worst_second = std::max(
        {worst_second, std::abs(s.hxx - e.hxx), std::abs(s.hxy - e.hxy), std::abs(s.hyy - e.hyy)});
  }
  EXPECT_LT(worst_z, 1e-8);
  EXPECT_LT(worst_slope, 1e-5);
  EXPECT_LT(worst_second, 3e-2);

  // points within 5 mm of the plate: the query against the function's own closest point
  double worst_d = 0.0, worst_n = 0.0, worst_k = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double x = 0.05 + 0.3 * unit(rng), y = 0.05 + 0.3 * unit(rng);
    const Eigen::Vector3d p(kOrigin.x() + x, kOrigin.y() + y,
                            kOrigin.z() + f.at(x, y).z + 0.01 * (unit(rng) - 0.5));
    const SurfaceQuery q = query3(hf, p);
    expect_well_formed(q, p);
    const Eigen::Vector3d c = project_on_function(f, p, q.closest.head<2>());
    const HeightSample e = f.at(c.x() - kOrigin.x(), c.y() - kOrigin.y());
    const double W = std::sqrt(1.0 + e.hx * e.hx + e.hy * e.hy);
    const Eigen::Vector3d n(-e.hx / W, -e.hy / W, 1.0 / W);
    const double d = n.dot(c - p);
    // mean curvature of a graph, positive on a bump (solid below)
    const double k =
        -((1 + e.hy * e.hy) * e.hxx - 2 * e.hx * e.hy * e.hxy + (1 + e.hx * e.hx) * e.hyy) /
        (2.0 * W * W * W);
    worst_d = std::max(worst_d, std::abs(q.distance - d));
    worst_n = std::max(worst_n, (n3(q) - n).norm());
    worst_k = std::max(worst_k, std::abs(q.curvature - k));
  }
  EXPECT_LT(worst_d, 1e-8);
  EXPECT_LT(worst_n, 1e-5);
  EXPECT_LT(worst_k, 1e-2);

  // brute force: no point of a fine sampling of the function is nearer than the query's distance
  for (int i = 0; i < 20; ++i) {
    const double x = 0.1 + 0.2 * unit(rng), y = 0.1 + 0.2 * unit(rng);
    const Eigen::Vector3d p(kOrigin.x() + x, kOrigin.y() + y, kOrigin.z() + 0.004 * unit(rng));
    const SurfaceQuery q = query3(hf, p);
    double best = std::numeric_limits<double>::infinity();
    for (double u = -0.006; u <= 0.006; u += 5e-5) {
      for (double v = -0.006; v <= 0.006; v += 5e-5) {
        const double z = kOrigin.z() + f.at(x + u, y + v).z;
        best = std::min(best, Eigen::Vector3d(u, v, z - p.z()).norm());
      }
    }
    EXPECT_LE(std::abs(q.distance), best + 3e-8) << p.transpose();
    EXPECT_GE(std::abs(q.distance), best - 2e-6) << p.transpose();  // the sampling's own error
  }
}

// value, slopes and second derivatives agree on both sides of every cell boundary and of the
// grid's edges (C2), and beyond an edge the surface is the edge's tangent plane
TEST(HeightfieldSpline, IsTwiceContinuouslyDifferentiable) {
  std::mt19937_64 rng(kSeed + 3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  HeightGrid g;
  g.columns = 6;
  g.rows = 5;
  for (int k = 0; k < 30; ++k) g.heights.push_back(0.005 * unit(rng));
  const double dx = 0.04, dy = 0.05;
  const Heightfield hf(g, kOrigin, {dx, dy}, Solid::kInside);
  // a C1 spline would jump by ~1e-3 here in 1e-3 h'', a C0 one by ~0.1 in h'
  constexpr double kEps = 1e-12;
  const auto jump = [&](double x0, double y0, double ex, double ey) {
    const HeightSample a = hf.height(x0 - kEps * ex, y0 - kEps * ey);
    const HeightSample b = hf.height(x0 + kEps * ex, y0 + kEps * ey);
    return std::max({std::abs(a.z - b.z) / 1e-3, std::abs(a.hx - b.hx), std::abs(a.hy - b.hy),
                     1e-3 * std::abs(a.hxx - b.hxx), 1e-3 * std::abs(a.hxy - b.hxy),
                     1e-3 * std::abs(a.hyy - b.hyy)});
  };
  double worst = 0.0;
  for (int i = 0; i <= 5; ++i) {  // x = x_i, every line of nodes along y, and the two edges
    for (int s = 0; s < 20; ++s) {
      const double y = kOrigin.y() + 0.2 * (0.5 + 0.6 * unit(rng));
      worst = std::max(worst, jump(kOrigin.x() + i * dx, y, 1.0, 0.0));
    }
  }
  for (int j = 0; j <= 4; ++j) {
    for (int s = 0; s < 20; ++s) {
      const double x = kOrigin.x() + 0.2 * (0.5 + 0.6 * unit(rng));
      worst = std::max(worst, jump(x, kOrigin.y() + j * dy, 0.0, 1.0));
    }
  }
  EXPECT_LT(worst, 1e-7);

  // beyond the x = x0 edge: h(x0 - s, y) = h(x0, y) - s h_x(x0, y), no curvature across it
  for (int s = 0; s < 20; ++s) {
    const double y = kOrigin.y() + 0.1 + 0.1 * unit(rng);
    const HeightSample edge = hf.height(kOrigin.x(), y);
    const HeightSample out = hf.height(kOrigin.x() - 0.07, y);
    EXPECT_NEAR(out.z, edge.z - 0.07 * edge.hx, 1e-15);
    EXPECT_NEAR(out.hx, edge.hx, 1e-15);
    EXPECT_EQ(out.hxx, 0.0);
    EXPECT_NEAR(edge.hxx, 0.0, 1e-12);  // the natural end condition
  }
}

// ---- the surface
// -----------------------------------------------------------------------------------

Heightfield plate(Solid solid) {
  const Bumps f;
  constexpr int kNodes = 81;
  return Heightfield(f.grid(kNodes), kOrigin, {0.005, 0.005}, solid);
}

TEST(HeightfieldSurface, DerivativesMatchFiniteDifferences) {
  for (Solid solid : {Solid::kInside, Solid::kOutside}) {
    const Heightfield hf = plate(solid);
    std::mt19937_64 rng(kSeed + 4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 300; ++i) {
      // over the plate and 0.1 m beyond its edges, within 8 mm of it
      const double x = -0.1 + 0.6 * unit(rng), y = -0.1 + 0.6 * unit(rng);
      const HeightSample s = hf.height(kOrigin.x() + x, kOrigin.y() + y);
      const Eigen::Vector3d p(kOrigin.x() + x, kOrigin.y() + y, s.z + 0.016 * (unit(rng) - 0.5));
      const SurfaceQuery q = query3(hf, p);
      expect_well_formed(q, p, 1e-13);
      expect_derivatives(hf, p, 1e-6, 1e-8, 1e-4);
      EXPECT_NEAR(test::curvature_from_hessian(q), q.curvature, 1e-9);
      // the closest point's own query: d = 0 there, and the curvature is -trace(H) / 2
      const SurfaceQuery on = query3(hf, q.closest.head<3>());
      EXPECT_NEAR(on.distance, 0.0, 1e-15);
      EXPECT_NEAR(on.curvature, -0.5 * h3(on).trace(), 1e-9);
      EXPECT_NEAR(on.curvature, q.curvature, 1e-9);
    }
  }
}

TEST(HeightfieldSurface, SolidSideFlipsSigns) {
  const Heightfield in = plate(Solid::kInside);
  const Heightfield out = plate(Solid::kOutside);
  std::mt19937_64 rng(kSeed + 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p =
        kOrigin + Eigen::Vector3d(0.4 * unit(rng), 0.4 * unit(rng), 0.01 * (unit(rng) - 0.5));
    const SurfaceQuery qi = query3(in, p);
    const SurfaceQuery qo = query3(out, p);
    EXPECT_EQ(qo.distance, -qi.distance);
    EXPECT_EQ(qo.closest, qi.closest);
    EXPECT_EQ(qo.normal, -qi.normal);
    EXPECT_NEAR(qo.curvature, -qi.curvature, 1e-12);
    EXPECT_LE((qo.hessian + qi.hessian).norm(), 1e-9 * (1.0 + qi.hessian.norm()));
    // below the plate is inside the solid of kInside
    EXPECT_EQ(qi.distance > 0.0, p.z() < in.height(p.x(), p.y()).z) << p.transpose();
  }
}

TEST(HeightfieldSurface, QueryDoesNotAllocateOrThrowAndRefusesBadPoints) {
  const Heightfield hf = plate(Solid::kInside);
  SurfaceQuery q;
  const VectorX p = test::vec3(kOrigin + Eigen::Vector3d(0.15, 0.15, 0.004));
  static_assert(noexcept(hf.query(p, q)));
  const long before = test::allocation_count();
  for (int i = 0; i < 100; ++i) hf.query(p, q);
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_EQ(hf.dim(), 3);
  EXPECT_STREQ(hf.type_name(), "heightfield");
  for (const VectorX& bad :
       {VectorX(test::vec3({0.1, std::numeric_limits<double>::quiet_NaN(), 0.0})),
        VectorX(VectorX::Zero(2))}) {
    hf.query(bad, q);
    EXPECT_TRUE(std::isnan(q.distance));
    EXPECT_TRUE(q.hessian.hasNaN());
  }
  // far away, still finite and on the correct side
  hf.query(test::vec3({1e6, -1e6, 1e3}), q);
  EXPECT_TRUE(q.closest.allFinite() && q.hessian.allFinite());
  EXPECT_LT(q.distance, 0.0);
}

TEST(HeightfieldSurface, RejectsBadArguments) {
  HeightGrid g;
  g.columns = g.rows = 2;
  g.heights = {0, 0, 0, 0};
  EXPECT_NO_THROW(Heightfield(g, kOrigin, {0.1, 0.1}, Solid::kInside));
  EXPECT_THROW(Heightfield(g, kOrigin, {0.0, 0.1}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(Heightfield(g, kOrigin, {0.1, -1.0}, Solid::kInside), std::invalid_argument);
  EXPECT_THROW(Heightfield(g, {0, 0, std::nan("")}, {0.1, 0.1}, Solid::kInside),
               std::invalid_argument);
  EXPECT_THROW(Heightfield(g, kOrigin, {0.1, 0.1}, static_cast<Solid>(3)), std::invalid_argument);
  HeightGrid short_grid = g;
  short_grid.heights.pop_back();
  EXPECT_THROW(Heightfield(short_grid, kOrigin, {0.1, 0.1}, Solid::kInside), std::invalid_argument);
  HeightGrid line = g;
  line.columns = 4;
  line.rows = 1;
  EXPECT_THROW(Heightfield(line, kOrigin, {0.1, 0.1}, Solid::kInside), std::invalid_argument);
  HeightGrid inf = g;
  inf.heights[2] = std::numeric_limits<double>::infinity();
  try {
    Heightfield(inf, kOrigin, {0.1, 0.1}, Solid::kInside);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "make_heightfield: heights must be finite (got inf at column 0, row 1)");
  }
}

// ---- make_surface and the shipped plate
// -------------------------------------------------------------

TEST(HeightfieldBuild, MakeSurfaceReadsTheFileAndNamesItInErrors) {
  TempDir dir;
  SurfaceSpec spec;
  spec.type = "heightfield";
  spec.file = dir.write("plate.csv", "0,0,0\n0,0.01,0\n0,0,0\n");
  spec.origin = {0.1, 0.2, 0.3};
  spec.spacing = {0.05, 0.05};
  const auto surface = make_surface(spec);
  EXPECT_STREQ(surface->type_name(), "heightfield");
  // the middle node is 1 cm high: a point 1 cm above it is 1 cm off the surface
  const SurfaceQuery q = query3(*surface, {0.15, 0.25, 0.32});
  EXPECT_NEAR(q.distance, -0.01, 1e-15);
  EXPECT_LE((n3(q) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);

  spec.file = dir.write("ragged.csv", "0,0,0\n0,0.01\n");
  try {
    make_surface(spec);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "surface.file: " + spec.file +
                  ":2: expected 3 comma-separated heights (as many as the first row, line 1), "
                  "found 2");
  }
  spec.spacing = {0.05};
  EXPECT_THROW(make_surface(spec), std::invalid_argument);
}

TEST(HeightfieldBuild, ShippedPlateIsAnUnevenPlate) {
  const std::string path = std::string(FF_SOURCE_DIR) + "/workpieces/plate.csv";
  const HeightGrid g = read_height_csv(path);
  // workpieces/README.md: 81 x 81 nodes at 5 mm, a 0.4 m square, bumps of a few mm
  EXPECT_EQ(g.columns, 81);
  EXPECT_EQ(g.rows, 81);
  double lo = 0.0, hi = 0.0;
  for (double h : g.heights) {
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  EXPECT_GT(hi - lo, 2e-3);
  EXPECT_LT(hi - lo, 1e-2);
  const Heightfield hf(g, {0.0, 0.0, 0.0}, {0.005, 0.005}, Solid::kInside);
  std::mt19937_64 rng(kSeed + 6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(0.4 * unit(rng), 0.4 * unit(rng), 0.01 * (unit(rng) - 0.5));
    expect_derivatives(hf, p, 1e-6, 1e-8, 1e-4);
  }
}

}  // namespace
}  // namespace fuzzyforce
