// The classic controllers in closed loop on the paper's arm (scenarios/huang2003-impedance.yaml
// with overrides) against a Kelvin-Voigt plane y = -0.1 (normal +y, stiffness k_e): each law's
// steady state, force and penetration, against what the law predicts (docs/controllers.md), for
// a reference on the surface and one 2 mm off it (a surface whose place the law does not know),
// and the admittance's inner loop against its stated bandwidth (step and sine responses).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "fuzzyforce/control/classic.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

constexpr double kSurfaceY = -0.1;  // the plane through the paper's start point (0.8, -0.1)
constexpr double kFdm = 10.0;       // force.desired of the paper's scenario

std::string paper_path() { return std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml"; }

// the paper's scenario on a plane, the reference held `offset` above it (m), no pulse
Scenario plane_scenario(const std::string& controller, double k_e, double offset,
                        double duration, std::vector<std::string> extra = {}) {
  std::vector<Override> o{
      parse_override("surface={type: line, point: [0.8, -0.1], normal: [0, 1], solid: inside}"),
      parse_override("trajectory={type: hold, point: [0.8, " + std::to_string(kSurfaceY + offset) +
                     "]}"),
      parse_override("disturbances=[]"), parse_override("contact.stiffness=" + std::to_string(k_e)),
      parse_override("simulation.duration=" + std::to_string(duration)), parse_override(controller)};
  for (const std::string& e : extra) o.push_back(parse_override(e));
  return load_scenario(paper_path(), o);
}

// runs to the end; the last sample
struct End {
  SimSample s;
  double penetration = 0.0;  // m into the solid
  double tangential = 0.0;   // x - x_d along the plane, m
};

End run_to_end(Simulator& sim) {
  while (sim.step_index() < sim.total_steps()) {
    const Status st = sim.step();
    EXPECT_EQ(st, Status::kOk) << sim.failure();
    if (st != Status::kOk) break;
  }
  End e{sim.sample()};
  e.penetration = e.s.delta;
  e.tangential = e.s.x[0] - e.s.ref.x[0];
  return e;
}

struct Case {
  double k_e, offset;
};
constexpr Case kCases[] = {{1e3, 0.0}, {1e4, 0.0}, {1e5, 0.0}, {1e4, 2e-3}, {1e5, -5e-4}};

std::string what(const Case& c) {
  return "k_e " + std::to_string(c.k_e) + ", reference " + std::to_string(c.offset) + " m off";
}

// force_pi: f_n -> f_dm, the integral holds nothing (the feedforward carries f_dm), the tool on
// the reference along the plane
TEST(ClosedLoopOnAPlane, ForcePiSettlesAtTheDesiredForceWithAnEmptyIntegral) {
  for (const Case& c : kCases) {
    Simulator sim(plane_scenario("controller={type: force_pi}", c.k_e, c.offset, 6.0));
    const End e = run_to_end(sim);
    EXPECT_NEAR(e.s.fn, kFdm, 1e-6) << what(c);
    EXPECT_NEAR(e.penetration, kFdm / c.k_e, 1e-9) << what(c);
    EXPECT_NEAR(e.tangential, 0.0, 1e-9) << what(c);
    const auto& ctrl = dynamic_cast<const ForcePiController&>(sim.controller());
    EXPECT_NEAR(ctrl.integral(), 0.0, 1e-6) << what(c);
  }
}

// impedance_force_tracking: f_n -> f_dm and the adapted offset -> the surface's place plus
// f_dm / k_e (the reference moves to where eq. 7's spring holds no force)
TEST(ClosedLoopOnAPlane, ImpedanceForceTrackingAdaptsItsReferenceToTheUnknownSurface) {
  for (const Case& c : kCases) {
    Simulator sim(plane_scenario("controller.type=impedance_force_tracking", c.k_e, c.offset,
                                 10.0, {"controller.adaptation.rate=0.05"}));
    const End e = run_to_end(sim);
    EXPECT_NEAR(e.s.fn, kFdm, 1e-4) << what(c);
    EXPECT_NEAR(e.penetration, kFdm / c.k_e, 1e-8) << what(c);
    EXPECT_NEAR(e.tangential, 0.0, 1e-9) << what(c);
    const auto& ctrl = dynamic_cast<const ImpedanceForceTrackingController&>(sim.controller());
    EXPECT_NEAR(ctrl.offset(), c.offset + kFdm / c.k_e, 1e-7) << what(c);
  }
}

// the plain impedance on the same plane, for contrast: its steady force is k_e / (k_m + k_e)
// of f_dm for a reference on the surface, and the law has no way to reach f_dm
TEST(ClosedLoopOnAPlane, ThePlainImpedanceStopsShortOfTheDesiredForce) {
  Simulator sim(plane_scenario("controller.type=impedance", 1e4, 0.0, 6.0));
  const End e = run_to_end(sim);
  EXPECT_NEAR(e.s.fn, kFdm * 1e4 / (60.0 + 1e4), 1e-6);
}

// the arm's operational-space inertia at the end state (the nominal model is the plant)
MatrixX lambda_at(const VectorQ& q) {
  const Planar2Link arm(Planar2LinkParams{});
  RobotData d = make_data(arm);
  arm.compute(q, VectorQ::Zero(2), d);
  TaskSpaceData ts = make_task_space_data(arm);
  EXPECT_EQ(compute_task_space(d, ts), Status::kOk);
  return ts.Mr;
}

// admittance, K_n = 0: f_n -> f_dm; the inner loop, a PD without force feedforward, holds the
// tool off its reference by Lambda^-1 f / K_p, which the tangent shows (the normal offset is
// taken up by the admittance). K_n > 0: f_n = f_dm / (1 + K_n (1 / k_e + n^T Lambda^-1 n / K_p))
TEST(ClosedLoopOnAPlane, AdmittanceSettlesWhereItsOuterAndInnerLawsSay) {
  for (const Case& c : kCases) {
    Simulator sim(plane_scenario("controller={type: admittance}", c.k_e, c.offset, 10.0));
    const End e = run_to_end(sim);
    const auto& ctrl = dynamic_cast<const AdmittanceController&>(sim.controller());
    const Eigen::Vector2d n(0.0, 1.0), f = kFdm * n;
    const Eigen::Matrix2d Linv = Eigen::Matrix2d(lambda_at(e.s.q)).inverse();
    const Eigen::Vector2d lag = Linv * f / ctrl.inner_kp();  // x - x_r
    EXPECT_NEAR(e.s.fn, kFdm, 1e-6) << what(c);
    EXPECT_NEAR(e.penetration, kFdm / c.k_e, 1e-9) << what(c);
    EXPECT_NEAR(e.tangential, lag[0], 1e-9) << what(c);
    EXPECT_GT(std::abs(lag[0]), 1e-4) << what(c);  // the check sees something
    // x_r = x_d + Delta: along n the admittance holds the tool's place less the inner lag
    EXPECT_NEAR(ctrl.offset()[1], -c.offset - kFdm / c.k_e - lag[1], 1e-9) << what(c);
  }
  for (double k_n : {300.0, 3000.0}) {
    const double k_e = 1e4;
    Simulator sim(plane_scenario("controller={type: admittance, admittance: {normal: {stiffness: " +
                                     std::to_string(k_n) + "}}}",
                                 k_e, 0.0, 6.0));
    const End e = run_to_end(sim);
    const auto& ctrl = dynamic_cast<const AdmittanceController&>(sim.controller());
    const Eigen::Matrix2d Linv = Eigen::Matrix2d(lambda_at(e.s.q)).inverse();
    const double f_pred = kFdm / (1.0 + k_n * (1.0 / k_e + Linv(1, 1) / ctrl.inner_kp()));
    EXPECT_NEAR(e.s.fn, f_pred, 1e-6) << k_n;
    EXPECT_LT(e.s.fn, kFdm - 0.1) << k_n;
    EXPECT_NEAR(e.penetration, f_pred / k_e, 1e-9) << k_n;
  }
}

// hybrid: f_n -> f_dm, an empty integral, the tool on the reference along the plane
TEST(ClosedLoopOnAPlane, HybridSettlesAtTheDesiredForceOnTheReference) {
  for (const Case& c : kCases) {
    Simulator sim(plane_scenario("controller={type: hybrid}", c.k_e, c.offset, 6.0));
    const End e = run_to_end(sim);
    EXPECT_NEAR(e.s.fn, kFdm, 1e-6) << what(c);
    EXPECT_NEAR(e.penetration, kFdm / c.k_e, 1e-9) << what(c);
    EXPECT_NEAR(e.tangential, 0.0, 1e-9) << what(c);
    const auto& ctrl = dynamic_cast<const HybridController&>(sim.controller());
    EXPECT_NEAR(ctrl.integral(), 0.0, 1e-6) << what(c);
  }
}

// parallel: f_n -> f_dm and the integral's offset -> the surface's place plus f_dm / k_e: it
// dominates the position PD along n
TEST(ClosedLoopOnAPlane, ParallelIntegralDominatesThePositionAlongTheNormal) {
  for (const Case& c : kCases) {
    Simulator sim(plane_scenario("controller={type: parallel}", c.k_e, c.offset, 6.0));
    const End e = run_to_end(sim);
    EXPECT_NEAR(e.s.fn, kFdm, 1e-6) << what(c);
    EXPECT_NEAR(e.penetration, kFdm / c.k_e, 1e-9) << what(c);
    EXPECT_NEAR(e.tangential, 0.0, 1e-9) << what(c);
    const auto& ctrl = dynamic_cast<const ParallelController&>(sim.controller());
    EXPECT_NEAR(ctrl.integral(), c.offset + kFdm / c.k_e, 1e-9) << what(c);
  }
}

// ---- the admittance's inner loop: its stated bandwidth ----------------------------------------

// free space (the surface far below), the admittance frozen (huge masses), so x_r = x_d
std::vector<std::string> free_space(double bandwidth, double zeta) {
  return {"surface={type: line, point: [0.8, -1.5], normal: [0, 1], solid: inside}",
          "controller={type: admittance, admittance: {normal: {mass: 1.0e15}, tangent: {mass: "
          "1.0e15}}, inner_loop: {bandwidth: " +
              std::to_string(bandwidth) + ", damping_ratio: " + std::to_string(zeta) + "}}",
          "disturbances=[]"};
}

// a step of the reference from rest: x(t) is the step response of w0^2 / (s^2 + 2 z w0 s + w0^2)
// (the velocity reference is zero after the step), w0 from the -3 dB bandwidth
TEST(AdmittanceInnerLoop, StepResponseIsTheSecondOrderOfTheStatedBandwidth) {
  for (double zeta : {0.7, 1.0}) {
    const double bandwidth = 20.0, step = 0.01;
    std::vector<Override> o;
    for (const std::string& s : free_space(bandwidth, zeta)) o.push_back(parse_override(s));
    o.push_back(parse_override("trajectory={type: hold, point: [0.8, -0.1]}"));
    o.push_back(parse_override("simulation.duration=0.5"));
    o.push_back(parse_override("metrics.from=0"));
    // start at rest 1 cm beside the held point
    const Planar2Link arm(Planar2LinkParams{});
    VectorX x0(2);
    x0 << 0.8 - step, -0.1;
    VectorQ q0(2);
    ASSERT_TRUE(arm.inverse_kinematics(x0, true, q0));
    o.push_back(parse_override("initial={q: [" + std::to_string(q0[0]) + ", " +
                               std::to_string(q0[1]) + "]}"));
    Scenario sc = load_scenario(paper_path(), o);
    sc.initial.q = {q0[0], q0[1]};  // full precision
    Simulator sim(sc);
    const double w0 = AdmittanceController::natural_frequency(bandwidth, zeta);
    const double wd = w0 * std::sqrt(std::max(0.0, 1.0 - zeta * zeta));
    auto closed_form = [&](double t) {
      // unit step response of the second order
      if (zeta == 1.0) return 1.0 - (1.0 + w0 * t) * std::exp(-w0 * t);
      return 1.0 - std::exp(-zeta * w0 * t) *
                       (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t));
    };
    double worst = 0.0, t10 = -1.0, t90 = -1.0;
    const double start = sim.sample().x[0], span = 0.8 - start;
    ASSERT_NEAR(span, step, 1e-12);
    while (sim.step_index() < sim.total_steps()) {
      ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
      const double y = (sim.sample().x[0] - start) / span;
      worst = std::max(worst, std::abs(y - closed_form(sim.time())));
      if (t10 < 0.0 && y >= 0.1) t10 = sim.time();
      if (t90 < 0.0 && y >= 0.9) t90 = sim.time();
    }
    EXPECT_LT(worst, 1e-6) << zeta;
    // the 10-90 % rise time of the closed form, found on the same 0.1 ms grid
    double c10 = -1.0, c90 = -1.0;
    for (int k = 1; k <= 5000; ++k) {
      const double t = 1e-4 * k, y = closed_form(t);
      if (c10 < 0.0 && y >= 0.1) c10 = t;
      if (c90 < 0.0 && y >= 0.9) c90 = t;
    }
    EXPECT_NEAR(t90 - t10, c90 - c10, 1.5e-4) << zeta;
  }
}

