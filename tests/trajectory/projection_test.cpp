// projection onto the surface (trajectory.project): the reference lands on the surface, its
// velocity is tangent, its acceleration satisfies the constraint's second derivative, and both
// are the time derivatives of the projected position; on a torus (curvature changing along the
// surface) the difference quotient of dH/dt is needed and measured
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/surface.hpp"
#include "trajectory/check.hpp"
#include "trajectory/local_surfaces.hpp"

namespace fuzzyforce {
namespace {

using testing::at;

TrajectorySpec projected(TrajectorySpec s) {
  s.project = true;
  return s;
}

TrajectorySpec circle3(std::vector<double> c, double R, std::vector<double> n, double w = 0.9) {
  TrajectorySpec s;
  s.type = TrajectoryType::kCircle;
  s.center = std::move(c);
  s.radius = R;
  s.angular_velocity = w;
  s.phase = 0.3;
  s.normal = std::move(n);
  return s;
}

TrajectorySpec raster3(std::vector<double> origin, double size, double spacing) {
  TrajectorySpec s;
  s.type = TrajectoryType::kRaster;
  s.origin = std::move(origin);
  s.u = {1.0, 0.0, 0.0};
  s.v = {0.0, 1.0, 0.0};
  s.length = size;
  s.width = size;
  s.lane_spacing = spacing;
  s.speed = 0.05;
  s.ramp_time = 1.0;
  return s;
}

TrajectorySpec waypoints3(std::vector<std::vector<double>> points) {
  TrajectorySpec s;
  s.type = TrajectoryType::kWaypoints;
  s.points = std::move(points);
  s.durations = std::vector<double>(s.points.size() - 1, 1.5);
  return s;
}

TrajectorySpec line3(std::vector<double> start, std::vector<double> velocity) {
  TrajectorySpec s;
  s.type = TrajectoryType::kLine;
  s.start = std::move(start);
  s.velocity = std::move(velocity);
  return s;
}

TrajectorySpec hold3(std::vector<double> p) {
  TrajectorySpec s;
  s.type = TrajectoryType::kHold;
  s.point = std::move(p);
  return s;
}

// the instants to check a trajectory at: spread over its motion, no difference quotient across a
// raster's or a waypoint's jerk step
std::vector<double> instants_of(const TrajectorySpec& s, double h) {
  const double end = s.type == TrajectoryType::kRaster      ? testing::raster_schedule(s).end
                     : s.type == TrajectoryType::kWaypoints ? 1.5 * (s.points.size() - 1)
                                                            : 6.0;
  std::vector<double> switches;
  if (s.type == TrajectoryType::kRaster) switches = testing::raster_schedule(s).joins();
  if (s.type == TrajectoryType::kWaypoints) {
    for (std::size_t i = 0; i < s.points.size(); ++i) switches.push_back(1.5 * i);
  }
  return testing::away_from(testing::instants(0.0, end, 301), switches, h);
}

struct Worst {
  double landing = 0.0, tangency = 0.0, constraint = 0.0, fd_v = 0.0, fd_a = 0.0;
};

// on the surface (|d| < 1e-12), v_d tangent, n^T a_d = v_d^T H(x_d) v_d (d(c(t)) = 0 twice
// differentiated), and the central differences of x_d and v_d
Worst check_projection(const Surface& surface, const TrajectorySpec& spec) {
  const int dim = surface.dim();
  const Trajectory tr(projected(spec), dim, &surface);
  EXPECT_TRUE(tr.projected());
  SurfaceQuery q = make_surface_query(dim);
  Worst w;
  const double h = 1e-5;
  const std::vector<double> times = instants_of(spec, h);
  for (double t : times) {
    SCOPED_TRACE(::testing::Message() << "t " << t);
    const Reference r = at(tr, t);
    surface.query(r.x, q);
    w.landing = std::max(w.landing, std::abs(q.distance));
    w.tangency = std::max(w.tangency, std::abs(q.normal.dot(r.v)));
    w.constraint = std::max(w.constraint, std::abs(q.normal.dot(r.a) - r.v.dot(q.hessian * r.v)));
  }
  const testing::FdErrors fd = testing::expect_fd(tr, times, h, 1e-9, 1e-8);
  w.fd_v = fd.v;
  w.fd_a = fd.a;
  EXPECT_LT(w.landing, 1e-12);
  EXPECT_LT(w.tangency, 1e-12);
  // the difference quotient of dH/dt enters here (measured: 1e-12 on the sphere and plane, 2e-11
  // on the torus, 2e-10 on the ellipse, whose closest point is Newton's)
  EXPECT_LT(w.constraint, 1e-9);
  return w;
}

struct Case {
  std::string name;
  std::shared_ptr<const Surface> surface;
  TrajectorySpec spec;
};

std::vector<Case> cases() {
  using testing::LocalPlane;
  using testing::LocalSphere;
  using testing::LocalTorus;
  const auto sphere = std::make_shared<LocalSphere>(Eigen::Vector3d(0.5, 0.0, 0.0), 0.2);
  const auto cavity = std::make_shared<LocalSphere>(Eigen::Vector3d(0.5, 0.0, 0.2), 0.5, false);
  const auto torus = std::make_shared<LocalTorus>(0.4, 0.1);
  const auto plane =
      std::make_shared<LocalPlane>(Eigen::Vector3d(0.5, 0.0, 0.1), Eigen::Vector3d(0.2, -0.3, 1.0));
  return {
      // a circle in a plane cutting the sphere (inside it: d > 0), one above it (d < 0)
      {"sphere_circle_inside", sphere, circle3({0.5, 0.0, 0.15}, 0.1, {0.0, 0.0, 1.0})},
      {"sphere_circle_tilted", sphere, circle3({0.55, 0.05, 0.22}, 0.08, {0.3, 0.1, 1.0})},
      {"sphere_raster_cap", sphere, raster3({0.42, -0.08, 0.2}, 0.16, 0.04)},
      {"sphere_waypoints", sphere,
       waypoints3({{0.5, 0.0, 0.25}, {0.6, 0.1, 0.18}, {0.45, 0.12, 0.2}, {0.4, -0.1, 0.21}})},
      {"sphere_line", sphere, line3({0.4, -0.1, 0.22}, {0.03, 0.02, 0.0})},
      {"sphere_hold", sphere, hold3({0.52, 0.03, 0.25})},
      {"cavity_circle", cavity, circle3({0.5, 0.0, -0.25}, 0.15, {0.0, 0.0, 1.0})},
      {"torus_raster", torus, raster3({0.3, -0.1, 0.12}, 0.2, 0.05)},
      {"torus_waypoints", torus,
       waypoints3({{0.33, 0.0, 0.12}, {0.45, 0.05, 0.1}, {0.5, 0.2, 0.0}, {0.3, 0.3, 0.08}})},
      {"plane_circle", plane, circle3({0.5, 0.0, 0.13}, 0.1, {0.0, 0.0, 1.0})},
      {"plane_raster", plane, raster3({0.4, -0.1, 0.05}, 0.2, 0.05)},
  };
}

TEST(Projection, LandsOnTheSurfaceWithItsDerivatives) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Worst w = check_projection(*c.surface, c.spec);
    std::printf("%-22s |d| %.1e  |n.v| %.1e  constraint %.1e  fd v %.1e  fd a %.1e\n",
                c.name.c_str(), w.landing, w.tangency, w.constraint, w.fd_v, w.fd_a);
  }
}

