#include "fuzzyforce/model/serial_chain.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fuzzyforce/core/error.hpp"

namespace fuzzyforce {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// a spatial motion or force vector at the base origin: [angular; linear] (left uninitialised,
// as Eigen's vectors are: the forward pass writes every entry it reads)
struct Spatial {
  Vec3 w;  // angular velocity (motion) or moment about the origin (force)
  Vec3 v;  // linear velocity of the point at the origin (motion) or force
  static Spatial zero() { return {Vec3::Zero(), Vec3::Zero()}; }
  Spatial operator+(const Spatial& o) const { return {w + o.w, v + o.v}; }
  Spatial operator*(double s) const { return {w * s, v * s}; }
  Spatial& operator+=(const Spatial& o) {
    w += o.w;
    v += o.v;
    return *this;
  }
};

// the pairing of a motion and a force (power), m . f
inline double dot(const Spatial& m, const Spatial& f) { return m.w.dot(f.w) + m.v.dot(f.v); }

// motion cross product m1 x m2 (Featherstone eq. 2.31)
inline Spatial cross_motion(const Spatial& a, const Spatial& b) {
  return {a.w.cross(b.w), a.w.cross(b.v) + a.v.cross(b.w)};
}

// force cross product m x* f (eq. 2.32)
inline Spatial cross_force(const Spatial& m, const Spatial& f) {
  return {m.w.cross(f.w) + m.v.cross(f.v), m.w.cross(f.v)};
}

// a spatial inertia at the base origin: mass, first moment h = m c, rotational inertia I_O
struct Inertia {
  double m;
  Vec3 h;
  Mat3 I;
  static Inertia zero() { return {0.0, Vec3::Zero(), Mat3::Zero()}; }
  // I [w; v] = [I_O w + h x v; m v - h x w]
  Spatial operator*(const Spatial& s) const { return {I * s.w + h.cross(s.v), m * s.v - h.cross(s.w)}; }
  Inertia& operator+=(const Inertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }
};

Mat3 skew_square(const Vec3& c) { return c.squaredNorm() * Mat3::Identity() - c * c.transpose(); }

// a body inertia (in its frame at pose X in the base) as a spatial inertia at the base origin
Inertia at_origin(const BodyInertia& b, const Transform& X) {
  const Vec3 c = X.R * b.com + X.t;
  return {b.mass, b.mass * c, X.R * b.I_com * X.R.transpose() + b.mass * skew_square(c)};
}

// a rotation whose third column is the unit vector a (exactly the identity for a = +z)
Mat3 z_to(const Vec3& a) {
  if (a == Vec3::UnitZ()) return Mat3::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), a).toRotationMatrix();
}

// `SUBJECT: MESSAGE` (the subject a key of the robot section)
void require(bool ok, const std::string& subject, const std::string& message) {
  if (!ok) throw SpecError(subject, message);
}

}  // namespace

// everything the forward pass finds for each body, in base coordinates
struct SerialChain::Pass {
  int n = 0;
  Transform X;                     // the last link's turned frame in the base
  std::array<Spatial, kMaxDof> S;  // motion subspace
  std::array<Spatial, kMaxDof> v;  // body velocity
  std::array<Spatial, kMaxDof> a;  // velocity-product acceleration (qdd = 0, no gravity)
  std::array<Inertia, kMaxDof> I;  // body inertia
};

BodyInertia BodyInertia::transformed(const Transform& X) const {
  return {mass, X.R * com + X.t, X.R * I_com * X.R.transpose()};
}

BodyInertia BodyInertia::operator+(const BodyInertia& o) const {
  const double m = mass + o.mass;
  if (!(m > 0.0)) return {0.0, Vec3::Zero(), I_com + o.I_com};
  const Vec3 c = (mass * com + o.mass * o.com) / m;
  // parallel axis: each inertia moved from its centre to the common one
  const Mat3 I = I_com + mass * skew_square(com - c) + o.I_com + o.mass * skew_square(o.com - c);
  return {m, c, I};
}

