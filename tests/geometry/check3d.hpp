#pragma once
/// \file check3d.hpp
/// Checks every 3-D surface must pass, shared by the plane/sphere/cylinder, heightfield and mesh
/// tests: a well-formed frame, grad d = -n and H = -dn/dp by central differences, and the
/// curvature the Hessian implies.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce::test {

inline VectorX vec3(const Eigen::Vector3d& p) {
  VectorX v(3);
  v << p.x(), p.y(), p.z();
  return v;
}

inline SurfaceQuery query3(const Surface& s, const Eigen::Vector3d& p) {
  SurfaceQuery q = make_surface_query(3);
  s.query(vec3(p), q);
  return q;
}

inline Eigen::Vector3d n3(const SurfaceQuery& q) { return q.normal.head<3>(); }
inline Eigen::Matrix3d h3(const SurfaceQuery& q) { return q.hessian.topLeftCorner<3, 3>(); }

/// Sizes, unit normal, orthonormal right-handed tangents (t1 x t2 = n), a symmetric Hessian that
/// annihilates the normal, and p = closest - d n.
inline void expect_well_formed(const SurfaceQuery& q, const Eigen::Vector3d& p,
                               double tol = 1e-12) {
  ASSERT_EQ(q.closest.size(), 3);
  ASSERT_EQ(q.normal.size(), 3);
  ASSERT_EQ(q.tangents.rows(), 3);
  ASSERT_EQ(q.tangents.cols(), 2);
  ASSERT_EQ(q.hessian.rows(), 3);
  ASSERT_EQ(q.hessian.cols(), 3);
  const Eigen::Vector3d n = n3(q);
  const Eigen::Vector3d t1 = q.tangents.col(0), t2 = q.tangents.col(1);
  EXPECT_NEAR(n.norm(), 1.0, 1e-14);
  EXPECT_NEAR(t1.norm(), 1.0, 1e-14);
  EXPECT_NEAR(t2.norm(), 1.0, 1e-14);
  EXPECT_NEAR(t1.dot(t2), 0.0, 1e-14);
  EXPECT_NEAR(t1.dot(n), 0.0, 1e-14);
  EXPECT_LE((t1.cross(t2) - n).norm(), 1e-14);
  const Eigen::Matrix3d H = h3(q);
  const double scale = std::max(1.0, H.norm());
  EXPECT_LE((H - H.transpose()).norm(), 1e-14 * scale);
  EXPECT_LE((H * n).norm(), 1e-13 * scale);
  const Eigen::Vector3d c = q.closest.head<3>();
  EXPECT_LE((c - q.distance * n - p).norm(), tol * (1.0 + p.norm()))
      << "p=" << p.transpose() << " closest=" << c.transpose() << " d=" << q.distance;
}

/// grad d = -n and H = d(grad d)/dp = -dn/dp by central differences of step h; the tolerances are
/// absolute on the gradient and relative to |H| (plus 1e-9 / h) on the Hessian.
inline void expect_derivatives(const Surface& s, const Eigen::Vector3d& p, double h,
                               double grad_tol, double hess_tol) {
  const SurfaceQuery q = query3(s, p);
  Eigen::Matrix3d fd;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(k) = h;
    const SurfaceQuery qp = query3(s, p + e);
    const SurfaceQuery qm = query3(s, p - e);
    const double grad = (qp.distance - qm.distance) / (2.0 * h);
    EXPECT_NEAR(grad, -q.normal(k), grad_tol) << "p=" << p.transpose() << " axis " << k;
    fd.col(k) = -(n3(qp) - n3(qm)) / (2.0 * h);
  }
  const Eigen::Matrix3d H = h3(q);
  EXPECT_LE((fd - H).norm(), hess_tol * H.norm() + 1e-9 / h)
      << "p=" << p.transpose() << " d=" << q.distance << "\nH=\n"
      << H << "\nfd=\n"
      << fd;
}

/// The mean curvature at the closest point that the Hessian at p implies: the tangential
/// eigenvalues l_i = -k_i / (1 - k_i d) of H give k_i = -l_i / (1 - l_i d).
inline double curvature_from_hessian(const SurfaceQuery& q) {
  const Eigen::Matrix<double, 3, 2> T = q.tangents.topLeftCorner<3, 2>();
  const Eigen::Matrix2d L = T.transpose() * h3(q) * T;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(L);
  double sum = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double l = eig.eigenvalues()(i);
    sum += -l / (1.0 - l * q.distance);
  }
  return 0.5 * sum;
}

}  // namespace fuzzyforce::test
