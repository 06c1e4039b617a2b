#include "fuzzyforce/model/planar_2link.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fuzzyforce {

namespace {

void require(bool ok, const std::string& what, double got) {
  if (!ok) {
    throw std::invalid_argument("planar_2link: " + what + ", got " + std::to_string(got));
  }
}

}  // namespace

Planar2LinkParams planar_2link_params(const RobotSpec& spec) {
  auto two = [](const std::vector<double>& v, const char* key) {
    if (v.size() != 2) {
      throw std::invalid_argument(std::string("robot.") + key + ": expected 2 values, got " +
                                  std::to_string(v.size()));
    }
    return std::array<double, 2>{v[0], v[1]};
  };
  Planar2LinkParams p;
  p.l = two(spec.link_lengths, "link_lengths");
  p.m = two(spec.masses, "masses");
  p.lc = two(spec.com, "com");
  p.I = two(spec.inertias, "inertias");
  p.gravity = two(spec.gravity, "gravity");
  return p;
}

Planar2Link::Planar2Link(const Planar2LinkParams& p) : p_(p) {
  for (int i = 0; i < 2; ++i) {
    const std::string idx = std::to_string(i);
    require(std::isfinite(p.l[i]) && p.l[i] > 0.0, "link_lengths[" + idx + "]: expected > 0", p.l[i]);
    require(std::isfinite(p.m[i]) && p.m[i] > 0.0, "masses[" + idx + "]: expected > 0", p.m[i]);
    require(std::isfinite(p.lc[i]) && p.lc[i] >= 0.0 && p.lc[i] <= p.l[i],
            "com[" + idx + "]: expected in [0, link length]", p.lc[i]);
    require(std::isfinite(p.I[i]) && p.I[i] >= 0.0, "inertias[" + idx + "]: expected >= 0", p.I[i]);
    require(std::isfinite(p.gravity[i]), "gravity[" + idx + "]: expected finite", p.gravity[i]);
  }
}

double Planar2Link::min_reach() const noexcept { return std::abs(p_.l[0] - p_.l[1]); }

void Planar2Link::compute(const VectorQ& q, const VectorQ& dq, RobotData& d) const noexcept {
  const double l1 = p_.l[0], l2 = p_.l[1];
  const double m1 = p_.m[0], m2 = p_.m[1];
  const double lc1 = p_.lc[0], lc2 = p_.lc[1];
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  // angle addition instead of a third sincos (a quarter of the step's cost went to libm)
  const double s12 = s1 * c2 + c1 * s2, c12 = c1 * c2 - s1 * s2;
  const double dq1 = dq[0], dq2 = dq[1], dq12 = dq1 + dq2;

  // inertia (Spong, Hutchinson, Vidyasagar, Sect. 7.4, with I about each centre of mass)
  const double a = m1 * lc1 * lc1 + p_.I[0] + m2 * (l1 * l1 + lc2 * lc2) + p_.I[1];
  const double b = m2 * l1 * lc2;
  const double dd = m2 * lc2 * lc2 + p_.I[1];
  d.M.resize(2, 2);
  d.M(0, 0) = a + 2.0 * b * c2;
  d.M(0, 1) = d.M(1, 0) = dd + b * c2;
  d.M(1, 1) = dd;

  // C dq with C = [[-h dq2, -h (dq1 + dq2)], [h dq1, 0]], h = m2 l1 lc2 sin q2
  const double h = b * s2;
  d.c.resize(2);
  d.c[0] = -h * (2.0 * dq1 * dq2 + dq2 * dq2);
  d.c[1] = h * dq1 * dq1;

  // G = dV/dq with V = -sum m_i g . p_ci
  const double gx = p_.gravity[0], gy = p_.gravity[1];
  d.g.resize(2);
  d.g[1] = -m2 * lc2 * (-s12 * gx + c12 * gy);
  d.g[0] = -m1 * lc1 * (-s1 * gx + c1 * gy) - m2 * l1 * (-s1 * gx + c1 * gy) + d.g[1];

  // kinematics (eq. 2-3)
  d.x.resize(2);
  d.x[0] = l1 * c1 + l2 * c12;
  d.x[1] = l1 * s1 + l2 * s12;
  d.R << c12, -s12, 0.0, s12, c12, 0.0, 0.0, 0.0, 1.0;
  d.J.resize(2, 2);
  d.J(0, 0) = -l1 * s1 - l2 * s12;
  d.J(0, 1) = -l2 * s12;
  d.J(1, 0) = l1 * c1 + l2 * c12;
  d.J(1, 1) = l2 * c12;
  d.xdot.resize(2);
  d.xdot[0] = d.J(0, 0) * dq1 + d.J(0, 1) * dq2;
  d.xdot[1] = d.J(1, 0) * dq1 + d.J(1, 1) * dq2;
  d.Jdot_dq.resize(2);
  d.Jdot_dq[0] = -l1 * c1 * dq1 * dq1 - l2 * c12 * dq12 * dq12;
  d.Jdot_dq[1] = -l1 * s1 * dq1 * dq1 - l2 * s12 * dq12 * dq12;
}

