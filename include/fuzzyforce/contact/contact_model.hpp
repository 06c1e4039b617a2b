#pragma once
/// \file contact_model.hpp
/// The environment: how the contact force on the end effector arises. One interface for all
/// four models (docs/contact.md); the simulator asks it for the force and never looks at the
/// model's type.
///
/// Compliant unilateral laws give the normal force magnitude from the penetration delta (signed
/// distance of the end effector into the solid, m) and its rate ddelta (m/s); f = f_m n with n
/// the outward normal, and f_m >= 0 always (a contact never pulls):
///  - kelvin_voigt:  f_m = max(0, k_e delta + c_e ddelta)              while delta > 0, else 0
///  - hunt_crossley: f_m = max(0, k_e delta^p (1 + c_hc ddelta))       while delta > 0, else 0
///    (Hunt & Crossley 1975: the damping term scales with the penetration, so the force is
///    continuous at first contact; c_hc in s/m relates to the restitution e at impact velocity
///    v_in by c_hc ~ 3 (1 - e) / (2 v_in) (Marhefka & Orin 1999).)
///
/// The rigid models are a constraint d(x) = 0 kept at acceleration level with Baumgarte
/// stabilisation, d_ddot + 2 w d_dot + w^2 d = 0, whose multiplier lambda is the signed normal
/// force. rigid_bilateral keeps it whatever the sign of lambda; rigid_unilateral opens it when
/// lambda turns negative (opens(), the one place of that rule) and, at a re-contact, applies a
/// Newton impact law with restitution e (impact()).
///
/// Every model also carries the tangential law, Coulomb friction (contact.friction, off by
/// default): tangential_force() against the tool's tangential velocity while it pushes, and,
/// for stick_slip inside its stick band, stick_force() once the caller knows the accelerations
/// without it (docs/contact.md, "In 3-D").

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "fuzzyforce/contact/spec.hpp"
#include "fuzzyforce/core/function_ref.hpp"
#include "fuzzyforce/core/types.hpp"

namespace fuzzyforce {

/// Normal force magnitude of a compliant model, N. For a rigid model it returns 0.
inline double compliant_normal_force(const ContactSpec& c, double delta, double ddelta) noexcept {
  if (!(delta > 0.0)) return 0.0;
  switch (c.model) {
    case ContactModelType::kKelvinVoigt: {
      const double f = c.stiffness * delta + c.damping * ddelta;
      return f > 0.0 ? f : 0.0;
    }
    case ContactModelType::kHuntCrossley: {
      const double f = c.stiffness * std::pow(delta, c.exponent) * (1.0 + c.damping * ddelta);
      return f > 0.0 ? f : 0.0;
    }
    case ContactModelType::kRigidBilateral:
    case ContactModelType::kRigidUnilateral:
    case ContactModelType::kRegistered:
      return 0.0;
  }
  return 0.0;
}

/// The constraint's kinematics at one instant: d, d_dot = -n^T x_dot and the velocity-product
/// term x_dot^T H x_dot of d_ddot = -n^T x_ddot + x_dot^T H x_dot (H: Hessian of d).
struct ConstraintKinematics {
  double d = 0.0;       ///< m
  double d_dot = 0.0;   ///< m/s
  double curv = 0.0;    ///< m/s^2
};

/// The multiplier found by a constraint solve.
struct ConstraintSolution {
  double lambda = 0.0;    ///< signed normal force, N
  int iterations = 0;     ///< secant iterations (0: the first guess was already the root)
  double residual = 0.0;  ///< |acceleration residual| at lambda, m/s^2
};

/// What an impact does: dq+ = dq- + impulse * M^-1 J^T n, and whether the contact then holds.
struct ImpactOutcome {
  double impulse = 0.0;  ///< N s, along n
  bool sticks = false;   ///< the rebound is too slow to fly (or e = 0): the constraint closes
};

/// Normal acceleration n^T x_ddot of the end effector under a trial normal force lambda: the
/// simulator's controller and dynamics, called back by the constraint solve. Writes it to
/// `n_xddot` and returns the status of the evaluation.
using NormalAcceleration = FunctionRef<Status(double lambda, double& n_xddot)>;

/// A square matrix over the tangent plane: 1 x 1 on a curve, 2 x 2 on a 3-D surface.
using MatrixTT = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                               kMaxSpace - 1, kMaxSpace - 1>;

/// The friction law's workspace (the model / data split): what tangential_force found, for
/// stick_force and for the caller, over the position rows of the task. make_friction_data sizes
/// it before a step.
struct FrictionData {
  VectorX v_t;  ///< tangential velocity T T^T x_dot, m/s
  VectorX f_t;  ///< tangential force on the tool, N
};

/// A FrictionData for a surface in `space` dimensions (2 or 3).
inline FrictionData make_friction_data(int space) {
  return {VectorX::Zero(space), VectorX::Zero(space)};
}

/// An environment model. Immutable after construction; every call is noexcept and allocates
/// nothing.
class ContactModel {
 public:
  explicit ContactModel(const FrictionSpec& friction) : friction_(friction) {}
  virtual ~ContactModel() = default;
  virtual ContactModelType type() const noexcept = 0;
  /// True for the constraint models: their force comes from solve() while the contact holds.
  virtual bool is_constraint() const noexcept = 0;
  /// Compliant models: f_m >= 0 from delta (m) and ddelta (m/s). Constraint models: 0 (the
  /// force of a closed constraint comes from solve(), of an open one it is 0).
  virtual double normal_force(double delta, double ddelta) const noexcept = 0;
  /// The contact's stiffness df_m/ddelta at penetration delta, N/m (the dt check): k_e for
  /// kelvin_voigt; p k_e delta^(p-1) for hunt_crossley, at the larger of delta and the
  /// penetration that carries `f_nominal` (N); 0 for the constraints.
  virtual double stiffness(double delta, double f_nominal) const noexcept = 0;
  /// Constraint models: the lambda with d_ddot + 2 w d_dot + w^2 d = 0, starting from `guess`.
  /// Returns kNoConvergence when no root is found, or the status of `accel`.
  virtual Status solve(const ConstraintKinematics& k, NormalAcceleration accel, double guess,
                       ConstraintSolution& out) const noexcept;
  /// True when a closed constraint with multiplier lambda opens (unilateral and lambda < 0).
  virtual bool opens(double lambda) const noexcept;
  /// True when free flight can end in a re-contact located inside a step.
  virtual bool can_open() const noexcept { return false; }
  /// The impact at a re-contact with normal velocity vn = n^T x_dot (< 0 approaching) and
  /// inverse apparent mass inv_meff = n^T J M^-1 J^T n.
  virtual ImpactOutcome impact(double vn, double inv_meff) const noexcept;