SerialChain::SerialChain(ChainDescription d, const RobotKeys& keys) : d_(std::move(d)) {
  const int n = static_cast<int>(d_.joints.size());
  require(n >= 1 && n <= kMaxDof, keys.robot,
          "expected a chain of 1 to " + std::to_string(kMaxDof) + " moving joints, found " +
              std::to_string(n));
  require(d_.gravity.allFinite(), "robot.gravity", "expected finite numbers");
  for (auto& j : d_.joints) {
    const double len = j.axis.norm();
    require(std::isfinite(len) && len > 1e-12,
            keys.robot, "joint " + j.name + ": expected a nonzero axis, found a zero one");
    j.axis /= len;
    const BodyInertia& b = j.body;
    require(std::isfinite(b.mass) && b.mass >= 0.0,
            keys.robot, "joint " + j.name + ": expected a body mass >= 0, found " + std::to_string(b.mass));
    require(b.I_com.allFinite() && (b.I_com - b.I_com.transpose()).norm() <= 1e-12 * (1.0 + b.I_com.norm()),
            keys.robot, "joint " + j.name + ": expected a symmetric inertia tensor");
    const Eigen::SelfAdjointEigenSolver<Mat3> es(b.I_com);
    require(es.eigenvalues().minCoeff() >= -1e-12 * (1.0 + b.I_com.norm()),
            keys.robot, "joint " + j.name + ": expected a positive semidefinite inertia tensor");
  }
  // turn joint frame i about its origin by Q_i (Q_i e_z = axis_i): the turned frame is the
  // old one times Q_i, so the tree transform becomes Q_{i-1}^T X_tree Q_i and what is given in
  // the body frame (its inertia, the tool) is turned by Q_i^T
  Mat3 Q_prev = Mat3::Identity();
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = d_.joints[static_cast<std::size_t>(i)];
    const Mat3 Q = z_to(j.axis);
    Link& l = links_[static_cast<std::size_t>(i)];
    l.X_tree = {Q_prev.transpose() * j.X_tree.R * Q, Q_prev.transpose() * j.X_tree.t};
    l.prismatic = j.prismatic;
    l.body = j.body.transformed({Q.transpose(), Vec3::Zero()});
    Q_prev = Q;
  }
  tool_ = {Q_prev.transpose() * d_.tool.R, Q_prev.transpose() * d_.tool.t};
}

// forward pass (Featherstone Table 5.1, first loop) in base coordinates
namespace {

// X = Xj Tz(v) for a prismatic joint, X = Xj Rz(v) for a revolute one (two columns of the frame
// mixed by cos v and sin v)
inline void move_joint(bool prismatic, const Transform& Xj, double v, Transform& X) noexcept {
  if (prismatic) {
    X.R = Xj.R;
    X.t = Xj.t + v * Xj.R.col(2);
    return;
  }
  const double c = std::cos(v), s = std::sin(v);
  X.R.col(0) = c * Xj.R.col(0) + s * Xj.R.col(1);
  X.R.col(1) = c * Xj.R.col(1) - s * Xj.R.col(0);
  X.R.col(2) = Xj.R.col(2);
  X.t = Xj.t;
}

}  // namespace

void SerialChain::forward(const VectorQ& q, const VectorQ* dq, Pass& p) const noexcept {
  p.n = dof();
  Transform X;  // the previous link's frame: the base
  Spatial v = Spatial::zero(), a = Spatial::zero();
  for (int i = 0; i < p.n; ++i) {
    const Link& l = links_[static_cast<std::size_t>(i)];
    const Transform Xj = X * l.X_tree;  // the joint frame at q_i = 0, z along the axis
    const Vec3 z = Xj.R.col(2);
    move_joint(l.prismatic, Xj, q[i], X);
    // prismatic: X = Xj Tz(q_i), S_i = [0; z]; revolute: X = Xj Rz(q_i), S_i = [z; p x z] for
    // the axis z through the joint origin p
    p.S[i] = l.prismatic ? Spatial{Vec3::Zero(), z} : Spatial{z, Xj.t.cross(z)};
    p.I[i] = at_origin(l.body, X);
    if (dq != nullptr) {
      v += p.S[i] * (*dq)[i];
      // d/dt S_i = v_i x S_i (the axis moves with the body)
      a += cross_motion(v, p.S[i]) * (*dq)[i];
      p.v[i] = v;
      p.a[i] = a;
    }
  }
  p.X = X;
}

