// what a URDF says about its joints beyond the geometry and the inertias: the position, velocity
// and effort limits (kept, and a range with lower >= upper refused naming the joint) and the
// <dynamics damping friction>, which act only when the chain asks for them (a plant's
// joint_dynamics) and then dissipate exactly the power -dq^T (D dq + F tanh(dq / v_s))
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <string>
#include <utility>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"

namespace fuzzyforce {
namespace {

const std::string kInertia = R"(<inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0" ixz="0" iyz="0"/>)";

// l0 -j1 (about z)-> l1 -j2 (about y)-> l2 -j3 (prismatic along x)-> l3; `j2_type` and its
// <limit>, and each joint's <dynamics>
struct Arm {
  std::string j2_type = "revolute";
  std::string j2_limit = R"(<limit lower="-2" upper="1.5" effort="40" velocity="2.5"/>)";
  std::string j3_limit = R"(<limit lower="0" upper="0.3" effort="100" velocity="0.5"/>)";
  std::string j1_dynamics = R"(<dynamics damping="0.7" friction="0.3"/>)";
  std::string j2_dynamics = R"(<dynamics damping="0.2"/>)";

  std::string text() const {
    return R"(<robot name="arm">
  <link name="l0"/>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="87" velocity="2.175"/>)" +
           j1_dynamics + R"(</joint>
  <link name="l1"><inertial><origin xyz="0 0 0.1"/><mass value="2"/>)" + kInertia + R"(</inertial></link>
  <joint name="j2" type=")" + j2_type + R"("><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/>)" + j2_limit + j2_dynamics + R"(</joint>
  <link name="l2"><inertial><origin xyz="0.2 0 0"/><mass value="1.5"/>)" + kInertia + R"(</inertial></link>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>)" + j3_limit + R"(</joint>
  <link name="l3"><inertial><mass value="0.5"/>)" + kInertia + R"(</inertial></link>
</robot>
)";
  }
};

UrdfChainOptions options(bool joint_dynamics = false) {
  UrdfChainOptions o;
  o.base = "l0";
  o.tip = "l3";
  o.joint_dynamics = joint_dynamics;
  return o;
}