  /// True when the model has a tangential law (contact.friction.coefficient > 0).
  bool has_friction() const noexcept { return friction_.coefficient > 0.0; }
  /// Coulomb friction at normal force fn (N) against the tangential velocity
  /// v_t = T T^T x_dot (T the tangent basis, space x space-1; x_dot the tool's velocity, whose
  /// first `space` rows are the position's), which it keeps in fd.v_t. Only while the tool
  /// pushes (fn > 0; otherwise it changes nothing and returns false). Sliding (regularized, or
  /// stick_slip at |v_t| >= v_s): f_t = -mu fn v_t / max(|v_t|, v_s) is added to the position
  /// rows of `force` (the contact force on the robot), and `power` = f_t^T v_t (W, <= 0);
  /// returns false. stick_slip below v_s: `power` = 0, `force` unchanged, and returns true:
  /// stick_force then gives the force from the accelerations without it.
  bool tangential_force(double fn, const MatrixXT& T, const VectorX& xdot, FrictionData& fd,
                        VectorX& force, double& power) const noexcept {
    if (!(fn > 0.0)) return false;
    return slide(fn, T, xdot, fd, force, power);
  }
  /// Karnopp's stick band, after tangential_force returned true: the tangential force that
  /// brings the sliding velocity to zero within `dt` (s), a_t = -v_t / dt,
  /// f_t = -W^-1 T^T (x_ddot + v_t / dt), limited to mu fn (else sliding at mu fn), with
  /// W = T^T J M^-1 J^T T the arm's tangential inverse apparent mass (1/kg) and x_ddot (m/s^2)
  /// the tool's acceleration without the friction. Adds f_t to `force` and sets `power`, as
  /// tangential_force.
  void stick_force(double fn, const MatrixXT& T, const MatrixTT& W, const VectorX& xddot,
                   double dt, FrictionData& fd, VectorX& force, double& power) const noexcept;

 private:
  bool slide(double fn, const MatrixXT& T, const VectorX& xdot, FrictionData& fd, VectorX& force,
             double& power) const noexcept;
  FrictionSpec friction_;
};

/// The contact model of a spec, built by its registry row (contact/registry.hpp). Throws
/// std::invalid_argument naming the key ("contact.stiffness: expected a number > 0 (N/m), found
/// -5") for a parameter of the model out of its range: the row's own keys (the built-in rows:
/// stiffness, damping, exponent, restitution, baumgarte_frequency), then the friction's
/// coefficient and velocity_threshold (the ranges of docs/contact.md); and for a kind no row has.
std::unique_ptr<ContactModel> make_contact_model(const ContactSpec& spec);

}  // namespace fuzzyforce
