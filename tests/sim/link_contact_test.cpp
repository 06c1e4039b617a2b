// The link-workpiece check of the metrics (MetricsAccumulator::set_links, link_contact_s): link
// capsules against the surface's signed distance, checked against closed forms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/geometry/surface.hpp"
#include "fuzzyforce/geometry/surface3d.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// one revolute joint about z at (0, 0, 1) on a fixed base: link 0 the segment from the base
// origin up to it (radius 0.05), link 1 (the tool's) from it to the tool point 0.5 m along the
// joint frame's x axis, at height 1
SerialChain one_joint_arm() {
  ChainDescription d;
  ChainJoint j;
  j.name = "j1";
  j.X_tree.t = Eigen::Vector3d(0.0, 0.0, 1.0);
  j.body.mass = 1.0;
  j.body.com = Eigen::Vector3d(0.25, 0.0, 0.0);
  j.body.I_com = 0.01 * Eigen::Matrix3d::Identity();
  d.joints.push_back(j);
  d.tool.t = Eigen::Vector3d(0.5, 0.0, 0.0);
  d.link_radii = {0.05, std::nan("")};
  return SerialChain(d);
}

double penetration(const RobotModel& arm, const Surface& s, double q0, int& link) {
  MetricsAccumulator acc(0.0, 10.0, 12.0, kInf);
  acc.set_links(arm, s);
  VectorQ q = VectorQ::Constant(arm.dof(), q0);
  return acc.link_penetration(q, link);
}

