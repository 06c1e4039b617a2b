#include "fuzzyforce/model/posture.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

namespace fuzzyforce {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
static_assert(sizeof kPrimes / sizeof kPrimes[0] >= kMaxDof, "one Halton base per joint");

// the radical inverse of i in base b (van der Corput): the digits of i mirrored after the point
double radical_inverse(int i, int b) {
  double f = 1.0, r = 0.0;
  for (; i > 0; i /= b) {
    f /= b;
    r += f * (i % b);
  }
  return r;
}

// the joints of `model` within 1e-6 of a position limit at q
std::vector<int> joints_at_limit(const RobotModel& model, const VectorQ& q) {
  std::vector<int> out;
  for (int i = 0; i < model.dof(); ++i) {
    const JointLimits l = model.joint_limits(i);
    if (std::abs(q[i] - l.lower) <= 1e-6 || std::abs(q[i] - l.upper) <= 1e-6) out.push_back(i);
  }
  return out;
}

// every start in turn, `solve(q)` from it; the first that reaches, else the smallest residual
// (position first, then angle, as |e_p| + |e_R| in m and rad)
template <class Solve, class Residual>
Posture search(const RobotModel& model, const VectorQ& rest, const Solve& solve,
               const Residual& residual) {
  Posture best;
  double best_cost = 0.0;
  for (int k = 0; k <= kPostureSeeds; ++k) {
    VectorQ q = posture_seed(model, rest, k);
    const bool ok = solve(q);
    double ep = 0.0, ea = 0.0;
    if (q.allFinite()) residual(q, ep, ea);
    const double cost = q.allFinite() ? ep + ea : std::numeric_limits<double>::infinity();
    if (ok || best.start < 0 || cost < best_cost) {
      best.reached = ok;
      best.q = q;
      best.start = k;
      best.position_error = ep;
      best.angle_error = ea;
      best_cost = cost;
    }
    if (ok) break;
  }
  best.at_limit = joints_at_limit(model, best.q);
  return best;
}

}  // namespace

VectorQ posture_seed(const RobotModel& model, const VectorQ& rest, int i) {
  if (i <= 0) return rest;
  const int n = model.dof();
  VectorQ q(n);
  for (int j = 0; j < n; ++j) {
    const JointLimits l = model.joint_limits(j);
    const double lo = std::isfinite(l.lower) ? l.lower : -kPi;
    const double hi = std::isfinite(l.upper) ? l.upper : kPi;
    q[j] = lo + (hi - lo) * radical_inverse(i, kPrimes[j]);
  }
  return q;
}

Posture find_posture(const RobotModel& model, const VectorX& x, bool elbow_positive,
                     const VectorQ& rest, bool toward_rest) {
  return search(
      model, rest,
      [&](VectorQ& q) {
        return toward_rest ? model.inverse_kinematics_rest(x, elbow_positive, rest, q)
                           : model.inverse_kinematics(x, elbow_positive, q);
      },
      [&](const VectorQ& q, double& ep, double& ea) {
        VectorX at;
        model.forward_kinematics(q, at);
        ep = at.size() == x.size() ? (x - at).norm() : std::numeric_limits<double>::infinity();
        ea = 0.0;
      });
}

Posture find_posture_pose(const RobotModel& model, const Eigen::Vector3d& p,
                          const Eigen::Matrix3d& R, const VectorQ& rest) {
  return search(
      model, rest, [&](VectorQ& q) { return model.inverse_kinematics_pose(p, R, rest, q); },
      [&](const VectorQ& q, double& ep, double& ea) {
        Eigen::Vector3d at;
        Eigen::Matrix3d Rq;
        model.tool_frame(q, at, Rq);
        ep = (p - at).norm();
        ea = Eigen::AngleAxisd(R * Rq.transpose()).angle();
      });
}

}  // namespace fuzzyforce
