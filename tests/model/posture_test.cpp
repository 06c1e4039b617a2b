// the multi-start inverse kinematics (model/posture.hpp) on arms whose answers are known in
// closed form: a one-joint arm (a tool on a circle, the joint range short of a full turn) whose
// solver, started at the rest posture, runs into a limit while a seed reaches; a target off the
// circle (the residual is the radial distance) and one past the range (the residual is the chord
// to the limit, with the joint named at it)
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fuzzyforce/model/posture.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "support/one_joint_arm.hpp"

namespace fuzzyforce {
namespace {

constexpr double kRadius = 0.5;  // the tool's distance from the joint axis
constexpr double kLimit = 3.0;   // rad, the range is [-kLimit, kLimit]

SerialChain one_joint(TaskKind task) {
  const std::string urdf = testing::one_joint_urdf();
  UrdfChainOptions o;
  o.base = "base";
  o.tip = "arm";
  o.task = task;
  o.tool.t = {kRadius, 0.0, 0.0};
  return SerialChain(parse_urdf_chain(urdf, "one.urdf", o));
}

VectorX on_circle(double angle, double radius = kRadius) {
  VectorX x(2);
  x << radius * std::cos(angle), radius * std::sin(angle);
  return x;
}

TEST(Posture, SeedsAreTheHaltonPointsOfTheJointRanges) {
  const SerialChain arm = one_joint(TaskKind::kPlanar);
  VectorQ rest(1);
  rest << -2.9;
  EXPECT_EQ(posture_seed(arm, rest, 0)[0], -2.9);
  // base 2: 1/2, 1/4, 3/4, 1/8 of the range
  const double fractions[] = {0.5, 0.25, 0.75, 0.125};
  for (int i = 1; i <= 4; ++i) {
    EXPECT_DOUBLE_EQ(posture_seed(arm, rest, i)[0], -kLimit + 2.0 * kLimit * fractions[i - 1]) << i;
  }
  for (int i = 1; i <= kPostureSeeds; ++i) {
    const double q = posture_seed(arm, rest, i)[0];
    EXPECT_TRUE(q > -kLimit && q < kLimit) << i;
  }
}

TEST(Posture, ASeedReachesWhatTheRestPostureCannot) {
  const SerialChain arm = one_joint(TaskKind::kPlanar);
  VectorQ rest(1);
  rest << -2.9;
  // the target at +2.9 rad: from -2.9 the nearer way round crosses the limit at -3
  const VectorX x = on_circle(2.9);
  VectorQ q = rest;
  EXPECT_FALSE(arm.inverse_kinematics_rest(x, true, rest, q));
  const Posture p = find_posture(arm, x, true, rest);
  ASSERT_TRUE(p.reached);
  EXPECT_GE(p.start, 1);
  EXPECT_NEAR(p.q[0], 2.9, 1e-9);
  EXPECT_LT(p.position_error, 1e-9);
  // a target the rest posture reaches is found from it, as the single solver finds it
  const VectorX near = on_circle(-2.5);
  VectorQ single = rest;
  ASSERT_TRUE(arm.inverse_kinematics_rest(near, true, rest, single));
  const Posture first = find_posture(arm, near, true, rest);
  EXPECT_EQ(first.start, 0);
  EXPECT_EQ(first.q[0], single[0]);
}

TEST(Posture, OutOfReachKeepsTheSmallestResidual) {
  const SerialChain arm = one_joint(TaskKind::kPlanar);
  VectorQ rest(1);
  rest << 0.0;
  // off the circle, in range: the nearest tool point is radially below, 0.1 m away
  const Posture off = find_posture(arm, on_circle(1.0, kRadius + 0.1), true, rest);
  EXPECT_FALSE(off.reached);
  EXPECT_NEAR(off.position_error, 0.1, 1e-6);
  EXPECT_TRUE(off.at_limit.empty());
  // on the circle at pi, past the range: the nearest is a limit, a chord of pi - 3 rad away
  const Posture past = find_posture(arm, on_circle(3.14159265358979323846), true, rest);
  EXPECT_FALSE(past.reached);
  EXPECT_NEAR(past.position_error, 2.0 * kRadius * std::sin((3.14159265358979323846 - kLimit) / 2.0), 1e-6);
  ASSERT_EQ(past.at_limit.size(), 1u);
  EXPECT_EQ(past.at_limit[0], 0);
  EXPECT_NEAR(std::abs(past.q[0]), kLimit, 1e-12);
}

TEST(Posture, APoseTargetReportsItsAngle) {
  const SerialChain arm = one_joint(TaskKind::kPose);
  VectorQ rest(1);
  rest << 0.0;
  // the tool's position at 1 rad but its frame turned by 1.2 rad: no posture has both; the
  // residual holds a position error and an angle error, both positive
  const Eigen::Vector3d p(kRadius * std::cos(1.0), kRadius * std::sin(1.0), 0.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Posture found = find_posture_pose(arm, p, R, rest);
  EXPECT_FALSE(found.reached);
  EXPECT_GT(found.position_error + found.angle_error, 1e-3);
  // a reachable pose: the frame at 2 rad
  const Eigen::Vector3d p2(kRadius * std::cos(2.0), kRadius * std::sin(2.0), 0.0);
  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Posture ok = find_posture_pose(arm, p2, R2, rest);
  ASSERT_TRUE(ok.reached);
  EXPECT_NEAR(ok.q[0], 2.0, 1e-9);
}

}  // namespace
}  // namespace fuzzyforce
