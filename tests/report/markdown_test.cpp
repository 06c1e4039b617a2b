// The set-up cells of report.md come from the scenarios run and the grid of report/study.hpp,
// never from literals: change a scenario value and the cell must follow. Also the linear model
// of the compliant contact's normal mode against its closed-form limits.

#include "fuzzyforce/report/markdown.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "fuzzyforce/report/reproduce.hpp"
#include "fuzzyforce/report/study.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce {
namespace {

Scenario shipped(const std::string& name) {
  return load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

// a report of the given scenarios with empty runs: enough for every table to be written
ReportData report_of(const Scenario& imp, const Scenario& fz) {
  ReportData rd;
  rd.impedance = imp;
  rd.fuzzy = fz;
  rd.variants = huang2003_contact_variants(imp.contact);
  for (const auto& d : huang2003::kDirections) {
    std::vector<ClaimsColumn> cols;
    for (const auto& v : rd.variants) {
      cols.push_back(judge_claims(v.key, Metrics{}, Metrics{}, fz.controller.fuzzy,
                                  imp.disturbances.at(0).start));
    }
    rd.claims[d.key] = cols;
  }
  // what reproduce_huang2003 computes besides the runs
  rd.reference_start = reference_start(imp);
  rd.outlook = claims_outlook(rd);
  return rd;
}

// the set-up table row of `quantity`, without its trailing newline
std::string row(const std::string& md, const std::string& quantity) {
  const auto at = md.find("\n| " + quantity + " |");
  if (at == std::string::npos) return "";
  const auto end = md.find('\n', at + 1);
  return md.substr(at + 1, end - at - 1);
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class SetupCells : public ::testing::Test {
 protected:
  Scenario imp = shipped("huang2003-impedance");
  Scenario fz = shipped("huang2003-fuzzy");
  std::string md() const { return report_markdown(report_of(imp, fz)); }
};

TEST_F(SetupCells, ShippedScenariosGiveTheReleasedText) {
  const std::string m = md();
  EXPECT_EQ(row(m, "initial state"),
            "| initial state | not stated | at rest at x_d(0) = (0.8, -0.1) m, elbow q2 > 0 | the "
            "reference starts on the surface; the force builds up from 0 |");
  EXPECT_TRUE(has(row(m, "surface"),
                  "| circle, centre (0.8, -0.4), radius 0.3 m, solid inside | "
                  "printed; the workpiece is the disc, the tool presses on it "
                  "from outside |"));
  EXPECT_TRUE(has(row(m, "reference"), "| circle, w = 1 rad/s | printed |"));
  EXPECT_TRUE(has(row(m, "integration"),
                  "| RK4 at dt = 0.0001 s, continuous control | RK4 "
                  "resolves the stiffest contact (1e5 N/m) with margin |"));
  EXPECT_TRUE(has(row(m, "environment"),
                  "| rigid bilateral, rigid unilateral (e = 0), Kelvin-Voigt 1e3, 1e4, 1e5 N/m |"));
  EXPECT_TRUE(has(row(m, "disturbance direction"),
                  "| outward normal (main), also inward normal and tangent |"));
  EXPECT_TRUE(has(row(m, "gaussian widths k_s, k_med, k_b"), "| not stated | 1 |"));
  EXPECT_TRUE(has(row(m, "Kelvin-Voigt damping"), "| 0 N s/m | no dissipation"));
  EXPECT_TRUE(has(m, "| environment | controller | min fn after 2 s (N) |"));
  EXPECT_TRUE(has(m,
                  "## Metrics side by side (Kelvin-Voigt 1e4 N/m, outward pulse: the shipped "
                  "scenarios)"));
  EXPECT_TRUE(has(m, "## The same claims with the disturbance along the inward normal"));
}

TEST_F(SetupCells, InitialStateFollowsTheTrajectoryCentre) {
  imp.trajectory.center = {0.7, -0.4};
  const std::string r = row(md(), "initial state");
  EXPECT_TRUE(has(r, "x_d(0) = (0.7, -0.1) m")) << r;
  EXPECT_FALSE(has(r, "(0.8, -0.1)")) << r;
  // (0.7, -0.1) is sqrt(0.1) m from the surface's centre (0.8, -0.4): 0.0162 m outside radius 0.3
  EXPECT_TRUE(has(r, "the reference starts 0.0162 m off the surface")) << r;
  // the reference now leaves the surface, so its cell says where it runs
  EXPECT_TRUE(has(row(md(), "reference"), "circle, w = 1 rad/s, centre (0.7, -0.4), radius 0.3 m"));
}

TEST_F(SetupCells, InitialStateFollowsThePhaseAndTheElbow) {
  imp.trajectory.phase = std::numbers::pi / 2.0;  // x_d(0) = (0.8 - 0.3, -0.4)
  imp.initial.elbow_positive = false;
  const std::string r = row(md(), "initial state");
  EXPECT_TRUE(has(r, "x_d(0) = (0.5, -0.4) m, elbow q2 < 0")) << r;
}

TEST_F(SetupCells, SurfaceFollowsTheContactSide) {
  imp.surface.solid = Solid::kOutside;
  const std::string r = row(md(), "surface");
  EXPECT_TRUE(has(r, "solid outside")) << r;
  EXPECT_FALSE(has(r, "solid inside")) << r;
  EXPECT_FALSE(has(r, "the workpiece is the disc")) << r;
}

TEST_F(SetupCells, SurfaceFollowsTheCentreAndRadius) {
  imp.surface.center = {0.75, -0.35};
  imp.surface.radius = 0.25;
  EXPECT_TRUE(has(row(md(), "surface"), "circle, centre (0.75, -0.35), radius 0.25 m"));
}

TEST_F(SetupCells, IntegrationFollowsTheSimulationSpec) {
  imp.simulation.control_period = 1e-3;
  imp.simulation.integrator = IntegratorType::kSemiImplicitEuler;
  imp.simulation.dt = 5e-5;
  const std::string r = row(md(), "integration");
  EXPECT_TRUE(has(r, "semi-implicit Euler at dt = 5e-05 s, control sampled every 0.001 s")) << r;
  EXPECT_FALSE(has(r, "continuous control")) << r;
  EXPECT_FALSE(has(r, "RK4")) << r;
}

TEST_F(SetupCells, EnvironmentAndDampingFollowTheVariantsRun) {
  imp.contact.damping = 2.0;
  ReportData rd = report_of(imp, fz);
  rd.variants.erase(rd.variants.begin() + 3);  // drop kv1e4
  rd.variants.back().spec.stiffness = 2.5e5;
  const std::string m = report_markdown(rd);
  EXPECT_TRUE(has(row(m, "environment"),
                  "| rigid bilateral, rigid unilateral (e = 0), Kelvin-Voigt 1e3, 2.5e5 N/m |"));
  EXPECT_TRUE(has(row(m, "Kelvin-Voigt damping"), "| 2 N s/m | the workpiece dissipates too |"));
  EXPECT_TRUE(has(row(m, "integration"), "the stiffest contact (2.5e5 N/m)"));
  // the shipped contact (1e4 N/m) is no longer run: the heading must not claim it is
  EXPECT_FALSE(has(m, "the shipped scenarios"));
}

TEST_F(SetupCells, DisturbanceStartFollowsTheScenario) {
  imp.disturbances.at(0).start = 3.0;
  const std::string m = md();
  EXPECT_TRUE(has(m, "| min fn after 3 s (N) |"));
  EXPECT_TRUE(has(row(m, "disturbance"), "| 2 N at t = 3 s for 0.06 s |"));
}

TEST_F(SetupCells, TheTextSaysWhereRunsAndSvgsAre) {
  ReportData rd = report_of(imp, fz);
  rd.figures = {"path"};
  const std::string m = report_markdown(rd);
  EXPECT_TRUE(has(m, "`DIR/runs/`"));
  EXPECT_TRUE(has(m, "the released copy keeps only the PNGs"));
}

TEST_F(SetupCells, GravityCellFollowsTheRobot) {
  ReportData rd = report_of(imp, fz);
  rd.max_gravity_torque_Nm = 1.25;
  EXPECT_TRUE(has(row(report_markdown(rd), "gravity"),
                  "with 0.1 kg links gravity torques stay below 1.25 N m along the reference"));
  imp.robot.gravity = {0.0, 0.0};
  EXPECT_TRUE(has(row(md(), "gravity"), "| (0, 0) m/s^2 | a horizontal plane: no gravity torques"));
}

TEST(GravityTorque, MatchesTheTwoLinkClosedFormOverThePath) {
  const Scenario sc = shipped("huang2003-impedance");
  // G_1 = g (m_1 c_1 cos q1 + m_2 (l_1 cos q1 + c_2 cos(q1 + q2))), G_2 = g m_2 c_2 cos(q1 + q2)
  // for gravity (0, -g), q2 > 0 from the law of cosines, over x_d(t) = c + R (-sin t, cos t)
  const auto& r = sc.robot;
  const double g = -r.gravity[1], l1 = r.link_lengths[0], l2 = r.link_lengths[1];
  double want = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double t = 1e-3 * i;
    const double x = sc.trajectory.center[0] - sc.trajectory.radius * std::sin(t);
    const double y = sc.trajectory.center[1] + sc.trajectory.radius * std::cos(t);
    const double q2 = std::acos((x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2));
    const double q1 = std::atan2(y, x) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    const double g2 = g * r.masses[1] * r.com[1] * std::cos(q1 + q2);
    const double g1 = g * (r.masses[0] * r.com[0] + r.masses[1] * l1) * std::cos(q1) + g2;
    want = std::max({want, std::abs(g1), std::abs(g2)});
  }
  EXPECT_NEAR(max_gravity_torque_on_reference(sc), want, 1e-9);
}

TEST(JudgeClaimsEvidence, NamesTheDisturbanceStart) {
  const auto col = judge_claims("x", Metrics{}, Metrics{}, FuzzySpec{}, 2.5);
  EXPECT_EQ(col.cells[0].evidence.rfind("min fn after 2.5 s ", 0), 0u) << col.cells[0].evidence;
  const auto plain = judge_claims("x", Metrics{}, Metrics{}, FuzzySpec{});
  EXPECT_EQ(plain.cells[0].evidence.rfind("min fn after the disturbance ", 0), 0u);
}

TEST(StudyGrid, StiffnessSpelling) {
  EXPECT_EQ(huang2003::format_stiffness(1e3), "1e3");
  EXPECT_EQ(huang2003::format_stiffness(1e5), "1e5");
  EXPECT_EQ(huang2003::format_stiffness(2500.0), "2.5e3");
  EXPECT_EQ(huang2003::format_stiffness(3e4), "3e4");
}

TEST(StudyGrid, InertiaGridIsExactAndStartsAtTheShippedValue) {
  const auto g = huang2003::inertia_grid(1.2);
  ASSERT_EQ(g.size(), huang2003::kInertiaScales.size());
  EXPECT_EQ(g[0], 1.2);
  EXPECT_EQ(g[1], 0.6);  // the report keys margins by these doubles: they must be exact
  EXPECT_EQ(g[2], 0.3);
}

ContactSpec kelvin_voigt(double k_e, double c_e = 0.0) {
  ContactSpec c;
  c.model = ContactModelType::kKelvinVoigt;
  c.stiffness = k_e;
  c.damping = c_e;
  return c;
}

TEST(CompliantNormalMode, UndampedHeldUntilTheFirstPeakDoublesTheStaticDrop) {
  // step response of an undamped mode peaks at 2 x the static value at t = pi / w_n
  const double m = 2.0, k_m = 60.0, k_e = 1e3, a = 0.9;
  const double w = std::sqrt((k_e + k_m) / m);
  const auto r =
      compliant_normal_mode(m, 0.0, k_m, kelvin_voigt(k_e), a, 10.0, std::numbers::pi / w);
  EXPECT_NEAR(r.static_drop, k_e * m * a / (k_e + k_m), 1e-12);
  EXPECT_NEAR(r.peak_drop / r.static_drop, 2.0, 1e-6);
  EXPECT_NEAR(r.peak_time, std::numbers::pi / w, 1e-12);
  EXPECT_NEAR(r.rest_force, 10.0 * k_e / (k_e + k_m), 1e-12);
}

TEST(CompliantNormalMode, ShortPulseHandsOverItsImpulse) {
  // T << 1/w_n: the velocity a F T, then a free swing of amplitude a F T / w_n, so the peak drop
  // per N is k_e a T / w_n and grows as sqrt(m_m)
  const double k_m = 60.0, k_e = 1e3, a = 0.9, T = 1e-3;
  const auto r1 = compliant_normal_mode(1.0, 0.0, k_m, kelvin_voigt(k_e), a, 10.0, T);
  const auto r4 = compliant_normal_mode(4.0, 0.0, k_m, kelvin_voigt(k_e), a, 10.0, T);
  EXPECT_NEAR(r1.peak_drop, k_e * a * T / r1.w_n, 1e-3 * r1.peak_drop);
  EXPECT_NEAR(r4.peak_drop / r1.peak_drop, 2.0, 1e-3);
  EXPECT_NEAR(r4.static_drop / r1.static_drop, 4.0, 1e-12);
}

TEST(CompliantNormalMode, OverdampedLongPulseGivesTheStaticDrop) {
  const double k_m = 60.0, k_e = 1e3, m = 1.0;
  const double c = 4.0 * std::sqrt(m * (k_e + k_m));  // zeta = 2
  const auto r = compliant_normal_mode(m, c, k_m, kelvin_voigt(k_e), 0.9, 10.0, 50.0);
  EXPECT_NEAR(r.zeta, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(r.peak_time));
  EXPECT_NEAR(r.peak_drop / r.static_drop, 1.0, 1e-6);
  EXPECT_NEAR(r.margin(), r.rest_force / r.peak_drop, 1e-12);
}

TEST(CompliantNormalMode, ContactDampingAddsToTheModesDamping) {
  const auto r = compliant_normal_mode(1.0, 10.0, 0.0, kelvin_voigt(100.0, 10.0), 1.0, 10.0, 0.1);
  EXPECT_NEAR(r.zeta, 20.0 / (2.0 * std::sqrt(100.0)), 1e-12);
}

}  // namespace
}  // namespace fuzzyforce
