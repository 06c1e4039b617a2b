#pragma once
/// \file classic.hpp
/// The field's classic force controllers, in the task space of TaskSpaceController so they run
/// on every arm (planar, URDF position and pose tasks, redundant arms). Each law computes, on
/// the position rows, a task acceleration w (through the operational-space inertia Lambda) and
/// a force f_sub, and the base class applies
///   tau = J^T [Lambda w + mu + p - f_sub] (+ N^T tau_0 on a redundant arm),
/// a pose's angular rows following the orientation impedance. Laws and references:
/// docs/controllers.md.
///
/// Notation: n the outward unit normal (in.normal, position rows), T = I - n n^T the tangent
/// projector, f the measured contact force on the robot (less the nominal payload), f_n = n^T f,
/// e_f = f_dm - f_n, e = r_d - r, e_dot = v_d - r_dot, v_n = n^T r_dot.
///
/// Internal state (integrals, the adapted reference, the admittance's reference) follows the
/// contract of Controller: update() reads it and records the signals its derivative needs;
/// advance(dt) integrates with those signals; save()/load() copy it (and those signals, so a
/// restored snapshot advances exactly as the original did) into a ControllerState.

#include <memory>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/spec.hpp"

namespace fuzzyforce {

/// Shared parts of the classic laws: scratch vectors sized at configure and the force signals.
class ClassicController : public TaskSpaceController {
 protected:
  /// m_m is eq. 7's target inertia for impedance_force_tracking; the other laws shape no
  /// inertia along n and pass 1 (unused by their law).
  ClassicController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                    double m_m);
  /// The measured normal force f_n = n^T f over the position rows, after prepare().
  double normal_force(const ControlInput& in) const noexcept;
  /// The tool's velocity along n, v_n = n^T r_dot, after prepare().
  double normal_velocity(const ControlInput& in) const noexcept;
  /// f_sub's angular rows on a pose task: the measured moment, which the law cancels as eq. 7
  /// does (the position rows are left to the law).
  void cancel_measured_moment(const ControlInput& in) noexcept;

  VectorX f_sub_;  ///< the force the law subtracts (task_dim), N
  VectorX u_;      ///< scratch (task_dim)
};

/// `force_pi`: explicit force control, Volpe and Khosla's integral force control for a
/// torque-controlled arm. Along n a force command with active damping, applied directly (no
/// inertia shaping: the contact sees the arm's own apparent mass); on the tangents a
/// Cartesian PD (N/m, N s/m) toward the reference; the reference acceleration through Lambda:
///   f_cmd = f_dm + k_p e_f + phi,   phi = k_i int e_f dt clamped to |phi| <= integral_limit
///   w = a_d,   f_sub = (f_cmd + b v_n) n - T (K e + D e_dot)
/// On a static surface the steady state is f_n = f_dm, phi = 0 (the feedforward carries f_dm).
class ForcePiController final : public ClassicController {
 public:
  /// Throws std::invalid_argument naming the key (controller.force_gains.*, controller.motion.*).
  ForcePiController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                    const ClassicSpec::ForceGains& force, const ClassicSpec::Pd& motion);
  void activate() noexcept override;
  void advance(double dt) noexcept override;
  void save(ControllerState& s) const noexcept override;
  void load(const ControllerState& s) noexcept override;
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "force_pi"; }
  GainRange gain_range() const noexcept override;
  /// The integral term phi, N.
  double integral() const noexcept { return phi_; }

 private:
  ClassicSpec::ForceGains g_;
  ClassicSpec::Pd motion_;
  double phi_ = 0.0, last_ef_ = 0.0;
};

/// `impedance_force_tracking`: eq. 7 whose reference along n adapts so that the steady force
/// is f_dm on a surface of unknown stiffness and place (Seraji and Colbaugh 1997, direct
/// adaptive reference; Jung, Hsia and Bonitz 2004). The reference is r_d - delta n:
///   e' = e - delta n,   m_m e'_ddot + d_m e'_dot + k_m e' = f_d - f   (eq. 7 on e'),
///   delta_dot = gamma e_f, clamped to |delta| <= max_offset.
/// On a static Kelvin-Voigt surface k_e through r_d: f_n -> f_dm and delta -> f_dm / k_e.
class ImpedanceForceTrackingController final : public ClassicController {
 public:
  /// \param rate gamma, m/(N s), >= 0. \param max_offset m, > 0. Throws std::invalid_argument.
  ImpedanceForceTrackingController(std::shared_ptr<const RobotModel> nominal,
                                   const ForceTargets& targets, double m_m, double d_m,
                                   double k_m, double rate, double max_offset);
  void activate() noexcept override;
  void advance(double dt) noexcept override;
  void save(ControllerState& s) const noexcept override;
  void load(const ControllerState& s) noexcept override;
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "impedance_force_tracking"; }
  GainRange gain_range() const noexcept override { return {d_m_, k_m_, m_m_, m_m_}; }
  /// The adapted reference offset delta (m, along -n).
  double offset() const noexcept { return delta_; }

 private:
  double d_m_, k_m_, rate_, max_offset_;
  double delta_ = 0.0, last_ef_ = 0.0;
};

