#pragma once
// Small 3-D surfaces for the trajectory tests, written here against the Surface interface only
// (surface.hpp conventions: d > 0 inside the solid, n outward, grad d = -n, H = Hessian of d at
// p). Closed forms, so the projection's tests do not depend on another layer's solvers.
//  - LocalPlane: d = -(p - p0).n; H = 0.
//  - LocalSphere (solid inside): d = R - |p - c|, n = (p - c)/r, H = -(I - n n^T)/r;
//    solid outside (a spherical cavity) flips d, n and H.
//  - LocalTorus about z (solid inside the tube): with C the closest point of the core circle of
//    radius Rc, q = p - C, r = |q|: d = a - r, n = q / r,
//    H = -((I - n n^T) - (Rc / rho) e_phi e_phi^T) / r. Its principal curvatures change along
//    the surface (the projection's dH/dt term is not zero there, unlike on a plane or sphere).

#include <Eigen/Geometry>
#include <cmath>

#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce::testing {

// an orthonormal tangent pair of the unit n (deterministic, any choice is valid)
inline void fill_tangents(const Eigen::Vector3d& n, SurfaceQuery& out) {
  const Eigen::Vector3d a =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = (a - a.dot(n) * n).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);
  out.tangents.col(0) = t1;
  out.tangents.col(1) = t2;
}

class LocalPlane final : public Surface {
 public:
  LocalPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal)
      : p0_(point), n_(normal.normalized()) {}
  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "local_plane"; }
  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    const Eigen::Vector3d x = p.head<3>();
    out.distance = -(x - p0_).dot(n_);
    out.closest = x + out.distance * n_;
    out.normal = n_;
    fill_tangents(n_, out);
    out.curvature = 0.0;
    out.hessian.setZero();
  }

 private:
  Eigen::Vector3d p0_, n_;
};

class LocalSphere final : public Surface {
 public:
  LocalSphere(const Eigen::Vector3d& center, double radius, bool solid_inside = true)
      : c_(center), R_(radius), sign_(solid_inside ? 1.0 : -1.0) {}
  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "local_sphere"; }
  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    const Eigen::Vector3d q = p.head<3>() - c_;
    const double r = q.norm();
    const Eigen::Vector3d e = r > 0.0 ? Eigen::Vector3d(q / r) : Eigen::Vector3d::UnitZ();
    out.distance = sign_ * (R_ - r);
    out.closest = c_ + R_ * e;
    out.normal = sign_ * e;
    fill_tangents(e, out);
    out.curvature = sign_ / R_;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - e * e.transpose();
    out.hessian = (-sign_ / r) * P;
  }

 private:
  Eigen::Vector3d c_;
  double R_, sign_;
};

class LocalTorus final : public Surface {
 public:
  LocalTorus(double core_radius, double tube_radius) : Rc_(core_radius), a_(tube_radius) {}
  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "local_torus"; }
  void query(const VectorX& p, SurfaceQuery& out) const noexcept override {
    const Eigen::Vector3d x = p.head<3>();
    const double rho = std::hypot(x.x(), x.y());
    const Eigen::Vector3d e_rho(x.x() / rho, x.y() / rho, 0.0),
        e_phi(-x.y() / rho, x.x() / rho, 0.0);
    const Eigen::Vector3d q = x - Rc_ * e_rho;
    const double r = q.norm();
    const Eigen::Vector3d n = q / r;
    out.distance = a_ - r;
    out.closest = Rc_ * e_rho + a_ * n;
    out.normal = n;
    out.tangents.col(0) = e_phi;
    out.tangents.col(1) = n.cross(e_phi);
    // mean of the principal curvatures at the closest point (convex seen from outside: > 0)
    const double cth = n.dot(e_rho);
    out.curvature = 0.5 * (1.0 / a_ + cth / (Rc_ + a_ * cth));
    out.hessian = (-1.0 / r) * (Eigen::Matrix3d::Identity() - n * n.transpose() -
                                (Rc_ / rho) * e_phi * e_phi.transpose());
  }

 private:
  double Rc_, a_;
};

}  // namespace fuzzyforce::testing