std::string refusal(const std::string& xml) {
  try {
    parse_urdf_chain(xml, "arm.urdf", options());
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(UrdfLimits, LimitsAndDynamicsAreKeptAsWritten) {
  const SerialChain arm(parse_urdf_chain(Arm{}.text(), "arm.urdf", options()));
  ASSERT_EQ(arm.dof(), 3);
  const JointLimits j1 = arm.joint_limits(0), j2 = arm.joint_limits(1), j3 = arm.joint_limits(2);
  EXPECT_EQ(j1.lower, -2.5);
  EXPECT_EQ(j1.upper, 2.5);
  EXPECT_EQ(j1.velocity, 2.175);
  EXPECT_EQ(j1.effort, 87.0);
  EXPECT_EQ(j2.lower, -2.0);
  EXPECT_EQ(j2.upper, 1.5);
  EXPECT_EQ(j3.lower, 0.0);
  EXPECT_EQ(j3.upper, 0.3);
  EXPECT_EQ(j3.velocity, 0.5);
  EXPECT_EQ(j3.effort, 100.0);
  const ChainDescription& d = arm.description();
  EXPECT_EQ(d.joints[0].damping, 0.7);
  EXPECT_EQ(d.joints[0].friction, 0.3);
  EXPECT_EQ(d.joints[1].damping, 0.2);
  EXPECT_EQ(d.joints[1].friction, 0.0);  // not written: 0
  EXPECT_EQ(d.joints[2].damping, 0.0);   // no <dynamics>
  EXPECT_FALSE(d.joint_dynamics);
}

TEST(UrdfLimits, AContinuousJointHasNoPositionLimitsButKeepsItsOthers) {
  Arm a;
  a.j2_type = "continuous";
  a.j2_limit = R"(<limit effort="40" velocity="2.5"/>)";
  const SerialChain arm(parse_urdf_chain(a.text(), "arm.urdf", options()));
  const JointLimits l = arm.joint_limits(1);
  EXPECT_TRUE(std::isinf(l.lower) && l.lower < 0.0);
  EXPECT_TRUE(std::isinf(l.upper) && l.upper > 0.0);
  EXPECT_EQ(l.velocity, 2.5);
  EXPECT_EQ(l.effort, 40.0);
}

// lower >= upper used to be read silently as "unlimited"; a joint that cannot move, or one whose
// bounds were left out (urdfdom reads them as 0), is a description error and named
TEST(UrdfLimits, AnEmptyPositionRangeIsRefusedNamingTheJoint) {
  Arm a;
  a.j2_limit = R"(<limit effort="40" velocity="2.5"/>)";
  EXPECT_EQ(refusal(a.text()),
            "arm.urdf: robot: joint 'j2' on the path from base to tip: expected lower < upper in "
            "its <limit> (rad), found lower = 0, upper = 0 (an absent bound reads as 0): a joint "
            "that cannot move is type fixed, a revolute joint without position limits is type "
            "continuous");
  a = Arm{};
  a.j3_limit = R"(<limit lower="0.3" upper="0.1" effort="100" velocity="0.5"/>)";
  EXPECT_EQ(refusal(a.text()),
            "arm.urdf: robot: joint 'j3' on the path from base to tip: expected lower < upper in "
            "its <limit> (m), found lower = 0.3, upper = 0.1 (an absent bound reads as 0): a joint "
            "that cannot move is type fixed");
  // off the path it does not matter: a chain that ends before j3
  UrdfChainOptions o = options();
  o.tip = "l2";
  EXPECT_EQ(parse_urdf_chain(a.text(), "arm.urdf", o).joints.size(), 2u);
}

TEST(UrdfLimits, NegativeDampingOrFrictionIsRefused) {
  Arm a;
  a.j2_dynamics = R"(<dynamics damping="-0.2" friction="0.1"/>)";
  EXPECT_EQ(refusal(a.text()),
            "arm.urdf: robot: joint 'j2': expected <dynamics> damping >= 0 and friction >= 0, "
            "found damping = -0.2, friction = 0.1");
}

// the joint torques D dq + F tanh(dq / v_s) are added to c and nothing else changes
TEST(UrdfLimits, JointDynamicsAddDampingAndFrictionToCOnly) {
  const SerialChain off(parse_urdf_chain(Arm{}.text(), "arm.urdf", options(false)));
  const SerialChain on(parse_urdf_chain(Arm{}.text(), "arm.urdf", options(true)));
  VectorQ q(3), dq(3);
  q << 0.4, -0.7, 0.1;
  dq << 0.9, -0.004, 0.3;  // j2 inside the friction's regularization band
  RobotData a = make_data(off), b = make_data(on);
  off.compute(q, dq, a);
  on.compute(q, dq, b);
  const double D[3] = {0.7, 0.2, 0.0}, F[3] = {0.3, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    const double want = D[i] * dq[i] + F[i] * std::tanh(dq[i] / kJointFrictionSpeed);
    EXPECT_NEAR(b.c[i] - a.c[i], want, 1e-14) << i;
  }
  EXPECT_EQ((b.M - a.M).norm(), 0.0);
  EXPECT_EQ((b.g - a.g).norm(), 0.0);
  EXPECT_EQ((b.J - a.J).norm(), 0.0);
  EXPECT_EQ((b.Jdot_dq - a.Jdot_dq).norm(), 0.0);
}

// the unactuated arm with joint dynamics loses energy at the rate the joints dissipate:
// d(T + V)/dt = -dq^T (D dq + F tanh(dq / v_s)), checked by a central difference of the energy
// along the motion M qdd = -c - g (second-order accurate in h)
TEST(UrdfLimits, JointDynamicsDissipateTheirPower) {
  const SerialChain arm(parse_urdf_chain(Arm{}.text(), "arm.urdf", options(true)));
  const auto qdd_at = [&](const VectorQ& q, const VectorQ& dq) {
    RobotData d = make_data(arm);
    arm.compute(q, dq, d);
    return VectorQ(d.M.ldlt().solve(-d.c - d.g));
  };
  const auto energy = [&](const VectorQ& q, const VectorQ& dq) {
    return arm.kinetic_energy(q, dq) + arm.potential_energy(q);
  };
  VectorQ q(3), dq(3);
  q << 0.3, 0.5, 0.15;
  dq << 1.1, -0.6, 0.2;
  const double D[3] = {0.7, 0.2, 0.0}, F[3] = {0.3, 0.0, 0.0};
  double power = 0.0;
  for (int i = 0; i < 3; ++i) power -= dq[i] * (D[i] * dq[i] + F[i] * std::tanh(dq[i] / kJointFrictionSpeed));
  ASSERT_LT(power, -0.5);
  // one RK4 step of (q, dq) by h (forward or backward)
  const auto rk4 = [&](const VectorQ& x, const VectorQ& v, double h) {
    const VectorQ a1 = qdd_at(x, v);
    const VectorQ x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1;
    const VectorQ a2 = qdd_at(x2, v2);
    const VectorQ x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
    const VectorQ a3 = qdd_at(x3, v3);
    const VectorQ x4 = x + h * v3, v4 = v + h * a3;
    const VectorQ a4 = qdd_at(x4, v4);
    return std::make_pair(VectorQ(x + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4)),
                          VectorQ(v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)));
  };
  const double h = 1e-4;
  const auto [qf, vf] = rk4(q, dq, h);
  const auto [qb, vb] = rk4(q, dq, -h);
  const double dE = (energy(qf, vf) - energy(qb, vb)) / (2.0 * h);
  EXPECT_NEAR(dE, power, 1e-6 * std::abs(power));
}

}  // namespace
}  // namespace fuzzyforce