void SerialChain::compute(const VectorQ& q, const VectorQ& dq, RobotData& data) const noexcept {
  Pass p;
  forward(q, &dq, p);
  const int n = p.n;

  // one backward pass from the tip: the RNEA forces (Table 5.1, second loop) with qdd = 0 and
  // no gravity, f_i = I_i a_i + v_i x* I_i v_i summed over the subtree, give C dq; the
  // composite inertia Ic_i of the subtree gives M (CRBA, Table 6.2: M_ij = S_j^T Ic_i S_i,
  // j <= i) and the subtree's weight (force m g at its centre of mass, moment h x g about the
  // origin), which the holding torque balances: G_i = -S_i^T [h x g; m g]
  data.c.resize(n);
  data.g.resize(n);
  data.M.resize(n, n);
  const Vec3& g = d_.gravity;
  Spatial f = Spatial::zero();
  Inertia Ic = Inertia::zero();
  for (int i = n - 1; i >= 0; --i) {
    const Spatial& S = p.S[i];
    f += p.I[i] * p.a[i] + cross_force(p.v[i], p.I[i] * p.v[i]);
    Ic += p.I[i];
    data.c[i] = dot(S, f);
    data.g[i] = -dot(S, {Ic.h.cross(g), Ic.m * g});
    const Spatial F = Ic * S;
    for (int j = 0; j <= i; ++j) data.M(i, j) = data.M(j, i) = dot(p.S[j], F);
  }
  // the joints' own damping and (regularized) Coulomb friction oppose their motion
  if (d_.joint_dynamics) {
    for (int i = 0; i < n; ++i) {
      const ChainJoint& j = d_.joints[static_cast<std::size_t>(i)];
      data.c[i] += j.damping * dq[i] + j.friction * std::tanh(dq[i] / kJointFrictionSpeed);
    }
  }

  // the tool point: Jacobian columns [S.v + S.w x p; S.w], dJ/dt dq from the tool body's
  // classical acceleration with qdd = 0: a_p = a_O + dw x p + w x v_p
  const Vec3 pt = p.X.R * tool_.t + p.X.t;
  const int m = task_rows(d_.task);
  data.J.resize(m, n);
  for (int j = 0; j < n; ++j) {
    const Vec3 lin = p.S[j].v + p.S[j].w.cross(pt);
    for (int r = 0; r < m && r < 3; ++r) data.J(r, j) = lin[r];
    if (m == 6) data.J.block<3, 1>(3, j) = p.S[j].w;
  }
  const Spatial& vt = p.v[n - 1];
  const Spatial& at = p.a[n - 1];
  const Vec3 v_p = vt.v + vt.w.cross(pt);
  const Vec3 a_p = at.v + at.w.cross(pt) + vt.w.cross(v_p);
  data.x.resize(m == 2 ? 2 : 3);
  data.x = pt.head(data.x.size());
  data.R.noalias() = p.X.R * tool_.R;
  data.xdot.resize(m);
  data.Jdot_dq.resize(m);
  data.xdot.head(m == 2 ? 2 : 3) = v_p.head(m == 2 ? 2 : 3);
  data.Jdot_dq.head(m == 2 ? 2 : 3) = a_p.head(m == 2 ? 2 : 3);
  if (m == 6) {
    data.xdot.tail<3>() = vt.w;
    data.Jdot_dq.tail<3>() = at.w;
  }
}

void SerialChain::coriolis_matrix(const VectorQ& q, const VectorQ& dq, MatrixQ& C) const noexcept {
  // C = sum_i J_i^T (I_i Jdot_i + (v_i x* I_i) J_i), whose dM/dt - 2C is skew (Property 2):
  // dM/dt - 2C = sum_i (A_i - A_i^T) - J_i^T (v_i x* I_i + I_i v_i x) J_i with A_i = Jdot_i^T I_i J_i,
  // and v x* I + I v x is skew
  Pass p;
  forward(q, &dq, p);
  const int n = p.n;
  C.setZero(n, n);
  for (int k = 0; k < n; ++k) {
    const Spatial Sdot_k = cross_motion(p.v[k], p.S[k]);
    for (int i = k; i < n; ++i) {
      // the force of body i per unit dq_k
      const Spatial f = p.I[i] * Sdot_k + cross_force(p.v[i], p.I[i] * p.S[k]);
      for (int j = 0; j <= i; ++j) C(j, k) += dot(p.S[j], f);
    }
  }
}