// a sinusoidal reference at the stated bandwidth (a circle of radius A, position and velocity
// references as a position-controlled arm gets them): the tool runs on a circle of radius
// A / sqrt(2), -3 dB; at a tenth of it almost on the reference
TEST(AdmittanceInnerLoop, SineAtTheStatedBandwidthIsTracked3dBDown) {
  const double bandwidth = 5.0, zeta = 1.0, A = 0.01;
  for (double ratio : {1.0, 0.1}) {
    const double w = 2.0 * std::numbers::pi * bandwidth * ratio;
    std::vector<Override> o;
    for (const std::string& s : free_space(bandwidth, zeta)) o.push_back(parse_override(s));
    o.push_back(parse_override("trajectory={type: circle, center: [0.8, -0.1], radius: " +
                               std::to_string(A) + ", angular_velocity: " + std::to_string(w) +
                               "}"));
    o.push_back(parse_override("simulation.duration=3.0"));
    Simulator sim(load_scenario(paper_path(), o));
    double r_min = 1.0, r_max = 0.0;
    while (sim.step_index() < sim.total_steps()) {
      ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
      if (sim.time() < 2.0) continue;  // the start transient decays as exp(-zeta w0 t)
      const double r = std::hypot(sim.sample().x[0] - 0.8, sim.sample().x[1] + 0.1);
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
    }
    const std::complex<double> s(0.0, w);
    const double w0 = AdmittanceController::natural_frequency(bandwidth, zeta);
    const double gain = std::abs((2.0 * zeta * w0 * s + w0 * w0) / (s * s + 2.0 * zeta * w0 * s + w0 * w0));
    if (ratio == 1.0) EXPECT_NEAR(gain, 1.0 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(r_min / A, gain, 1e-5) << ratio;
    EXPECT_NEAR(r_max / A, gain, 1e-5) << ratio;
  }
}

}  // namespace
}  // namespace fuzzyforce

