// The 3-D contact against mechanics: the energy balance of a 7-joint arm sliding with Coulomb
// friction on a Kelvin-Voigt plane (the friction power the simulator reports is what the
// dynamics dissipates), and the payload's weight in the force sensor, removed by the controller
// with payload_compensation or not, against the static equilibrium of eq. 7 in operational space.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

std::string scenario_file(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// E = 1/2 dq^T M dq + U_g(q) + 1/2 k_e max(delta, 0)^2 of the plant: a Kelvin-Voigt contact with
// no damping stores 1/2 k_e delta^2, so over a run
//   E(T) - E(0) = int tau^T dq dt + int P_friction dt
// (no pulse, no joint friction). The integrals by the trapezoid rule over the steps (dt = 1e-4,
// RK4, continuous control): the residual must be far below the friction's work, which the
// balance would miss by all of it if the reported friction power were not what the dynamics
// dissipates.
TEST(SpatialEnergy, FrictionWorkClosesTheEnergyBalance) {
  for (const char* model : {"regularized", "stick_slip"}) {
    const std::vector<Override> o{
        {"surface", "{type: plane, point: [0.5, 0.0, 0.3], normal: [0, 0, 1], solid: inside}"},
        {"trajectory", "{type: line, start: [0.5, -0.05, 0.3], velocity: [0, 0.05, 0]}"},
        {"disturbances", "[]"},
        {"contact", "{model: kelvin_voigt, stiffness: 1.0e4, damping: 0.0}"},
        {"contact.friction", std::string("{coefficient: 0.3, model: ") + model + "}"},
        {"simulation.duration", "1.5"}};
    Simulator sim(load_scenario(scenario_file("panda-plane-circle"), o));
    const RobotModel& arm = sim.plant();
    const double k_e = sim.scenario().contact.stiffness;
    const auto energy = [&](const SimSample& s) {
      const double d = std::max(s.delta, 0.0);
      return arm.kinetic_energy(s.q, s.dq) + arm.potential_energy(s.q) + 0.5 * k_e * d * d;
    };
    const double dt = sim.scenario().simulation.dt;
    const double e0 = energy(sim.sample());
    double p_act = sim.sample().tau.dot(sim.sample().dq), p_fric = sim.sample().friction_power;
    double w_act = 0.0, w_fric = 0.0;
    while (sim.step_index() < sim.total_steps()) {
      ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
      const SimSample& s = sim.sample();
      const double pa = s.tau.dot(s.dq), pf = s.friction_power;
      w_act += 0.5 * dt * (p_act + pa);
      w_fric += 0.5 * dt * (p_fric + pf);
      p_act = pa;
      p_fric = pf;
    }
    const double residual = energy(sim.sample()) - e0 - w_act - w_fric;
    // the friction did real work: at most mu f_dm v t = 0.3 * 10 * 0.05 * 1.5 = 0.225 J (0.105 J
    // measured: the tool starts at rest and the normal force settles)
    EXPECT_LT(w_fric, -0.05) << model;
    RecordProperty(std::string("residual_J_") + model, std::to_string(residual));
    std::printf("%s: friction work %.6g J, energy residual %.3g J\n", model, w_fric, residual);
    EXPECT_LT(std::abs(residual), 1e-5 * std::abs(w_fric)) << model << ": residual " << residual
                                                            << " J, friction work " << w_fric;
  }
}

// Stick-slip friction sticks: with a coefficient far above what the controller's tangential
// pull reaches, Karnopp's stick force (from the tangential inverse apparent mass
// T^T J M^-1 J^T at the current M) must keep the tool's sliding speed inside the stick band
// |v_t| < v_s = 1 mm/s for the whole run, on the planar 2-link arm (whose accelerations use
// the 2x2 closed form) as on the 7-joint one. The speed is not driven to zero exactly: the
// force is found at the torque of the first pass, and the controller then reacts to the force
// it measures (0.37 mm/s planar, 0.32 mm/s Panda, measured). With the planar arm's stick force
// computed from a stale factor of M (the bug this test was written for: the 2x2 path never
// factorised M) the tool slid at 14 mm/s.
TEST(SpatialEnergy, StickSlipFrictionHoldsTheToolOnEveryArm) {
  for (const char* name : {"huang2003-fuzzy", "panda-plane-circle"}) {
    const std::vector<Override> o{
        {"disturbances", "[]"},
        {"contact.friction", "{coefficient: 20.0, model: stick_slip, velocity_threshold: 1.0e-3}"},
        {"simulation.duration", "0.3"},
        {"metrics.from", "0.0"}};
    Simulator sim(load_scenario(scenario_file(name), o));
    double worst = 0.0;
    while (sim.step_index() < sim.total_steps()) {
      ASSERT_EQ(sim.step(), Status::kOk) << name << ": " << sim.failure();
      const SimSample& s = sim.sample();
      ASSERT_GT(s.delta, 0.0) << name << ": contact lost at t = " << s.t;
      if (s.t < 0.01) continue;  // the start: the reference already moves, the tool does not
      const auto n = s.tangents.rows();
      worst = std::max(worst, (s.tangents.transpose() * s.xdot.head(n)).norm());
    }
    std::printf("%s: largest sliding speed while stuck %.3g m/s\n", name, worst);
    EXPECT_LT(worst, 1e-3) << name;
  }
}

// The payload's weight m g is part of the measured wrench. At rest on a Kelvin-Voigt plane
// through the reference, eq. 7 in operational space with the exact model (the payload in both
// the plant and the nominal model) balances
//   k_m n^T e + f_c,n - f_dm = n^T (m_m Lambda^-1 - I) w,
// with w the part of the measured wrench that is not contact: w = 0 with payload_compensation
// (the nominal weight removed), w = [m g; 0] without. So the penetration is f_dm / (k_e + k_m)
// with compensation, as with no payload, and shifted by n^T (m_m Lambda^-1 - I) w / (k_e + k_m)
// without, Lambda^-1 = J M^-1 J^T at the final state.
TEST(SpatialPayload, CompensationRemovesTheWeightFromTheEquilibrium) {
  constexpr double k_e = 1e4, k_m = 60.0, f_dm = 10.0, mass = 1.5, m_m = 1.2;
  double delta[2] = {0.0, 0.0};
  for (int comp = 0; comp < 2; ++comp) {
    const std::vector<Override> o{
        {"robot.payload", "{mass: 1.5}"},
        {"surface", "{type: plane, point: [0.5, 0.0, 0.3], normal: [0, 0, 1], solid: inside}"},
        {"trajectory", "{type: hold, point: [0.5, 0.05, 0.3]}"},
        {"disturbances", "[]"},
        {"contact", "{model: kelvin_voigt, stiffness: 1.0e4, damping: 0.0}"},
        {"controller", std::string("{type: impedance, inertia: 1.2, damping: 60, stiffness: 60, "
                                   "null_space: {stiffness: 20.0, damping: 5.0}, "
                                   "payload_compensation: ") +
                           (comp ? "true" : "false") + "}"},
        {"simulation.duration", "2.0"}};
    Simulator sim(load_scenario(scenario_file("panda-plane-circle"), o));
    while (sim.step_index() < sim.total_steps()) ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
    const SimSample& s = sim.sample();
    delta[comp] = s.delta;
    if (comp == 1) {
      EXPECT_NEAR(s.delta, f_dm / (k_e + k_m), 1e-6 * f_dm / (k_e + k_m));
      continue;
    }
    const RobotModel& arm = sim.plant();
    RobotData d = make_data(arm);
    arm.compute(s.q, s.dq, d);
    const Eigen::MatrixXd J = d.J, M = d.M;
    const Eigen::MatrixXd Linv = J * M.llt().solve(J.transpose());
    Eigen::VectorXd w = Eigen::VectorXd::Zero(J.rows());
    w(2) = -9.81 * mass;  // m g, gravity [0, 0, -9.81]
    Eigen::VectorXd n = Eigen::VectorXd::Zero(J.rows());
    n(2) = 1.0;
    const double shift = n.dot(m_m * (Linv * w) - w);
    EXPECT_GT(std::abs(shift), 1.0);  // the weight matters: newtons, not rounding
    const double want = (f_dm + shift) / (k_e + k_m);
    EXPECT_NEAR(s.delta, want, 1e-4 * want) << "shift " << shift << " N";
  }
  EXPECT_GT(std::abs(delta[0] - delta[1]), 1e-5);
}

}  // namespace
}  // namespace fuzzyforce