void SerialChain::forward_kinematics(const VectorQ& q, VectorX& x) const noexcept {
  Pass p;
  forward(q, nullptr, p);
  const Vec3 pt = p.X.R * tool_.t + p.X.t;
  x = pt.head(d_.task == TaskKind::kPlanar ? 2 : 3);
}

Transform SerialChain::tool_pose(const VectorQ& q) const noexcept {
  Pass p;
  forward(q, nullptr, p);
  return p.X * tool_;
}

int SerialChain::link_points(const VectorQ& q, LinkPoints& out) const noexcept {
  const int n = dof();
  Transform X;
  out[0].setZero();
  for (int i = 0; i < n; ++i) {
    const Link& l = links_[static_cast<std::size_t>(i)];
    const Transform Xj = X * l.X_tree;
    out[static_cast<std::size_t>(i + 1)] = Xj.t;
    move_joint(l.prismatic, Xj, q[i], X);
  }
  out[static_cast<std::size_t>(n + 1)] = X.R * tool_.t + X.t;
  return n + 2;
}

double SerialChain::link_radius(int k) const noexcept {
  const auto& r = d_.link_radii;
  return k >= 0 && static_cast<std::size_t>(k) < r.size() ? r[static_cast<std::size_t>(k)]
                                                          : std::numeric_limits<double>::quiet_NaN();
}

void SerialChain::tool_frame(const VectorQ& q, Eigen::Vector3d& pos, Eigen::Matrix3d& R) const noexcept {
  const Transform X = tool_pose(q);
  pos = X.t;
  R = X.R;
}

namespace {

// Levenberg-Marquardt on a task error e(q) (rows of the Jacobian that go with it): a damped
// least-squares step, accepted when it lowers |e| (then less damping), refused otherwise (more
// damping); steps at most kMaxStep long and clamped to the joint limits. The minimum-norm step
// keeps the redundant directions near the start. `error(q, d, e)` fills e and leaves the
// matching Jacobian rows in d.J (topRows(e.size())).
template <class Error>
bool levenberg_marquardt(const SerialChain& chain, int rows, const Error& error, VectorQ& q) noexcept {
  const int n = chain.dof();
  constexpr int kIterations = 500;
  constexpr double kTol = 1e-12, kMaxStep = 0.5;
  const auto clamp = [&](VectorQ& v) {
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = chain.description().joints[static_cast<std::size_t>(i)].limits;
      v[i] = std::min(std::max(v[i], l.lower), l.upper);
    }
  };
  clamp(q);
  RobotData d;
  VectorX e(rows);
  error(q, d, e);
  double lambda2 = 1e-4;
  for (int it = 0; it < kIterations && e.norm() > kTol; ++it) {
    const MatrixXQ J = d.J.topRows(rows);
    MatrixX A = J * J.transpose();
    A.diagonal().array() += lambda2;
    VectorQ step = J.transpose() * A.llt().solve(e);
    const double len = step.norm();
    if (len > kMaxStep) step *= kMaxStep / len;
    VectorQ trial = q + step;
    clamp(trial);
    RobotData dt;
    VectorX et(rows);
    error(trial, dt, et);
    if (et.norm() < e.norm()) {
      q = trial;
      d = dt;
      e = et;
      lambda2 = std::max(lambda2 * 0.1, 1e-12);
    } else {
      lambda2 *= 10.0;
      if (lambda2 > 1e6) break;  // no direction lowers the error: a local minimum or out of reach
    }
  }
  return q.allFinite() && e.norm() <= 1e-9;
}

