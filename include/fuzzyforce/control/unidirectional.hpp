#pragma once
/// \file unidirectional.hpp
/// `unidirectional`: our unidirectional force controller, designed from what the reproduction of
/// Huang, Ge and Lee found (docs/huang2003/report.md, docs/controllers.md).
///
/// Eq. 7 cancels the measured force and feeds it back through M_r / m_m. Along the normal of a
/// rigid surface that loop has the gain 1 - m_app / m_m, m_app = 1 / (n^T Lambda^-1 n) the arm's
/// apparent mass, and any latency of the force measurement makes it unstable once
/// m_app > 2 m_m; and for a short pulse f~ the force drops by m_m n^T M_r^-1 f~ whatever d_m and
/// k_m are. This law commands the normal force explicitly instead, so that the loop gain along the
/// normal is the force gain K_p whatever m_app is, and it does every other normal job (damping,
/// following the surface's curvature) per unit apparent mass through Lambda.
///
/// With n the outward unit normal (position rows), f_m = n^T f the measured normal force,
/// e = r_d - r, e_dot = v_d - r_dot, P = I - n n^T, v_n = n^T r_dot (> 0: off the surface):
///   push        u = clamp(f_dm + K_p (f_dm - f_m) + K_floor max(0, f_floor - f_m) + I,
///                         u_min, u_max)
///   integral    dI/dt = K_i (f_dm - f_m), |I| <= I_max; held while u or a joint torque is at a
///               limit, and below f_min (contact nearly lost) it may climb back to 0, no higher
///   the path    a = a_d + P (k_t e + d_t e_dot) (a pose's angular rows: the orientation
///               impedance), tau_rest = J^T [Lambda a + mu + p] + N^T tau_0 (a redundant arm)
///   the normal  the push -u n and the damping -beta(v_n) v_n Lambda n, beta = beta_out off the
///               surface and beta_in into it, capped at 1.5 / T (T the control period, from
///               advance)
///   torque      tau = tau_rest + s_u J^T (-u n) + s_d J^T Lambda (-beta v_n n), s_u then s_d
///               the largest in [0, 1] that keep every joint inside its torque limit (1 without
///               limits)
/// On a rigid surface (v_n = 0) the normal force is f_n = u - n^T f~ + m_app (kappa - n^T a),
/// kappa the surface's normal acceleration: the arm pushes with u and nothing in the force loop
/// is multiplied by m_app, so the loop stays stable when m_app is large. On a compliant surface
/// the one-sided damping beta_out m_app resists being pulled off (a short pulse's impulse goes
/// into the damper, not into the penetration), while beta_in lets the tool press in freely.
///
/// Internal state: the integral I (N) and the control period T. update() is a function of
/// (state, input); advance(dt) moves I with the force error of the last update (controller.hpp).

#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/spec.hpp"

namespace fuzzyforce {

class UnidirectionalController final : public TaskSpaceController {
 public:
  /// \param[in] nominal the controller's model of the arm
  /// \param[in] targets f_dm, f_max, f_min (N)
  /// \param[in] params the law's parameters (UnidirectionalSpec, units there)
  /// \throws std::invalid_argument for a parameter out of range (named by its scenario key)
  UnidirectionalController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                           const UnidirectionalSpec& params);

  void activate() noexcept override;
  void advance(double dt) noexcept override;
  void save(ControllerState& s) const noexcept override;
  void load(const ControllerState& s) noexcept override;
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "unidirectional"; }
  /// The push u and the integral I of each update (N) and the scales of the push and of the
  /// normal damping under torque limits (1: unscaled), as four CSV columns.
  std::vector<std::string> strength_names() const override {
    return {"push", "integral", "push_scale", "damping_scale"};
  }
  /// The joints' torque limits (N m, dof values, each > 0; empty: none), which the law keeps
  /// inside by scaling its normal effort. Configure-time; throws std::invalid_argument.
  void set_torque_limits(const std::vector<double>& limits);
  /// d_max = beta, k_max = k_t: the law's rates per unit mass (its `inertia` is 1 kg).
  GainRange gain_range() const noexcept override;

  const UnidirectionalSpec& params() const noexcept { return p_; }
  /// The integral I, N.
  double integral() const noexcept { return integral_; }

 private:
  // the largest s in [0, 1] that keeps tau + s add inside the torque limits
  double fit(const VectorQ& tau, const VectorQ& add) const noexcept;

  UnidirectionalSpec p_;
  double integral_ = 0.0;   // I, N
  double last_error_ = 0.0; // f_dm - f_m of the last update, N
  int last_clamp_ = 0;      // -1: u at u_min, +1: at u_max, 0: free (last update)
  bool last_below_min_ = false;  // f_m < f_min at the last update
  VectorQ limits_;          // torque limits, N m (empty: none)
  VectorQ tau_u_;           // the push's torque J^T (-u n)
  VectorQ tau_d_;           // the normal damping's torque
  double period_ = 0.0;     // the last advance's dt: the control period, s (0: not known yet)
};

}  // namespace fuzzyforce
