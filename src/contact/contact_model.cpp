#include "fuzzyforce/contact/contact_model.hpp"

#include "builtin.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fuzzyforce {

namespace {

// rigid_unilateral: rebound speeds below this stick (ends a Zeno sequence of bounces), m/s
constexpr double kStickSpeed = 1e-6;
// algebraic-loop secant iterations
constexpr int kMaxLoopIterations = 30;

// kelvin_voigt and hunt_crossley: a force law, no constraint
class CompliantContact final : public ContactModel {
 public:
  explicit CompliantContact(const ContactSpec& spec) : ContactModel(spec.friction), spec_(spec) {}
  ContactModelType type() const noexcept override { return spec_.model; }
  bool is_constraint() const noexcept override { return false; }
  double normal_force(double delta, double ddelta) const noexcept override {
    return compliant_normal_force(spec_, delta, ddelta);
  }
  double stiffness(double delta, double f_nominal) const noexcept override {
    if (spec_.model == ContactModelType::kKelvinVoigt) return spec_.stiffness;
    const double p = spec_.exponent, k = spec_.stiffness;
    const double d0 = std::pow(std::max(f_nominal, 1e-3) / k, 1.0 / p);
    return p * k * std::pow(std::max(delta, d0), p - 1.0);
  }

 private:
  ContactSpec spec_;
};

// rigid_bilateral and rigid_unilateral: the constraint, its opening and its impact law
class RigidContact final : public ContactModel {
 public:
  explicit RigidContact(const ContactSpec& spec) : ContactModel(spec.friction), spec_(spec) {}
  ContactModelType type() const noexcept override { return spec_.model; }
  bool is_constraint() const noexcept override { return true; }
  double normal_force(double, double) const noexcept override { return 0.0; }
  double stiffness(double, double) const noexcept override { return 0.0; }
  Status solve(const ConstraintKinematics& k, NormalAcceleration accel, double guess,
               ConstraintSolution& out) const noexcept override;
  bool opens(double lambda) const noexcept override { return unilateral() && lambda < 0.0; }
  bool can_open() const noexcept override { return unilateral(); }
  ImpactOutcome impact(double vn, double inv_meff) const noexcept override;

 private:
  bool unilateral() const noexcept { return spec_.model == ContactModelType::kRigidUnilateral; }
  ContactSpec spec_;
};

Status RigidContact::solve(const ConstraintKinematics& k, NormalAcceleration accel, double guess,
                           ConstraintSolution& out) const noexcept {
  // r(lambda) = d_ddot + 2 w d_dot + w^2 d with d_ddot = -n^T x_ddot(lambda) + x_dot^T H x_dot
  const double w = spec_.baumgarte_frequency;
  const double bias = k.curv + 2.0 * w * k.d_dot + w * w * k.d;
  double n_xddot = 0.0;
  Status st = Status::kOk;
  auto residual = [&](double lambda) noexcept {
    st = accel(lambda, n_xddot);
    return -n_xddot + bias;
  };
  // secant from the guess (the last solution); exact after one step when r is affine in lambda
  double l0 = guess;
  double r0 = residual(l0);
  if (st != Status::kOk) return st;
  const double scale = 1.0 + std::abs(bias) + std::abs(n_xddot);
  if (std::abs(r0) <= 1e-14 * scale) {
    out = ConstraintSolution{l0, 0, std::abs(r0)};
    return Status::kOk;
  }
  double l1 = l0 + 1e-3 * (1.0 + std::abs(l0));
  double r1 = residual(l1);
  int it = 1;
  for (; it < kMaxLoopIterations; ++it) {
    if (st != Status::kOk) return st;
    if (std::abs(r1) <= 1e-14 * scale) break;
    const double den = r1 - r0;
    if (den == 0.0 || !std::isfinite(den)) break;
    const double l2 = l1 - r1 * (l1 - l0) / den;
    l0 = l1;
    r0 = r1;
    l1 = l2;
    r1 = residual(l1);
    if (std::abs(l1 - l0) <= 1e-14 * (1.0 + std::abs(l1))) break;
  }
  if (st != Status::kOk) return st;
  out = ConstraintSolution{l1, it, std::abs(r1)};
  if (!std::isfinite(l1) || std::abs(r1) > 1e-8 * scale) return Status::kNoConvergence;
  return Status::kOk;
}

ImpactOutcome RigidContact::impact(double vn, double inv_meff) const noexcept {
  // Newton impact along n: n^T J dq+ = -e n^T J dq-
  const double e = spec_.restitution;
  ImpactOutcome out;
  if (vn < 0.0) out.impulse = -(1.0 + e) * vn / inv_meff;
  out.sticks = e == 0.0 || std::abs(e * vn) < kStickSpeed;
  return out;
}

// "contact.KEY: expected a [finite ]number BOUNDS, found VALUE" unless ok (the loader's wording
// for the same key, so that a scenario built in code reads as one read from a file)
void require(bool ok, const char* key, double value, const char* bounds) {
  if (ok) return;
  throw std::invalid_argument(fmt::format("contact.{}: expected a {}number {}, found {}", key,
                                          std::isfinite(value) ? "" : "finite ", bounds, value));
}

void require_positive(const char* key, double value, const char* unit) {
  require(std::isfinite(value) && value > 0.0, key, value, unit);
}

void require_non_negative(const char* key, double value, const char* bounds) {
  require(std::isfinite(value) && value >= 0.0, key, value, bounds);
}

}  // namespace

