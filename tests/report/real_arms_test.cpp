// The section "On real arms": the arm's apparent mass along the normal against the
// operational-space inertia of the task (an independent path), and the rigid-contact closed form
// f_dm m_app / m_m against the bisection on the paper's arm through URDF and on the 7-joint arm.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <string>
#include <vector>

#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/report/real_arms.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/sanitizers.hpp"

namespace fuzzyforce {
namespace {

std::string scenario_file(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// the simulator at the pulse's start of a scenario
void run_to_pulse(Simulator& sim) {
  const double start = sim.scenario().disturbances.at(0).start;
  while (sim.sample().t < start - 0.5 * sim.scenario().simulation.dt) {
    ASSERT_EQ(sim.step(), Status::kOk) << sim.failure();
  }
}

// n^T J_p M^-1 J_p^T n equals n^T Lambda^-1 n with Lambda from compute_task_space (M_r of eq. 4
// on the square planar task, Khatib's Lambda inverted on the pose tasks)
TEST(RealArms, InverseApparentMassIsTheTaskInertiaAlongTheNormal) {
  for (const char* name : {"huang2003-fuzzy", "huang2003-urdf", "panda-plane-circle",
                           "ur5e-sphere-polish"}) {
    Simulator sim(load_scenario(scenario_file(name), {{"simulation.duration", "2.2"}}));
    run_to_pulse(sim);
    const RobotModel& arm = sim.plant();
    RobotData d = make_data(arm);
    TaskSpaceData ts = make_task_space_data(arm);
    arm.compute(sim.sample().q, sim.sample().dq, d);
    ASSERT_EQ(compute_task_space(d, ts), Status::kOk) << name;
    const Eigen::MatrixXd Lambda = ts.Mr;
    Eigen::VectorXd n = Eigen::VectorXd::Zero(Lambda.rows());
    n.head(sim.sample().normal.size()) = sim.sample().normal;
    const double want = n.dot(Lambda.llt().solve(n));
    const double got = inverse_apparent_mass(sim);
    EXPECT_GT(got, 0.0) << name;
    EXPECT_NEAR(got, want, 1e-9 * want) << name;
  }
}

// On a rigid unilateral surface the bisected margin of eq. 7 is the closed form to first order:
// within 1 % on the paper's arm (through URDF; the tool stays on its reference) and within 12 %
// on the 7-joint arm on the tilted plane (measured 8.5 %: the orientation and null-space rows
// and the tangential error the closed form leaves out)
TEST(RealArms, RigidMarginIsTheClosedFormToFirstOrder) {
  struct Case {
    const char* name;
    double tol;
  };
  for (const Case c : {Case{"huang2003-urdf", 0.01}, Case{"panda-plane-circle", 0.12}}) {
    // under the sanitizers the paper's arm through URDF only (the 7-joint arm's margin search,
    // about ten times the cost, runs in the other tests here): tests/support/sanitizers.hpp
    if (test::kUnderSanitizers && std::string(c.name) != "huang2003-urdf") continue;
    Scenario sc = load_scenario(scenario_file(c.name), {{"contact", "{model: rigid_unilateral}"},
                                                        {"controller", "{type: impedance, inertia: "
                                                                       "1.2, damping: 15, stiffness: 60}"}});
    double inv_m = 0.0;
    {
      Simulator sim(sc);
      run_to_pulse(sim);
      inv_m = inverse_apparent_mass(sim);
    }
    const double closed = sc.force.desired / (sc.controller.inertia * inv_m);
    MarginOptions mo;
    mo.rel_tol = 0.005;
    const MarginResult r = contact_margin(sc, mo);
    ASSERT_TRUE(r.bracketed && !r.failed && !r.opens_without_disturbance) << c.name;
    EXPECT_NEAR(r.margin / closed, 1.0, c.tol) << c.name << ": bisection " << r.margin
                                               << " N, closed form " << closed << " N";
  }
}

}  // namespace
}  // namespace fuzzyforce