TEST(LinkPoints, EndAtTheToolFrame) {
  const SerialChain arm = one_joint_arm();
  LinkPoints p;
  VectorQ q(1);
  q << 0.7;
  ASSERT_EQ(arm.link_points(q, p), 3);
  Eigen::Vector3d tool;
  Eigen::Matrix3d R;
  arm.tool_frame(q, tool, R);
  EXPECT_LT((p[2] - tool).norm(), 1e-15);
  EXPECT_LT((p[1] - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(), 1e-15);
  EXPECT_LT((tool - Eigen::Vector3d(0.5 * std::cos(0.7), 0.5 * std::sin(0.7), 1.0)).norm(), 1e-15);

  const Planar2Link planar{Planar2LinkParams{}};
  VectorQ q2(2);
  q2 << 0.3, 1.1;
  ASSERT_EQ(planar.link_points(q2, p), 4);
  planar.tool_frame(q2, tool, R);
  EXPECT_LT((p[3] - tool).norm(), 1e-15);
  EXPECT_NEAR((p[2] - p[1]).norm(), 0.6, 1e-15);
}

TEST(LinkPoints, RadiiFromTheUrdfPrimitives) {
  UrdfChainOptions o;
  o.base = "base";
  o.tip = "tool";
  o.task = TaskKind::kPlanar;
  const SerialChain arm(read_urdf_chain(std::string(FF_SOURCE_DIR) + "/robots/planar_2link.urdf", o));
  // the base's cylinder of radius 0.05, the links' 0.6 x 0.04 x 0.04 boxes
  EXPECT_DOUBLE_EQ(arm.link_radius(0), 0.05);
  EXPECT_DOUBLE_EQ(arm.link_radius(1), 0.02);
  EXPECT_DOUBLE_EQ(arm.link_radius(2), 0.02);
  EXPECT_TRUE(std::isnan(arm.link_radius(3)));
}

// a plane tilted 45 degrees through (0, 0, 0.2): along link 0 (the z axis from 0 to 1) the signed
// distance -(x + z - 0.2) / sqrt 2 is largest at the base, 0.2 / sqrt 2; the capsule adds 0.05
TEST(LinkContact, CapsuleThroughAPlaneIsTheClosedForm) {
  const SerialChain arm = one_joint_arm();
  const auto plane = make_plane(Eigen::Vector3d(0.0, 0.0, 0.2), Eigen::Vector3d(1.0, 0.0, 1.0),
                                Solid::kInside);
  int link = -2;
  EXPECT_NEAR(penetration(arm, *plane, 0.4, link), 0.2 / std::sqrt(2.0) + 0.05, 1e-12);
  EXPECT_EQ(link, 0);
}

// a ball of radius 0.3 centred 0.2 m beside the z axis: link 0's axis comes within 0.2 of the
// centre, so it is 0.1 deep, the capsule 0.15; the tool's link (at z = 1, 0.5 above the
// centre) stays out
TEST(LinkContact, CapsuleThroughASphereIsTheClosedForm) {
  const SerialChain arm = one_joint_arm();
  const auto ball = make_sphere(Eigen::Vector3d(0.2, 0.0, 0.5), 0.3, Solid::kInside);
  int link = -2;
  EXPECT_NEAR(penetration(arm, *ball, -1.0, link), 0.15, 1e-9);
  EXPECT_EQ(link, 0);
}

// the paper's arm with the tool on the far side of the disc: the forearm crosses it; its depth
// is R minus the distance of the disc's centre from the forearm (the closest point inside the
// checked stretch, kToolZone short of the tool), from the elbow and tool written out here
TEST(LinkContact, PaperForearmThroughTheDisc) {
  const Planar2Link arm{Planar2LinkParams{}};
  const Eigen::Vector2d c(0.8, -0.4);
  const auto disc = make_circle(c, 0.3, Solid::kInside);
  const double q1 = -0.9, q2 = 1.2;
  const Eigen::Vector2d e(0.6 * std::cos(q1), 0.6 * std::sin(q1));
  const Eigen::Vector2d tool = e + 0.6 * Eigen::Vector2d(std::cos(q1 + q2), std::sin(q1 + q2));
  const Eigen::Vector2d u = (tool - e).normalized();
  const double s = std::clamp(u.dot(c - e), 0.0, 0.6 - MetricsAccumulator::kToolZone);
  const double want = 0.3 - (e + s * u - c).norm();
  ASSERT_GT(want, 0.05);  // the pose does put the forearm through the disc
  MetricsAccumulator acc(0.0, 10.0, 12.0, kInf);
  acc.set_links(arm, *disc);
  VectorQ q(2);
  q << q1, q2;
  int link = -2;
  EXPECT_NEAR(acc.link_penetration(q, link), want, 1e-9);
  EXPECT_EQ(link, 2);
}

// the tool pressed 1 mm into a wall it meets head-on is no link contact (the tool zone); over a
// run a wall (unbounded) is not checked, the arm far from a ball gives 0 s and no warning, inside
// it the time adds up and warns
TEST(LinkContact, TimeAndWarningOverARun) {
  const SerialChain arm = one_joint_arm();
  const auto wall = make_plane(Eigen::Vector3d(0.499, 0.0, 0.0), Eigen::Vector3d(-1.0, 0.0, 0.0),
                               Solid::kInside);
  int link = -2;
  EXPECT_LT(penetration(arm, *wall, 0.0, link), 0.0);

  const auto run = [&](const Surface& s) {
    MetricsAccumulator acc(0.0, 10.0, 12.0, kInf);
    acc.set_links(arm, s);
    SimSample smp = make_sim_sample(1, 3);
    for (int k = 0; k <= 100; ++k) {
      smp.t = 0.01 * k;
      smp.q[0] = 0.02 * k;
      acc.add(smp, k == 0 ? 0.0 : 0.01);
    }
    return acc.finish(100, 0.0);
  };
  // a plane bounds no part: the links are not checked (0, no warning) though they are inside it
  // (link 0 at x = 0 < 0.499 only when the wall faces the other way: flipped here)
  const auto half_space = make_plane(Eigen::Vector3d(0.499, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0),
                                     Solid::kInside);
  EXPECT_GT(penetration(arm, *half_space, 0.0, link), 0.4);
  // (the samples have no contact force: "no contact" warns in every run here)
  const auto warned = [](const Metrics& m) {
    bool w = false;
    for (const auto& s : m.warnings) w = w || s.find("link contact") != std::string::npos;
    return w;
  };
  const Metrics m_plane = run(*half_space);
  EXPECT_EQ(m_plane.link_contact_s, 0.0);
  EXPECT_FALSE(warned(m_plane));
  const auto far = make_sphere(Eigen::Vector3d(3.0, 0.0, 0.5), 0.3, Solid::kInside);
  const Metrics m_far = run(*far);
  EXPECT_EQ(m_far.link_contact_s, 0.0);
  EXPECT_FALSE(warned(m_far));

  const auto ball = make_sphere(Eigen::Vector3d(0.2, 0.0, 0.5), 0.3, Solid::kInside);
  const Metrics m_in = run(*ball);
  EXPECT_NEAR(m_in.link_contact_s, 1.0, 1e-12);
  EXPECT_TRUE(warned(m_in));
  EXPECT_NE(m_in.to_json().find("\"link_contact_s\": 1"), std::string::npos);
}

}  // namespace
}  // namespace fuzzyforce