/// `admittance`: an outer admittance moves a position reference x_r = r_d + Delta in answer
/// to the force, as ros2_controllers' admittance controller does, and an inner position loop
/// tracks it (a position-controlled arm: no force feedforward):
///   M_n Delta_n'' + D_n Delta_n' + K_n Delta_n = f_n - f_dm           (along n)
///   M_t Delta_t'' + D_t Delta_t' + K_t Delta_t = T f                   (on the tangents)
///   w = K_p (x_r - r) + K_d (x_r' - r_dot),   f_sub = 0,
/// K_p = omega_0^2, K_d = 2 zeta omega_0, omega_0 chosen so that the loop's transfer
/// x/x_r = (K_d s + K_p) / (s^2 + K_d s + K_p) is -3 dB at the stated bandwidth:
///   omega_0 = 2 pi bandwidth / sqrt(1 + 2 zeta^2 + sqrt((1 + 2 zeta^2)^2 + 1)).
/// advance() integrates Delta semi-implicitly (Delta' first, as ros2_controllers does) with the
/// acceleration of the last update; each direction's offset is clamped to max_offset.
class AdmittanceController final : public ClassicController {
 public:
  /// Throws std::invalid_argument naming the key (controller.admittance.*,
  /// controller.inner_loop.*).
  AdmittanceController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                       const ClassicSpec::Admittance& normal,
                       const ClassicSpec::Admittance& tangent, double max_offset,
                       double bandwidth_hz, double damping_ratio);
  void activate() noexcept override;
  void advance(double dt) noexcept override;
  void save(ControllerState& s) const noexcept override;
  void load(const ControllerState& s) noexcept override;
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "admittance"; }
  GainRange gain_range() const noexcept override;
  /// The inner loop's gains K_p (1/s^2) and K_d (1/s).
  double inner_kp() const noexcept { return kp_; }
  double inner_kd() const noexcept { return kd_; }
  /// The inner loop's natural frequency omega_0 (rad/s) for a -3 dB bandwidth (Hz) and a
  /// damping ratio zeta.
  static double natural_frequency(double bandwidth_hz, double damping_ratio) noexcept;
  /// The admittance's offset Delta = x_r - r_d and its rate (position rows).
  const Eigen::Vector3d& offset() const noexcept { return delta_; }
  const Eigen::Vector3d& offset_rate() const noexcept { return delta_dot_; }

 private:
  ClassicSpec::Admittance normal_, tangent_;
  double max_offset_, kp_, kd_;
  // state: Delta, Delta', and the last update's acceleration and normal (advance's signals)
  Eigen::Vector3d delta_ = Eigen::Vector3d::Zero(), delta_dot_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_ = Eigen::Vector3d::Zero(), n_last_ = Eigen::Vector3d::Zero();
};

/// `hybrid`: hybrid position/force control, Raibert and Craig's selection S = n n^T (force
/// along n, position on I - S), in Khatib's unified operational-space form so that the two
/// subspaces decouple on a rigid surface (the motion command goes through Lambda, the force
/// command directly; the reference acceleration, whose normal part on a curved surface is the
/// path's centripetal acceleration, through Lambda on both subspaces):
///   w = a_d + T (K_p e + K_d e_dot) - b v_n n,   f_sub = f_cmd n,
///   f_cmd = f_dm + k_p e_f + phi,  phi = k_i int e_f dt clamped to |phi| <= integral_limit.
/// The active damping b (1/s) acts through Lambda, so the force loop on a compliant surface is
/// stable for k_i < b (1 + k_p) at every pose (docs/controllers.md).
class HybridController final : public ClassicController {
 public:
  HybridController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                   const ClassicSpec::ForceGains& force, const ClassicSpec::Pd& position);
  void activate() noexcept override;
  void advance(double dt) noexcept override;
  void save(ControllerState& s) const noexcept override;
  void load(const ControllerState& s) noexcept override;
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "hybrid"; }
  GainRange gain_range() const noexcept override;
  double integral() const noexcept { return phi_; }

 private:
  ClassicSpec::ForceGains g_;
  ClassicSpec::Pd position_;
  double phi_ = 0.0, last_ef_ = 0.0;
};

/// `parallel`: parallel force/position control (Chiaverini and Sciavicco 1993): a position PD
/// on every axis toward a reference that a force PI moves along n, with the measured force
/// compensated (inverse dynamics):
///   x_F = k_p e_f + psi,  psi = k_i int e_f dt clamped to |psi| <= integral_limit (m),
///   w = a_d + K_p (e - x_F n) + K_d e_dot,   f_sub = f.
/// The integral dominates along n: at steady state f_n = f_dm and the position error along n
/// is whatever psi holds (f_dm / k_e on a surface through r_d); on the tangents r -> r_d.
class ParallelController final : public ClassicController {
 public:
  ParallelController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                     const ClassicSpec::ForceGains& force, const ClassicSpec::Pd& position);
  void activate() noexcept override;
  void advance(double dt) noexcept override;
  void save(ControllerState& s) const noexcept override;
  void load(const ControllerState& s) noexcept override;
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "parallel"; }
  GainRange gain_range() const noexcept override;
  /// The integral's position offset psi, m.
  double integral() const noexcept { return psi_; }

 private:
  ClassicSpec::ForceGains g_;
  ClassicSpec::Pd position_;
  double psi_ = 0.0, last_ef_ = 0.0;
};

}  // namespace fuzzyforce