// gradient projection toward `rest` on the self-motion manifold of a solved task: steps along
// the null space of the task rows, N (rest - q), each put back on the task by `solve` and
// accepted when it brings q nearer to rest
template <class Solve>
void pull_toward_rest(const SerialChain& chain, int rows, const VectorQ& rest, const Solve& solve,
                      VectorQ& q) noexcept {
  const int n = chain.dof();
  constexpr int kIterations = 1000;
  constexpr double kMaxStep = 0.2, kMinScale = 1e-9;
  const VectorQ zero = VectorQ::Zero(n);
  double dist = (q - rest).squaredNorm();
  double scale = 1.0;
  RobotData d;
  for (int it = 0; it < kIterations && scale > kMinScale; ++it) {
    chain.compute(q, zero, d);
    const MatrixXQ J = d.J.topRows(rows);
    MatrixX A = J * J.transpose();
    A.diagonal().array() += 1e-12;
    // z = (I - J^T (J J^T)^-1 J) (rest - q)
    const VectorQ pull = rest - q;
    VectorQ z = pull - J.transpose() * A.llt().solve(J * pull);
    z *= scale;
    const double len = z.norm();
    if (len < 1e-12) break;
    if (len > kMaxStep) z *= kMaxStep / len;
    VectorQ trial = q + z;
    if (!solve(trial)) {
      scale *= 0.5;
      continue;
    }
    const double dt = (trial - rest).squaredNorm();
    if (dt < dist - 1e-15) {
      q = trial;
      dist = dt;
      scale = std::min(1.0, 2.0 * scale);
    } else {
      scale *= 0.5;
    }
  }
}

}  // namespace

bool SerialChain::inverse_kinematics(const VectorX& x, bool, VectorQ& q) const noexcept {
  const int rows = d_.task == TaskKind::kPlanar ? 2 : 3;
  if (x.size() != rows || q.size() != dof() || !x.allFinite() || !q.allFinite()) return false;
  const VectorQ zero = VectorQ::Zero(dof());
  const auto error = [&](const VectorQ& qs, RobotData& d, VectorX& e) {
    compute(qs, zero, d);
    e = x - d.x.head(rows);
  };
  return levenberg_marquardt(*this, rows, error, q);
}

bool SerialChain::inverse_kinematics_rest(const VectorX& x, bool elbow_positive,
                                          const VectorQ& rest, VectorQ& q) const noexcept {
  if (!inverse_kinematics(x, elbow_positive, q)) return false;
  const int rows = d_.task == TaskKind::kPlanar ? 2 : 3;
  if (dof() <= rows || rest.size() != dof() || !rest.allFinite()) return true;
  pull_toward_rest(*this, rows, rest,
                   [&](VectorQ& qs) { return inverse_kinematics(x, elbow_positive, qs); }, q);
  return true;
}

bool SerialChain::inverse_kinematics_pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                                          const VectorQ& rest, VectorQ& q) const noexcept {
  if (d_.task != TaskKind::kPose || q.size() != dof() || !p.allFinite() || !R.allFinite() ||
      !q.allFinite()) {
    return false;
  }
  const VectorQ zero = VectorQ::Zero(dof());
  // e = [p - x; log(R R_tool^T)], the Jacobian's rows [linear; angular] in the base frame
  const auto error = [&](const VectorQ& qs, RobotData& d, VectorX& e) {
    compute(qs, zero, d);
    const Transform X = tool_pose(qs);
    e.head<3>() = p - X.t;
    const Eigen::AngleAxisd err(R * X.R.transpose());
    e.tail<3>() = err.angle() * err.axis();
  };
  const auto solve = [&](VectorQ& qs) { return levenberg_marquardt(*this, 6, error, qs); };
  if (!solve(q)) return false;
  if (dof() > 6 && rest.size() == dof() && rest.allFinite()) pull_toward_rest(*this, 6, rest, solve, q);
  return true;
}

double SerialChain::kinetic_energy(const VectorQ& q, const VectorQ& dq) const noexcept {
  Pass p;
  forward(q, &dq, p);
  double T = 0.0;
  for (int i = 0; i < p.n; ++i) {
    T += 0.5 * dot(p.v[i], p.I[i] * p.v[i]);
  }
  return T;
}

double SerialChain::potential_energy(const VectorQ& q) const noexcept {
  Pass p;
  forward(q, nullptr, p);
  // V = -sum m_i g . c_i = -g . sum h_i
  double V = 0.0;
  for (int i = 0; i < p.n; ++i) V -= d_.gravity.dot(p.I[i].h);
  return V;
}

}  // namespace fuzzyforce