// a planar task on a library surface: a circle projected onto an ellipse (Newton closest point,
// curvature changing along it)
TEST(Projection, PlanarOntoAnEllipse) {
  const auto ellipse = make_ellipse({0.8, -0.4}, {0.3, 0.2}, 0.3, Solid::kInside);
  TrajectorySpec s;
  s.type = TrajectoryType::kCircle;
  s.center = {0.8, -0.4};
  s.radius = 0.25;
  s.angular_velocity = 1.0;
  const Worst w = check_projection(*ellipse, s);
  std::printf(
      "ellipse_circle         |d| %.1e  |n.v| %.1e  constraint %.1e  fd v %.1e  fd a %.1e\n",
      w.landing, w.tangency, w.constraint, w.fd_v, w.fd_a);
}

// the term -d dH/dt p_dot: zero on a plane and, for these paths, measurable on the torus, where
// leaving it out would break the finite-difference check by orders of magnitude (so the check
// above tests the difference quotient); the difference quotient itself against a finer one
TEST(Projection, TheHessianRateTermMattersOnTheTorus) {
  const testing::LocalTorus torus(0.4, 0.1);
  const TrajectorySpec plan = raster3({0.3, -0.1, 0.12}, 0.2, 0.05);
  const Trajectory planned(plan, 3), tr(projected(plan), 3, &torus);
  SurfaceQuery q = make_surface_query(3), qp = make_surface_query(3), qm = make_surface_query(3);
  double largest = 0.0, worst_step = 0.0;
  for (double t : instants_of(plan, 1e-5)) {
    const Reference p = at(planned, t);
    torus.query(p.x, q);
    // -d dH/dt p_dot with steps of 1e-4 and 1e-6 m along p_dot
    VectorX term[2];
    const double steps[2] = {1e-4, Trajectory::kHessianStep};
    for (int k = 0; k < 2; ++k) {
      const double h = steps[k] / p.v.norm();
      const VectorX plus = p.x + h * p.v, minus = p.x - h * p.v;
      torus.query(plus, qp);
      torus.query(minus, qm);
      term[k] = -q.distance / (2.0 * h) * ((qp.hessian - qm.hessian) * p.v);
    }
    largest = std::max(largest, term[1].norm());
    worst_step = std::max(worst_step, (term[0] - term[1]).norm());
  }
  std::printf("torus: |d dH/dt p_dot| up to %.2e m/s^2; steps 1e-4 vs 1e-6 m differ by %.1e\n",
              largest, worst_step);
  EXPECT_GT(largest, 1e4 * 1e-8);  // 1e4 times the finite-difference tolerance on a_d
  // O(delta^2) on the torus' 0.1 m scale: at 1e-4 m the quotient is within 1e-5 (relative) of
  // the one at kHessianStep, which is closer still
  EXPECT_LT(worst_step, 1e-5 * largest);
}

