// the circle in a plane of any normal: its basis, closed forms and derivatives, and its reduction
// to the paper's planar circle for n = z
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "trajectory/check.hpp"

namespace fuzzyforce {
namespace {

using testing::at;

TrajectorySpec circle3(const Eigen::Vector3d& normal) {
  TrajectorySpec s;
  s.type = TrajectoryType::kCircle;
  s.center = {0.4, -0.1, 0.3};
  s.radius = 0.12;
  s.angular_velocity = 1.3;
  s.phase = 0.7;
  s.normal = {normal.x(), normal.y(), normal.z()};
  return s;
}

// the normals tried: the axes, both poles, near the south pole, and seeded random directions
std::vector<Eigen::Vector3d> normals() {
  std::vector<Eigen::Vector3d> out{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   {0.0, 1e-9, -1.0},        {1e-12, 0.0, -1.0},
                                   {0.3, -0.2, 2.0},         {-1.0, 1.0, 0.0}};
  std::mt19937_64 rng(20240613);
  std::normal_distribution<double> g;
  for (int i = 0; i < 40; ++i) out.emplace_back(g(rng), g(rng), g(rng));
  return out;
}

// e1 and e2 read back from the trajectory: x(theta = 0) = c + R e2, v(theta = 0) = -R w e1
void basis_of(const Trajectory& tr, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const TrajectorySpec& s = tr.spec();
  const double t0 = -s.phase / s.angular_velocity;
  const Reference r = at(tr, t0);
  const Eigen::Vector3d c(s.center[0], s.center[1], s.center[2]);
  e2 = (r.x.head<3>() - c) / s.radius;
  e1 = -r.v.head<3>() / (s.radius * s.angular_velocity);
}

// (e1, e2, n) is right-handed and orthonormal, and e1, e2 are x, y turned by the shortest
// rotation from z to n (Eigen's FromTwoVectors, away from the south pole where that rotation
// is not unique; at n = -z the documented half turn about y)
TEST(Circle3d, BasisIsTheShortestRotationOfXAndY) {
  for (const Eigen::Vector3d& raw : normals()) {
    SCOPED_TRACE(::testing::Message() << "n " << raw.transpose());
    const Eigen::Vector3d n = raw.normalized();
    const Trajectory tr(circle3(raw), 3);
    Eigen::Vector3d e1, e2;
    basis_of(tr, e1, e2);
    EXPECT_NEAR(e1.norm(), 1.0, 1e-14);
    EXPECT_NEAR(e2.norm(), 1.0, 1e-14);
    EXPECT_NEAR(e1.dot(e2), 0.0, 1e-14);
    EXPECT_LT((e1.cross(e2) - n).norm(), 1e-14);
    if (n.z() > -0.99) {
      const Eigen::Matrix3d Rot =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
      EXPECT_LT((e1 - Rot.col(0)).norm(), 1e-13);
      EXPECT_LT((e2 - Rot.col(1)).norm(), 1e-13);
    }
    if (n == -Eigen::Vector3d::UnitZ()) {
      EXPECT_LT((e1 + Eigen::Vector3d::UnitX()).norm(), 1e-15);
      EXPECT_LT((e2 - Eigen::Vector3d::UnitY()).norm(), 1e-15);
    }
  }
}

// radius, plane, speed, centripetal acceleration and the sense of rotation, for every normal
TEST(Circle3d, UniformMotionOnItsRadiusInItsPlane) {
  for (const Eigen::Vector3d& raw : normals()) {
    SCOPED_TRACE(::testing::Message() << "n " << raw.transpose());
    const Eigen::Vector3d n = raw.normalized();
    const TrajectorySpec s = circle3(raw);
    const Trajectory tr(s, 3);
    const Eigen::Vector3d c(s.center[0], s.center[1], s.center[2]);
    const double R = s.radius, w = s.angular_velocity;
    for (double t : {0.0, 0.4, 1.9, 7.3, 55.0}) {
      const Reference r = at(tr, t);
      const Eigen::Vector3d x = r.x.head<3>() - c, v = r.v.head<3>(), a = r.a.head<3>();
      EXPECT_NEAR(x.norm(), R, 1e-15);
      EXPECT_NEAR(x.dot(n), 0.0, 1e-15);
      EXPECT_NEAR(v.norm(), R * std::abs(w), 1e-14);
      EXPECT_NEAR(v.dot(x), 0.0, 1e-15);
      EXPECT_LT((a + w * w * x).norm(), 1e-14);
      EXPECT_GT(x.cross(v).dot(n), 0.0);  // w > 0: counter-clockwise about n
    }
  }
}

TEST(Circle3d, DerivativesAreThoseOfThePosition) {
  for (const Eigen::Vector3d& raw : normals()) {
    SCOPED_TRACE(::testing::Message() << "n " << raw.transpose());
    const Trajectory tr(circle3(raw), 3);
    testing::expect_fd(tr, {0.0, 0.3, 1.1, 2.9, 7.5, 31.0}, 1e-5, 1e-10, 1e-10);
  }
}

// n = z is the paper's formula bit for bit (the planar circle, third axis at the centre)
TEST(Circle3d, NormalAlongZIsThePlanarCircleExactly) {
  TrajectorySpec planar = circle3(Eigen::Vector3d::UnitZ());
  planar.normal.clear();
  for (const std::vector<double>& z : {std::vector<double>{0, 0, 1}, {0, 0, 2.5}}) {
    TrajectorySpec s = circle3(Eigen::Vector3d::UnitZ());
    s.normal = z;
    const Trajectory a(planar, 3), b(s, 3);
    for (double t : {0.0, 0.1, 1.0, 3.3, 10.0, 123.4}) {
      const Reference ra = at(a, t), rb = at(b, t);
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(ra.x[i], rb.x[i]) << "t " << t << " axis " << i;
        EXPECT_EQ(ra.v[i], rb.v[i]) << "t " << t << " axis " << i;
        EXPECT_EQ(ra.a[i], rb.a[i]) << "t " << t << " axis " << i;
      }
    }
  }
}

// a normal needs a 3-D task, of 3 values, not zero
TEST(Circle3d, BadNormalThrowsNamingTheKey) {
  TrajectorySpec planar;
  planar.radius = 0.1;
  planar.normal = {0.0, 1.0};
  TrajectorySpec zero = circle3(Eigen::Vector3d::Zero());
  TrajectorySpec two = circle3(Eigen::Vector3d::UnitZ());
  two.normal = {0.0, 1.0};
  for (const auto& [spec, dim] : {std::pair{planar, 2}, std::pair{zero, 3}, std::pair{two, 3}}) {
    try {
      Trajectory tr(spec, dim);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("trajectory.normal"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fuzzyforce
