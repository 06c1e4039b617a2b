#pragma once
#include <Eigen/Geometry>
// An n-link planar arm (1 <= n <= kMaxDof) in general form, so that the non-2x2 code paths of
// the library (compute_task_space on a 3x3 Jacobian, eq. 7 with bounded-dynamic products) have a
// model to run on. The task is the tool pose (x, y, phi) with phi the sum of the joint angles:
// a 3-link arm has a square 3x3 Jacobian, a 2-link one a 3x2 Jacobian whose rows x, y are those
// of Planar2Link (tests/model/planar_nlink_test.cpp proves both).
//
// Notation (links and joints numbered from 0): joint k turns link k by q_k relative to link
// k - 1; theta_i = q_0 + ... + q_i is the absolute angle of link i and w_i = dq_0 + ... + dq_i
// its angular velocity; u(a) = (cos a, sin a) and perp(v) = (-v_y, v_x) (z x v). Link i has
// length l_i, mass m_i, centre of mass at lc_i from joint i along the link and inertia I_i about
// its centre of mass.
//
//   joints            p_0 = 0,  p_{i+1} = p_i + l_i u(theta_i)          (p_n is the tool point)
//   centres of mass   c_i = p_i + lc_i u(theta_i)
//   Jacobian of a point r on link i, column k <= i:  dr/dq_k = perp(r - p_k)   (0 for k > i)
//   angular Jacobian of link i: 1 in columns k <= i
//
//   M_jk  = sum_{i >= max(j, k)} m_i perp(c_i - p_j) . perp(c_i - p_k) + I_i
//         = sum_{i >= max(j, k)} m_i (c_i - p_j) . (c_i - p_k) + I_i
//   c     = C(q, dq) dq = sum_i m_i Jc_i^T (Jdot_ci dq)   (virtual work with qdd = 0; the
//           rotational term I_i Jw_i^T dw_i/dt vanishes, Jw_i is constant and w x I w = 0 in the
//           plane), where Jdot_ci dq is the acceleration of c_i at qdd = 0:
//             a_{p,0} = 0,  a_{p,i+1} = a_{p,i} - l_i w_i^2 u(theta_i),
//             a_{c,i} = a_{p,i} - lc_i w_i^2 u(theta_i)
//   g_k   = dV/dq_k,  V = -sum_i m_i gvec . c_i,  so g_k = -sum_{i >= k} m_i gvec . perp(c_i - p_k)
//   x     = (p_n, theta_{n-1}),  J column k = (perp(p_n - p_k), 1),  xdot = J dq,
//   Jdot dq = (a_{p,n}, 0)
//   C(q, dq) = sum_i m_i Jc_i^T Jdot_ci with Jdot_ci column k = perp(cdot_i - pdot_k): then
//           C dq = c, and dM/dt - 2 C = sum_i m_i (Jdot_ci^T Jc_i - Jc_i^T Jdot_ci) is skew.
//   T     = sum_i 1/2 m_i |cdot_i|^2 + 1/2 I_i w_i^2  (from the velocities, not from M)

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fuzzyforce/model/robot_model.hpp"

namespace fuzzyforce::testing {

struct PlanarNLinkParams {
  std::vector<double> l, m, lc, I;  ///< one per link, SI units
  std::array<double, 2> gravity{0.0, -9.81};
};

class PlanarNLink final : public RobotModel {
 public:
  explicit PlanarNLink(PlanarNLinkParams p) : p_(std::move(p)) {
    const std::size_t n = p_.l.size();
    if (n < 1 || n > static_cast<std::size_t>(kMaxDof) || p_.m.size() != n || p_.lc.size() != n ||
        p_.I.size() != n) {
      throw std::invalid_argument(
          "planar_nlink: expected 1 to kMaxDof links, one of each "
          "parameter per link");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!(p_.l[i] > 0.0 && p_.m[i] > 0.0 && p_.lc[i] >= 0.0 && p_.lc[i] <= p_.l[i] &&
            p_.I[i] >= 0.0)) {
        throw std::invalid_argument("planar_nlink: non-physical link " + std::to_string(i));
      }
    }
  }