// the built-in rows' builders (src/contact/builtin.hpp): each checks its own keys
namespace contact_detail {

std::unique_ptr<ContactModel> make_kelvin_voigt(const ContactSpec& s) {
  require_positive("stiffness", s.stiffness, "> 0 (N/m)");
  require_non_negative("damping", s.damping, ">= 0 (N s/m)");
  return std::make_unique<CompliantContact>(s);
}

std::unique_ptr<ContactModel> make_hunt_crossley(const ContactSpec& s) {
  require_positive("stiffness", s.stiffness, "> 0 (N/m^p)");
  require(std::isfinite(s.exponent) && s.exponent >= 1.0, "exponent", s.exponent, ">= 1");
  require_non_negative("damping", s.damping, ">= 0 (s/m)");
  return std::make_unique<CompliantContact>(s);
}

std::unique_ptr<ContactModel> make_rigid_bilateral(const ContactSpec& s) {
  require_positive("baumgarte_frequency", s.baumgarte_frequency, "> 0 (rad/s)");
  return std::make_unique<RigidContact>(s);
}

std::unique_ptr<ContactModel> make_rigid_unilateral(const ContactSpec& s) {
  require(s.restitution >= 0.0 && s.restitution <= 1.0, "restitution", s.restitution,
          "in [0, 1]");
  require_positive("baumgarte_frequency", s.baumgarte_frequency, "> 0 (rad/s)");
  return std::make_unique<RigidContact>(s);
}

void validate_friction(const FrictionSpec& f) {
  require_non_negative("friction.coefficient", f.coefficient, ">= 0");
  if (f.model != FrictionModel::kRegularized && f.model != FrictionModel::kStickSlip) {
    throw std::invalid_argument(
        fmt::format("contact.friction.model: expected one of regularized, stick_slip, found {}",
                    static_cast<int>(f.model)));
  }
  require_positive("friction.velocity_threshold", f.velocity_threshold, "> 0 (m/s)");
}

}  // namespace contact_detail

bool ContactModel::slide(double fn, const MatrixXT& T, const VectorX& xdot, FrictionData& fd,
                         VectorX& force, double& power) const noexcept {
  const Eigen::Index space = T.rows();
  fd.v_t.noalias() = T * (T.transpose() * xdot.head(space));
  const double speed = fd.v_t.norm();
  power = 0.0;
  if (friction_.model == FrictionModel::kStickSlip && speed < friction_.velocity_threshold) {
    fd.f_t.setZero(space);
    return true;
  }
  fd.f_t = (-friction_.coefficient * fn / std::max(speed, friction_.velocity_threshold)) * fd.v_t;
  force.head(space) += fd.f_t;
  power = fd.f_t.dot(fd.v_t);
  return false;
}

void ContactModel::stick_force(double fn, const MatrixXT& T, const MatrixTT& W,
                               const VectorX& xddot, double dt, FrictionData& fd, VectorX& force,
                               double& power) const noexcept {
  using TangentVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSpace - 1, 1>;
  const Eigen::Index space = T.rows();
  const TangentVector a_t = T.transpose() * (xddot.head(space) + fd.v_t / dt);
  const TangentVector f_t = -W.ldlt().solve(a_t);
  fd.f_t.noalias() = T * f_t;
  const double limit = friction_.coefficient * fn;
  if (!(fd.f_t.norm() <= limit)) fd.f_t *= limit / fd.f_t.norm();
  if (!fd.f_t.allFinite()) fd.f_t.setZero(space);
  force.head(space) += fd.f_t;
  power = fd.f_t.dot(fd.v_t);
}

Status ContactModel::solve(const ConstraintKinematics&, NormalAcceleration, double,
                           ConstraintSolution& out) const noexcept {
  out = ConstraintSolution{};
  return Status::kOk;
}

bool ContactModel::opens(double) const noexcept { return false; }

ImpactOutcome ContactModel::impact(double, double) const noexcept { return {}; }


}  // namespace fuzzyforce
