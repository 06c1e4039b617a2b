// The 3-D scenarios: the paper's controllers in operational space on the 6- and 7-joint arms
// against 3-D workpieces (issue 13's checks): contact kept through the pulse, the force near f_dm
// and the tool axis near the normal in steady state, the static penetration of the impedance law
// on a plane, friction against the sliding, rigid unilateral events on a sphere.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

std::string scenario_file(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// the worst deviations over the steady windows [1, 1.9] s and [3, T] s (before the pulse and
// after it has died out), and the smallest normal force over the whole run
struct Steady {
  double force_dev = 0.0, rot_err = 0.0, min_fn = 1e300, max_tau = 0.0;
  long separations = 0;
};

Steady run_steady(Simulator& sim, double f_dm) {
  Steady s;
  bool in_contact = true;
  while (sim.step_index() < sim.total_steps()) {
    EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
    if (!sim.failure().empty()) break;
    const SimSample& x = sim.sample();
    s.min_fn = std::min(s.min_fn, x.fn);
    s.max_tau = std::max(s.max_tau, x.tau.cwiseAbs().maxCoeff());
    const bool c = x.fn > 0.0;
    if (in_contact && !c) ++s.separations;
    in_contact = c;
    const bool steady = (x.t >= 1.0 && x.t <= 1.9) || x.t >= 3.0;
    if (steady) {
      s.force_dev = std::max(s.force_dev, std::abs(x.fn - f_dm));
      s.rot_err = std::max(s.rot_err, x.ctrl.rot_err);
    }
  }
  return s;
}

class ShippedSpatial : public ::testing::TestWithParam<const char*> {};

// each shipped 3-D scenario keeps contact through the printed 2 N pulse; the normal force stays
// within 2 % of f_dm in steady state on the plane, the heightfield and the mesh (0.41 % measured
// on the mesh's 76800 triangles; 4.4 % on the same part tessellated with 4800, whose facet edges
// ring the contact: scripts/mesh-facets.sh), and within 3 % on the sphere (2.2 %: eq. 7's k_m e
// along the normal, from the friction lag across the curvature, ShippedSpatialSphere below); the
// tool axis stays within 1 degree of the normal on the sphere (0.83 degrees) and within 1.5 on
// the mesh (0.99 degrees): on both it is the orientation impedance's lag, about D/K times the
// rate at which the normal turns under the moving tool (no feed-forward of that rate)
TEST_P(ShippedSpatial, KeepsContactAndHoldsForceAndAxis) {
  const std::string name = GetParam();
  Simulator sim(load_scenario(scenario_file(name), {{"simulation.duration", "4.0"}}));
  const double f_dm = sim.scenario().force.desired;
  const Steady s = run_steady(sim, f_dm);
  EXPECT_EQ(s.separations, 0) << name;
  EXPECT_GT(s.min_fn, 0.0) << name;
  const double force_tol = name == "ur5e-sphere-polish" ? 0.03 : 0.02;
  EXPECT_LT(s.force_dev, force_tol * f_dm) << name;
  // no torque spike: the shipped scenarios peak at 21-31 N m (a reference projected onto the
  // faceted mesh once spiked it to 6.3 kN m at facet edges)
  EXPECT_LT(s.max_tau, 60.0) << name;
  const double axis_tol = name == "ur5e-mesh-contour" ? 1.5 : 1.0;
  EXPECT_LT(s.rot_err, axis_tol * M_PI / 180.0) << name;
  RecordProperty("force_dev_N", std::to_string(s.force_dev));
  RecordProperty("rot_err_rad", std::to_string(s.rot_err));
}

// Where the sphere's 2.2 % comes from: friction 0.3 holds the tool about 4 cm behind its
// reference (mu f_n / k_m), and on a sphere of radius R a reference 4 cm away lies below the
// tool's tangent plane by about d^2 / (2 R): eq. 7's stiffness term k_m e then has a component
// along the normal, k_m n^T e, which the law adds to the force. Take that term out and what is
// left is within the 2 %; without friction (no lag) the force itself is within 1 %.
TEST(ShippedSpatialSphere, ItsForceExcessIsTheStiffnessTermOfTheFrictionLag) {
  const auto worst = [](const std::vector<Override>& o, bool remove_stiffness_term) {
    std::vector<Override> all{{"simulation.duration", "4.0"}};
    all.insert(all.end(), o.begin(), o.end());
    Simulator sim(load_scenario(scenario_file("ur5e-sphere-polish"), all));
    const double f_dm = sim.scenario().force.desired;
    double dev = 0.0;
    while (sim.step_index() < sim.total_steps()) {
      EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
      const SimSample& x = sim.sample();
      if (!((x.t >= 1.0 && x.t <= 1.9) || x.t >= 3.0)) continue;
      double f = x.fn - f_dm;
      if (remove_stiffness_term) {
        const Eigen::Vector3d e = x.ref.x.head<3>() - x.x.head<3>();
        f += x.ctrl.k_m * x.normal.head<3>().dot(e);
      }
      dev = std::max(dev, std::abs(f));
    }
    return dev / f_dm;
  };
  const double with_friction = worst({}, false);
  const double without_the_term = worst({}, true);
  const double frictionless = worst({{"contact.friction", "{coefficient: 0.0}"}}, false);
  std::printf("sphere: steady |f_n - f_dm| / f_dm %.4f with friction, %.4f once k_m n^T e is "
              "taken out, %.4f without friction\n",
              with_friction, without_the_term, frictionless);
  EXPECT_GT(with_friction, 0.02);  // the excess this test explains
  EXPECT_LT(without_the_term, 0.02);
  EXPECT_LT(frictionless, 0.01);
}

// On the mesh the contact force acts along the distance's gradient (the facets' normal) and the
// controller is given the smooth normal: the sample's normal and force are the gradient's, and the
// controller's measured normal force f_m = n^T f (no sensor imperfections here) is taken along
// the smooth normal, so it is n_smooth^T n f_n, not f_n
TEST(ShippedSpatialMesh, TheControllerGetsTheSmoothNormalAndTheForceTheFacets) {
  Simulator sim(load_scenario(scenario_file("ur5e-mesh-contour"), {{"simulation.duration", "1.0"}}));
  ASSERT_TRUE(sim.surface().has_smooth_normal());
  SurfaceQuery q = make_surface_query(3);
  double most = 0.0;
  int checked = 0;
  while (sim.step_index() < sim.total_steps()) {
    ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
    const SimSample& x = sim.sample();
    sim.surface().query(x.x, q);
    EXPECT_EQ(x.normal.head<3>(), q.normal.head<3>());
    if (!(x.fn > 0.0)) continue;
    const Eigen::Vector3d n = q.normal.head<3>(), s = q.smooth_normal.head<3>();
    EXPECT_LE((x.force.head<3>() - x.fn * n).norm(), 1e-12 * x.fn);
    // the controller's output belongs to the sample's own evaluation (continuous control)
    EXPECT_NEAR(x.ctrl.f_m, s.dot(x.force.head<3>()), 1e-12 * x.fn);
    most = std::max(most, std::abs(x.ctrl.f_m - x.fn) / x.fn);
    ++checked;
  }
  EXPECT_GT(checked, 9000);
  EXPECT_GT(most, 1e-9);  // the two normals differ (the facets deviate from the smooth part)
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedSpatial,
                         ::testing::Values("panda-plane-circle", "ur5e-sphere-polish",
                                           "panda-heightfield-raster", "ur5e-mesh-contour"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           std::string n = i.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// the impedance law at rest on a Kelvin-Voigt plane: k_m delta + k_e delta = f_dm, so the static
// penetration is f_dm / (k_e + k_m), on each arm (the reference held on the plane)
TEST(SpatialStatic, KelvinVoigtPenetrationIsTheClosedForm) {
  struct Arm {
    const char* robot;
    const char* q_rest;
  };
  const Arm arms[] = {
      {"{type: urdf, file: ../robots/panda.urdf, base: panda_link0, tip: panda_link8, task: pose, "
       "tool: {xyz: [0, 0, 0.1]}}",
       "[0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785]"},
      {"{type: urdf, file: ../robots/panda.urdf, base: panda_link0, tip: panda_link8, task: "
       "position, tool: {xyz: [0, 0, 0.1]}}",
       "[0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785]"},
      {"{type: urdf, file: ../robots/ur5e.urdf, base: base_link, tip: tool0, task: pose, tool: "
       "{xyz: [0, 0, 0.1]}}",
       "[3.14159, -1.57, 1.57, -1.57, -1.57, 0.0]"}};
  constexpr double k_e = 1e4, k_m = 60.0, f_dm = 10.0;
  for (const Arm& a : arms) {
    const std::vector<Override> o{
        {"robot", a.robot},
        {"initial.q_rest", a.q_rest},
        {"surface", "{type: plane, point: [0.5, 0.0, 0.3], normal: [0, 0, 1], solid: inside}"},
        {"trajectory", "{type: hold, point: [0.5, 0.05, 0.3]}"},
        {"disturbances", "[]"},
        {"controller", "{type: impedance, inertia: 1.2, damping: 60, stiffness: 60}"},
        {"simulation.duration", "3.0"}};
    Simulator sim(load_scenario(scenario_file("panda-plane-circle"), o));
    while (sim.step_index() < sim.total_steps()) ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
    const double want = f_dm / (k_e + k_m);
    EXPECT_NEAR(sim.sample().delta, want, 1e-6 * want) << a.robot;
    EXPECT_NEAR(sim.sample().fn, k_e * want, 1e-6 * f_dm) << a.robot;
  }
}

// friction opposes the sliding: its power is never positive, its work is negative, and the
// tangential force along the motion reverses with the motion (a line on a plane, both ways)
TEST(SpatialFriction, OpposesAndReversesWithTheSliding) {
  for (const char* model : {"regularized", "stick_slip"}) {
    double mean_along[2] = {0.0, 0.0};
    for (int dir = 0; dir < 2; ++dir) {
      const double v = dir == 0 ? 0.05 : -0.05;
      const std::vector<Override> o{
          {"surface", "{type: plane, point: [0.5, 0.0, 0.3], normal: [0, 0, 1], solid: inside}"},
          {"trajectory", "{type: line, start: [0.5, 0.0, 0.3], velocity: [" + std::to_string(v) +
                             ", 0, 0]}"},
          {"disturbances", "[]"},
          {"contact.friction", std::string("{coefficient: 0.3, model: ") + model + "}"},
          {"simulation.duration", "2.0"}};
      Simulator sim(load_scenario(scenario_file("panda-plane-circle"), o));
      double max_power = -1e300, sum = 0.0;
      long n = 0;
      while (sim.step_index() < sim.total_steps()) {
        ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
        const SimSample& s = sim.sample();
        max_power = std::max(max_power, s.friction_power);
        if (s.t > 1.0) {
          // the tangential part of the contact force on the tool, along x
          sum += s.force[0] - s.fn * s.normal[0];
          ++n;
        }
      }
      EXPECT_LE(max_power, 1e-12) << model;
      mean_along[dir] = sum / static_cast<double>(n);
    }
    // sliding at +x: friction toward -x, about mu f_n = 3 N; at -x the opposite
    EXPECT_LT(mean_along[0], -2.5) << model;
    EXPECT_GT(mean_along[1], 2.5) << model;
  }
}

// a strong outward pulse lifts the tool off a rigid unilateral sphere and it comes back through
// an impact; both events are located inside steps and the penetration stays at rounding level
TEST(SpatialRigid, UnilateralSphereOpensAndImpacts) {
  const std::vector<Override> o{
      {"contact", "{model: rigid_unilateral}"},
      {"disturbances", "[{start: 1.0, duration: 0.06, magnitude: 60.0, direction: outward_normal}]"},
      {"contact.friction", "{coefficient: 0.0}"},
      {"simulation.duration", "2.0"}};
  Simulator sim(load_scenario(scenario_file("ur5e-sphere-polish"), o));
  double max_pen = 0.0;
  bool flew = false;
  while (sim.step_index() < sim.total_steps()) {
    ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
    max_pen = std::max(max_pen, sim.sample().delta);
    flew = flew || !sim.sample().contact_mode;
  }
  EXPECT_TRUE(flew);
  EXPECT_GE(sim.openings(), 1);
  EXPECT_GE(sim.impacts(), 1);
  EXPECT_LT(max_pen, 1e-8);
}

}  // namespace
}  // namespace fuzzyforce