  int dof() const noexcept override { return static_cast<int>(p_.l.size()); }
  int task_dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "planar_nlink"; }
  const PlanarNLinkParams& params() const noexcept { return p_; }

  void compute(const VectorQ& q, const VectorQ& dq, RobotData& d) const noexcept override {
    const int n = dof();
    const Kinematics k = kinematics(q, dq);
    const Eigen::Vector2d gvec(p_.gravity[0], p_.gravity[1]);
    d.M.setZero(n, n);
    d.c.setZero(n);
    d.g.setZero(n);
    for (int i = 0; i < n; ++i) {
      for (int a = 0; a <= i; ++a) {
        const Eigen::Vector2d ra = k.c[i] - k.p[a];
        for (int b = 0; b <= i; ++b) d.M(a, b) += p_.m[i] * ra.dot(k.c[i] - k.p[b]) + p_.I[i];
        d.c[a] += p_.m[i] * perp(ra).dot(k.ac[i]);
        d.g[a] -= p_.m[i] * perp(ra).dot(gvec);
      }
    }
    d.x.resize(3);
    d.x << k.p[n], k.theta[n - 1];
    d.R = Eigen::AngleAxisd(k.theta[n - 1], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    d.J.resize(3, n);
    for (int a = 0; a < n; ++a) d.J.col(a) << perp(k.p[n] - k.p[a]), 1.0;
    d.xdot.noalias() = d.J * dq;
    d.Jdot_dq.resize(3);
    d.Jdot_dq << k.ap[n], 0.0;
  }

  void coriolis_matrix(const VectorQ& q, const VectorQ& dq, MatrixQ& C) const noexcept override {
    const int n = dof();
    const Kinematics k = kinematics(q, dq);
    C.setZero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int a = 0; a <= i; ++a) {
        for (int b = 0; b <= i; ++b) {
          C(a, b) += p_.m[i] * (k.c[i] - k.p[a]).dot(k.cd[i] - k.pd[b]);
        }
      }
    }
  }

  // the plain sum x = sum_i l_i u(theta_i), phi = theta_{n-1}, separate from compute()
  void forward_kinematics(const VectorQ& q, VectorX& x) const noexcept override {
    double theta = 0.0, px = 0.0, py = 0.0;
    for (int i = 0; i < dof(); ++i) {
      theta += q[i];
      px += p_.l[i] * std::cos(theta);
      py += p_.l[i] * std::sin(theta);
    }
    x.resize(3);
    x << px, py, theta;
  }

  // the tool point in the plane z = 0, turned by phi about z
  void tool_frame(const VectorQ& q, Eigen::Vector3d& p, Eigen::Matrix3d& R) const noexcept override {
    VectorX x;
    forward_kinematics(q, x);
    p << x[0], x[1], 0.0;
    R = Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }

  // closed form for n = 3 only (the wrist p_2 = x - l_2 u(phi), then the 2-link elbow with the
  // sign of q_1 chosen by elbow_positive); any other n returns false
  bool inverse_kinematics(const VectorX& x, bool elbow_positive,
                          VectorQ& q) const noexcept override {
    if (dof() != 3 || x.size() != 3) return false;
    const double l0 = p_.l[0], l1 = p_.l[1];
    const double wx = x[0] - p_.l[2] * std::cos(x[2]), wy = x[1] - p_.l[2] * std::sin(x[2]);
    const double c1 = (wx * wx + wy * wy - l0 * l0 - l1 * l1) / (2.0 * l0 * l1);
    if (!std::isfinite(c1) || c1 > 1.0 || c1 < -1.0) return false;
    const double q1 = (elbow_positive ? 1.0 : -1.0) * std::acos(c1);
    const double q0 = std::atan2(wy, wx) - std::atan2(l1 * std::sin(q1), l0 + l1 * std::cos(q1));
    q.resize(3);
    q << q0, q1, x[2] - q0 - q1;
    return true;
  }

  double kinetic_energy(const VectorQ& q, const VectorQ& dq) const noexcept override {
    const Kinematics k = kinematics(q, dq);
    double t = 0.0;
    for (int i = 0; i < dof(); ++i) {
      t += 0.5 * p_.m[i] * k.cd[i].squaredNorm() + 0.5 * p_.I[i] * k.w[i] * k.w[i];
    }
    return t;
  }

  double potential_energy(const VectorQ& q) const noexcept override {
    const Kinematics k = kinematics(q, VectorQ::Zero(dof()));
    const Eigen::Vector2d gvec(p_.gravity[0], p_.gravity[1]);
    double v = 0.0;
    for (int i = 0; i < dof(); ++i) v -= p_.m[i] * gvec.dot(k.c[i]);
    return v;
  }

 private:
  static Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

  // positions, velocities and accelerations at qdd = 0 of the joints (p, pd, ap; index n is the
  // tool point) and of the centres of mass (c, cd, ac)
  struct Kinematics {
    std::array<double, kMaxDof> theta{}, w{};
    std::array<Eigen::Vector2d, kMaxDof + 1> p, pd, ap;
    std::array<Eigen::Vector2d, kMaxDof> c, cd, ac;
  };

  Kinematics kinematics(const VectorQ& q, const VectorQ& dq) const noexcept {
    Kinematics k;
    k.p[0] = k.pd[0] = k.ap[0] = Eigen::Vector2d::Zero();
    double theta = 0.0, w = 0.0;
    for (int i = 0; i < dof(); ++i) {
      theta += q[i];
      w += dq[i];
      k.theta[i] = theta;
      k.w[i] = w;
      const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
      k.p[i + 1] = k.p[i] + p_.l[i] * u;
      k.pd[i + 1] = k.pd[i] + p_.l[i] * w * perp(u);
      k.ap[i + 1] = k.ap[i] - p_.l[i] * w * w * u;
      k.c[i] = k.p[i] + p_.lc[i] * u;
      k.cd[i] = k.pd[i] + p_.lc[i] * w * perp(u);
      k.ac[i] = k.ap[i] - p_.lc[i] * w * w * u;
    }
    return k;
  }

  PlanarNLinkParams p_;
};

/// A deliberately lopsided arm of n links (every length, mass, centre of mass and inertia
/// different, tilted gravity), so that a wrong index cannot hide behind equal parameters.
inline PlanarNLinkParams lopsided_nlink(int n) {
  static constexpr double l[] = {0.7, 0.45, 0.32, 0.55, 0.28, 0.4, 0.36};
  static constexpr double m[] = {1.3, 0.6, 0.35, 0.9, 0.25, 0.5, 0.42};
  static constexpr double lc[] = {0.25, 0.3, 0.12, 0.4, 0.2, 0.05, 0.17};
  static constexpr double I[] = {0.05, 0.02, 0.008, 0.03, 0.004, 0.011, 0.006};
  static_assert(std::size(l) == kMaxDof);
  if (n < 1 || n > kMaxDof) throw std::invalid_argument("lopsided_nlink: 1 to kMaxDof links");
  PlanarNLinkParams p;
  p.l.assign(l, l + n);
  p.m.assign(m, m + n);
  p.lc.assign(lc, lc + n);
  p.I.assign(I, I + n);
  p.gravity = {1.5, -9.81};
  return p;
}

}  // namespace fuzzyforce::testing
