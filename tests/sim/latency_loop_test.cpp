// Why the paper's impedance controller, once it has lost a rigid unilateral surface, grazes it
// and does not settle back (issue 14 asks whether the event handling or the law causes it).
//
// Eq. 7 feeds the measured normal force back with the factor 1 - m_app / m_m
// (docs/controllers.md, "Eq. 7's force loop depends on the arm's apparent mass"). With any active
// sensor the controller reads the force of the last step boundary, so along the normal the force
// is a recurrence f_k = f_dm m_app / m_m + (1 - m_app / m_m) f_{k-1}: unstable once
// m_app > 2 m_m, with a period of two steps. On a unilateral surface the growing oscillation is
// clipped at f = 0: the contact opens, the controller (reading 0) pushes back, the tool lands
// within a step (a plastic impact), the controller reads the landing force and pulls off again.
// If this is the law, the loss starts where m_app crosses 2 m_m, the tool stays off only while
// m_app > 2 m_m, and it settles back as soon as m_app < 2 m_m; none of it depends on the impact
// handling, and a stiff compliant surface (no events at all) loses contact too.
#include <gtest/gtest.h>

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

std::string paper_impedance() {
  return std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";
}

struct Phase {
  double t_open = -1.0, m_open = 0.0;      // the first opening and m_app there
  double m_off_min = 1e300;                // the least m_app while the tool is off
  double t_settle = -1.0, m_settle = 0.0;  // the closure that then holds 0.1 s, m_app there
};

Phase run(const std::vector<Override>& o) {
  Simulator sim(load_scenario(paper_impedance(), o));
  RobotData d = make_data(sim.plant());
  const auto m_app = [&](const SimSample& s) {
    sim.plant().compute(s.q, s.dq, d);
    return apparent_mass(d, s.normal);
  };
  Phase p;
  long closed_run = 0;
  double t_close = -1.0, m_close = 0.0;
  while (sim.step_index() < sim.total_steps()) {
    EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
    const SimSample& s = sim.sample();
    const bool in_contact = s.contact_mode;
    if (p.t_open < 0.0) {
      if (!in_contact && s.t > 0.5) {
        p.t_open = s.t;
        p.m_open = m_app(s);
      }
      continue;
    }
    if (p.t_settle >= 0.0) break;
    if (in_contact) {
      if (closed_run == 0) {
        t_close = s.t;
        m_close = m_app(s);
      }
      if (++closed_run >= 1000) {
        p.t_settle = t_close;
        p.m_settle = m_close;
      }
    } else {
      closed_run = 0;
      p.m_off_min = std::min(p.m_off_min, m_app(s));
    }
  }
  return p;
}

const std::vector<Override> kRigidActiveSensor{
    {"contact", "{model: rigid_unilateral}"},
    {"sensor.force_noise", "1.0e-9"},  // any active sensor: the last step boundary's force
    {"disturbances", "[]"}};

TEST(LatencyLoop, LossAndGrazingFollowTheApparentMassThreshold) {
  const double m_m = 1.2;  // the paper's
  const Phase p = run(kRigidActiveSensor);
  std::printf("m_m = %.3g kg: opens at t = %.4f s with m_app = %.4g kg (2 m_m = %.3g kg); "
              "least m_app while off %.4g kg; settles back at t = %.4f s with m_app = %.4g kg\n",
              m_m, p.t_open, p.m_open, 2.0 * m_m, p.m_off_min, p.t_settle, p.m_settle);
  ASSERT_GT(p.t_open, 0.0) << "the paper's controller no longer loses the rigid surface";
  ASSERT_GT(p.t_settle, p.t_open) << "it never settles back";
  // the loss starts once the recurrence has turned unstable (not before: the oscillation then
  // needs some steps to grow from the noise to f_dm) ...
  EXPECT_GT(p.m_open, 2.0 * m_m);
  EXPECT_LT(p.m_open, 1.25 * 2.0 * m_m);
  // ... the tool is off only where it is unstable ...
  EXPECT_GT(p.m_off_min, 2.0 * m_m);
  // ... and it lands for good once the arm is back where m_app < 2 m_m
  EXPECT_LT(p.m_settle, 2.0 * m_m);
}

// m_m = 12 kg puts the threshold at 24 kg: the tool leaves for a short time only and settles
// back (the same impact handling: only the law's factor changed); and a stiff Kelvin-Voigt
// surface, which has no opening or impact events to handle, loses contact as well
TEST(LatencyLoop, TheLawNotTheEventHandlingDecides) {
  std::vector<Override> heavy = kRigidActiveSensor;
  heavy.push_back({"controller.inertia", "12"});
  const Phase p = run(heavy);
  std::printf("m_m = 12 kg: opens at t = %.4f s with m_app = %.3g kg; settles back at t = %.4f s "
              "(%.3g s later)\n",
              p.t_open, p.m_open, p.t_settle, p.t_settle - p.t_open);
  ASSERT_GT(p.t_open, 0.0) << "with m_m = 12 the rigid surface is no longer lost";
  EXPECT_GT(p.m_open, 2.0 * 12.0);
  EXPECT_GT(p.t_settle, p.t_open);
  EXPECT_LT(p.t_settle - p.t_open, 0.5);

  Simulator stiff(load_scenario(
      paper_impedance(), {{"contact", "{model: kelvin_voigt, stiffness: 1.0e7, damping: 0.0}"},
                          {"sensor.force_noise", "1.0e-9"},
                          {"disturbances", "[]"}}));
  long separations = 0;
  bool was_in = true;
  while (stiff.step_index() < stiff.total_steps()) {
    ASSERT_EQ(stiff.step(), Status::kOk) << stiff.failure();
    const bool in = stiff.sample().delta > 0.0;
    separations += was_in && !in;
    was_in = in;
  }
  std::printf("Kelvin-Voigt 1e7 N/m, m_m = 1.2 kg: %ld separations\n", separations);
  EXPECT_GT(separations, 0);
}

}  // namespace
}  // namespace fuzzyforce