void Planar2Link::coriolis_matrix(const VectorQ& q, const VectorQ& dq, MatrixQ& C) const noexcept {
  const double h = p_.m[1] * p_.l[0] * p_.lc[1] * std::sin(q[1]);
  C.resize(2, 2);
  C(0, 0) = -h * dq[1];
  C(0, 1) = -h * (dq[0] + dq[1]);
  C(1, 0) = h * dq[0];
  C(1, 1) = 0.0;
}

void Planar2Link::forward_kinematics(const VectorQ& q, VectorX& x) const noexcept {
  x.resize(2);
  x[0] = p_.l[0] * std::cos(q[0]) + p_.l[1] * std::cos(q[0] + q[1]);
  x[1] = p_.l[0] * std::sin(q[0]) + p_.l[1] * std::sin(q[0] + q[1]);
}

bool Planar2Link::inverse_kinematics(const VectorX& x, bool elbow_positive,
                                     VectorQ& q) const noexcept {
  const double l1 = p_.l[0], l2 = p_.l[1];
  const double r2 = x[0] * x[0] + x[1] * x[1];
  const double c2 = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!std::isfinite(c2) || c2 > 1.0 || c2 < -1.0) return false;
  const double q2 = (elbow_positive ? 1.0 : -1.0) * std::acos(c2);
  const double q1 = std::atan2(x[1], x[0]) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  q.resize(2);
  q[0] = q1;
  q[1] = q2;
  return true;
}

void Planar2Link::tool_frame(const VectorQ& q, Eigen::Vector3d& p, Eigen::Matrix3d& R) const noexcept {
  VectorX x;
  forward_kinematics(q, x);
  p << x[0], x[1], 0.0;
  const double c = std::cos(q[0] + q[1]), s = std::sin(q[0] + q[1]);
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
}

int Planar2Link::link_points(const VectorQ& q, LinkPoints& out) const noexcept {
  out[0].setZero();  // the base, then joint 1 at the base
  out[1].setZero();
  out[2] << p_.l[0] * std::cos(q[0]), p_.l[0] * std::sin(q[0]), 0.0;
  out[3] = out[2] + Eigen::Vector3d(p_.l[1] * std::cos(q[0] + q[1]), p_.l[1] * std::sin(q[0] + q[1]), 0.0);
  return 4;
}

double Planar2Link::kinetic_energy(const VectorQ& q, const VectorQ& dq) const noexcept {
  const double b = p_.m[1] * p_.l[0] * p_.lc[1];
  const double dd = p_.m[1] * p_.lc[1] * p_.lc[1] + p_.I[1];
  const double a = p_.m[0] * p_.lc[0] * p_.lc[0] + p_.I[0] + p_.m[1] * (p_.l[0] * p_.l[0]) + dd;
  const double c2 = std::cos(q[1]);
  const double M11 = a + 2.0 * b * c2, M12 = dd + b * c2, M22 = dd;
  return 0.5 * (M11 * dq[0] * dq[0] + 2.0 * M12 * dq[0] * dq[1] + M22 * dq[1] * dq[1]);
}

double Planar2Link::potential_energy(const VectorQ& q) const noexcept {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  const double gx = p_.gravity[0], gy = p_.gravity[1];
  const double x1 = p_.lc[0] * c1, y1 = p_.lc[0] * s1;
  const double x2 = p_.l[0] * c1 + p_.lc[1] * c12, y2 = p_.l[0] * s1 + p_.lc[1] * s12;
  return -(p_.m[0] * (gx * x1 + gy * y1) + p_.m[1] * (gx * x2 + gy * y2));
}

}  // namespace fuzzyforce