// a path already on the surface is unchanged by the projection (a circle in the plane itself)
TEST(Projection, PathOnTheSurfaceIsUnchanged) {
  const testing::LocalPlane plane(Eigen::Vector3d(0.5, 0.0, 0.1), Eigen::Vector3d(0.2, -0.3, 1.0));
  const TrajectorySpec plan = circle3({0.5, 0.0, 0.1}, 0.1, {0.2, -0.3, 1.0});
  const Trajectory planned(plan, 3), tr(projected(plan), 3, &plane);
  for (double t : testing::instants(0.0, 7.0, 50)) {
    const Reference a = at(planned, t), b = at(tr, t);
    EXPECT_LT((a.x - b.x).norm(), 1e-15);
    EXPECT_LT((a.v - b.v).norm(), 1e-15);
    EXPECT_LT((a.a - b.a).norm(), 1e-15);
  }
}

TEST(Projection, NeedsASurfaceOfTheTasksDimension) {
  const TrajectorySpec s = projected(circle3({0.5, 0.0, 0.1}, 0.1, {0.0, 0.0, 1.0}));
  const auto ellipse = make_ellipse({0.8, -0.4}, {0.3, 0.2}, 0.3, Solid::kInside);
  const std::vector<const Surface*> surfaces{nullptr, ellipse.get()};
  for (const Surface* surface : surfaces) {
    try {
      Trajectory tr(s, 3, surface);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("trajectory.project"), std::string::npos) << e.what();
    }
  }
  // without project the surface is not used and not required
  TrajectorySpec plain = s;
  plain.project = false;
  EXPECT_FALSE(Trajectory(plain, 3, ellipse.get()).projected());
  EXPECT_FALSE(Trajectory(plain, 3).projected());
}

}  // namespace
}  // namespace fuzzyforce