namespace fuzzyforce {
namespace {

// the simulator's snapshot holds the controller's state: a run restored to a snapshot (taken
// between two control instants of sampled control, so advance's saved signals matter) repeats
// the original run bit for bit, after another run has moved the controller's state elsewhere
TEST(ClassicSnapshot, RestoredRunRepeatsTheOriginalExactly) {
  for (const char* c : {"controller={type: force_pi}", "controller.type=impedance_force_tracking",
                        "controller={type: admittance}", "controller={type: hybrid}",
                        "controller={type: parallel}"}) {
    Simulator sim(load_scenario(
        paper_path(), {parse_override(c), parse_override("simulation.duration=2.5"),
                       parse_override("simulation.control_period=1.0e-3")}));
    while (sim.time() < 1.9 - 0.5e-4) ASSERT_EQ(sim.step(), Status::kOk) << c;
    ASSERT_EQ(sim.step(), Status::kOk);  // 0.1 ms past a control instant
    const Simulator::Snapshot snap = sim.snapshot();
    std::vector<double> first;
    while (sim.step_index() < sim.total_steps()) {
      ASSERT_EQ(sim.step(), Status::kOk) << c;
      first.push_back(sim.sample().fn);
    }
    // a different run from the snapshot: a strong pulse moves the integrals elsewhere
    sim.restore(snap);
    ASSERT_TRUE(sim.set_disturbance_magnitude(0, 8.0));
    while (sim.step_index() < sim.total_steps()) ASSERT_EQ(sim.step(), Status::kOk) << c;
    sim.restore(snap);
    ASSERT_TRUE(sim.set_disturbance_magnitude(0, 2.0));
    std::size_t i = 0, differ = 0;
    while (sim.step_index() < sim.total_steps()) {
      ASSERT_EQ(sim.step(), Status::kOk) << c;
      differ += sim.sample().fn != first[i++];
    }
    EXPECT_EQ(differ, 0u) << c;
    EXPECT_EQ(i, first.size()) << c;
  }
}

}  // namespace
}  // namespace fuzzyforce
