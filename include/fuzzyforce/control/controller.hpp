#pragma once
/// \file controller.hpp
/// Task-space force controllers for a real robot loop, usable without the simulator.
///
/// Lifecycle as in ros2_control: construct + configure (validate parameters, size every buffer;
/// may throw std::invalid_argument), activate (reset internal state, no allocation), update
/// (real time: no allocation, no exception, no I/O; returns a Status).
///
/// All the paper's controllers share the torque law of eq. 7 and differ only in how the target
/// damping d_m and stiffness k_m are chosen at each update:
///   tau = J^T [ M_r (r_ddot_d + m_m^-1 (d_m e_dot + k_m e + f - f_d)) + C_r r_dot + G_r - f ]
/// with e = r_d - r, f the measured contact force on the robot and f_d = f_dm n (eq. 8).
/// On an arm whose task is not a small square one the same law runs in operational space
/// (Khatib): M_r, C_r r_dot, G_r become Lambda, mu, p (model/robot_model.hpp), a redundant arm
/// adds the null-space torque N^T tau_0 toward a rest posture, and a pose task's angular rows
/// follow an orientation impedance toward R_d (ControlInput::R_d).

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/fuzzy/rule_base.hpp"
#include "fuzzyforce/model/robot_model.hpp"

namespace fuzzyforce {

/// The force targets of eq. 9-12, N.
struct ForceTargets {
  double f_dm = 0.0;   ///< desired normal force magnitude
  double f_max = 0.0;  ///< upper bound of the unidirectional force
  double f_min = 0.0;  ///< lower bound (the paper's Section 4 uses 1 N; eq. 12 uses 0)
};

/// What the controller reads at one update (all measured or planned; no simulator state).
struct ControlInput {
  double t = 0.0;   ///< s
  VectorQ q;        ///< measured joint positions (dof)
  VectorQ dq;       ///< measured joint velocities (dof)
  VectorX force;    ///< measured contact force on the robot (task_dim), N
  VectorX normal;   ///< outward unit normal of the surface at the contact (task_dim)
  VectorX x_d;      ///< reference position r_d (task_dim), m
  VectorX v_d;      ///< reference velocity (task_dim), m/s
  VectorX a_d;      ///< reference acceleration (task_dim), m/s^2
  /// The desired tool orientation of a pose task (base frame); the angular rows of x_d, v_d and
  /// a_d are unused and those of v_d, a_d are omega_d, alpha_d (rad/s, rad/s^2).
  Eigen::Matrix3d R_d = Eigen::Matrix3d::Identity();
  /// Optional: the controller's own model already evaluated at exactly (q, dq), e.g. by a
  /// simulator whose plant is the controller's nominal model and whose controller reads the true
  /// state. The controller then uses it instead of calling RobotModel::compute again (the same
  /// numbers, bit for bit). Null (the default): the controller computes its model itself. Read
  /// only during update(); the caller keeps it valid and unchanged until update() returns.
  const RobotData* model_data = nullptr;
  /// Optional, with model_data only: the Cholesky factor L of model_data->M (lower triangle,
  /// core/small_cholesky.hpp), which the operational-space form then uses instead of
  /// factorising M again (the same numbers, bit for bit). Null: the controller factorises M.
  const MatrixQ* mass_factor = nullptr;
};

/// Most rule strengths a controller reports: one per rule of the engine's capacity (Rule Set 1
/// has 9, a rule base declared in a scenario up to fuzzy::kMaxRules = 32).
inline constexpr int kMaxRuleStrengths = static_cast<int>(fuzzy::kMaxRules);

/// What the controller writes at one update.
struct ControlOutput {
  VectorQ tau;             ///< joint torques (dof), N m
  double d_m = 0.0;        ///< target damping used, N s/m
  double k_m = 0.0;        ///< target stiffness used, N/m
  double s = 0.0;          ///< eq. 18 (0 where unused)
  double f_m = 0.0;        ///< measured force along the normal, n^T f, N
  bool fuzzy_fallback = false;  ///< no fuzzy rule fired; the documented fallback was used
  bool damped_inverse = false;  ///< J^-1 was replaced by the damped inverse (near a singularity)
  double rot_err = 0.0;          ///< pose task: angle of R_d R^T, rad (0 otherwise)
  std::array<double, kMaxRuleStrengths> strengths{};  ///< normalised rule strengths (n_strengths)
};

/// The largest target damping and stiffness a controller can choose, and the masses they act
/// on, for load-time checks (the dt warnings). The controller owns these numbers (an eq. 7 law
/// its target inertia m_m): whoever checks asks it, never the scenario.
struct GainRange {
  double d_max = 0.0;  ///< N s/m
  double k_max = 0.0;  ///< N/m
  /// The mass d_max and k_max act on, kg (> 0): eq. 7's m_m, 1 for gains per unit mass, +inf
  /// for the arm's own apparent mass along the normal (a law that shapes no inertia there).
  double mass = std::numeric_limits<double>::infinity();
  /// The inertia the law imposes along the normal, which the contact sees (the lighter of it
  /// and the arm's apparent mass sets the contact frequency), kg (> 0): eq. 7's m_m, +inf for
  /// none (the arm's own).
  double normal_inertia = std::numeric_limits<double>::infinity();
};

/// Most internal state values a controller keeps (integrals, filters, an inner loop's
/// reference), saved and restored with a simulation's snapshot.
inline constexpr int kMaxControllerState = 32;

/// A controller's internal state, fixed size (no heap).
struct ControllerState {
  std::array<double, kMaxControllerState> values{};
};

/// Base of every controller.
///
/// A controller with internal state (an integral of the force error, a filtered signal, an
/// admittance's reference) keeps update() a function of that state and the input, so that the
/// loop may call it several times at one instant (the algebraic loop of a rigid contact, the
/// stages of RK4 under continuous control) with the same result, and moves the state forward
/// only in advance(dt): a real loop calls advance(period) and then update() once per cycle; the
/// simulator calls advance(time since the last control instant) before each control instant's
/// updates. advance() integrates with the signals of the last update() (forward Euler).
class Controller {
 public:
  virtual ~Controller() = default;
  /// Reset internal state (none for the paper's controllers). No allocation.
  virtual void activate() noexcept {}
  /// Move the internal state forward by dt (s) with the last update's signals. No allocation.
  virtual void advance(double dt) noexcept { (void)dt; }
  /// Copy the internal state out / back in (snapshot and restore of a simulation).
  virtual void save(ControllerState& s) const noexcept { (void)s; }
  virtual void load(const ControllerState& s) noexcept { (void)s; }
  /// The supervisor's hook (sim/supervisor.hpp): the desired normal force f_dm from now on (N),
  /// e.g. a ramp from the force detected at contact. No allocation. The default ignores it (a
  /// law of its own f_d); TaskSpaceController sets targets().f_dm.
  virtual void set_force_target(double f_dm) noexcept { (void)f_dm; }
  /// One control update. \param[in] in measured state, force and reference. \param[out] out
  /// filled on kOk; on any other status out.tau is set to zero.
  virtual Status update(const ControlInput& in, ControlOutput& out) noexcept = 0;
  /// Scenario name of the controller type.
  virtual const char* type_name() const noexcept = 0;
  /// Names of the rule strengths the controller reports (the CSV adds one column each).
  virtual std::vector<std::string> strength_names() const { return {}; }
  /// The range of d_m and k_m this controller's law can produce.
  virtual GainRange gain_range() const noexcept = 0;
};

/// Shared eq. 7 machinery: holds the nominal model and the workspace.
class TaskSpaceController : public Controller {
 public:
  /// \param[in] nominal the controller's model of the arm (may differ from the plant, Remark 3);
  /// the controller shares its ownership. Throws std::invalid_argument for a null model.
  TaskSpaceController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets, double m_m);

  const ForceTargets& targets() const noexcept { return targets_; }
  void set_force_target(double f_dm) noexcept override { targets_.f_dm = f_dm; }
  double inertia() const noexcept { return m_m_; }
  /// Size of the model's joint space.
  int dof() const noexcept { return model_->dof(); }
  /// The nominal model the controller computes eq. 4 with.
  const RobotModel& model() const noexcept { return *model_; }
  /// Damped inverse below the manipulability w_min (see compute_task_space); w_min = 0 turns it
  /// off (a singular pose then returns Status::kSingular). Configure-time.
  void set_singularity_handling(double w_min, double mu_max);
  /// Redundant arms: the null-space torque tau_0 = C dq + G - k (q - q_rest) - d dq through
  /// N^T (robot_model.hpp). q_rest has dof entries (empty: zeros). Configure-time.
  void set_null_space(double stiffness, double damping, const std::vector<double>& q_rest);
  /// Pose tasks: the angular rows' target acceleration k e_o + d (omega_d - omega) + alpha_d,
  /// e_o the rotation vector (log) of R_d R^T. Configure-time.
  void set_orientation(double stiffness, double damping);
  /// Payload compensation: the measured wrench minus the weight of a payload of `mass` (kg)
  /// whose centre of mass is `com` in the tool frame, in gravity `gravity` (base frame, m/s^2):
  /// the force m g and, for a pose task, its moment about the tool point. mass 0: off.
  /// Configure-time.
  void set_payload_compensation(double mass, const Eigen::Vector3d& com,
                                const Eigen::Vector3d& gravity);
  /// The contact wrench the law uses at this update: the measured one, less the nominal
  /// payload's weight when compensation is on. Valid after prepare().
  const VectorX& force(const ControlInput& in) const noexcept {
    return payload_mass_ > 0.0 ? f_comp_ : in.force;
  }
  /// Rows of the task that are a position (2 planar, else 3); a pose task has 3 angular rows more.
  int position_rows() const noexcept { return position_rows_; }

 protected:
  /// Fill ts_ (and data_, unless the input brings the model's data) from the measured state.
  /// Call first in update().
  Status prepare(const ControlInput& in) noexcept;
  /// The nominal model at the input's state: ControlInput::model_data when given, else data_.
  /// Valid after prepare(), until update() returns.
  const RobotData& data() const noexcept { return *data_at_; }
  /// eq. 7 with the given d_m, k_m, after prepare().
  Status torque(const ControlInput& in, double d_m, double k_m, ControlOutput& out) noexcept;
  /// The torque of a task-space acceleration command, after prepare(): the caller fills the
  /// position rows of w_ (m/s^2); a pose task's angular rows get the orientation impedance;
  /// then tau = J^T [Lambda w + mu + p - f_sub] (+ the null-space torque of a redundant arm).
  /// \param[in] f_sub the task-space force subtracted (task_dim), N: the measured contact
  /// force for eq. 7 (which cancels it), a law's own force command otherwise (sign: -f_sub is
  /// the force the arm applies to the task, so f_sub = f_cmd n pushes along -n).
  /// d_m and k_m are what out reports. On a non-finite torque out.tau is zeroed (kNonFinite).
  Status torque_from_task_acceleration(const ControlInput& in, const VectorX& f_sub, double d_m,
                                       double k_m, ControlOutput& out) noexcept;
  /// torque_from_task_acceleration for N joints and M task rows (fixed: the planar 2 x 2 path;
  /// kAnySize: any arm), core/fixed_size.hpp.
  template <int N, int M>
  Status torque_sized(const ControlInput& in, const VectorX& f_sub, double d_m, double k_m,
                      ControlOutput& out) noexcept;
  /// Velocity error e_dot = v_d - J dq and position error e = r_d - r, after prepare().
  const VectorX& e() const noexcept { return e_; }
  const VectorX& e_dot() const noexcept { return e_dot_; }

  std::shared_ptr<const RobotModel> model_;
  ForceTargets targets_;
  double m_m_;
  double w_min_ = 0.0, mu_max_ = 0.0;
  double kn_ = 0.0, dn_ = 0.0;  // null space
  double ko_ = 0.0, do_ = 0.0;  // orientation
  int position_rows_ = 0;
  bool planar_2x2_ = false;  // 2 joints, 2 task rows: the fixed-size paths (core/fixed_size.hpp)
  double rot_err_ = 0.0;
  double payload_mass_ = 0.0;
  Eigen::Vector3d payload_com_ = Eigen::Vector3d::Zero(), gravity_ = Eigen::Vector3d::Zero();
  VectorX f_comp_;
  VectorQ q_rest_, tau0_, tau_null_;
  RobotData data_;                      // the model at the input's state, when computed here
  const RobotData* data_at_ = &data_;   // what data() returns: &data_ or in.model_data
  TaskSpaceData ts_;
  VectorX e_, e_dot_, w_;
};

/// Fixed-parameter impedance controller: eq. 7 with constant m_m, d_m, k_m (paper Section 4
/// uses m_m = 1.2, d_m = 15, k_m = 60).
class ImpedanceController final : public TaskSpaceController {
 public:
  ImpedanceController(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets, double m_m,
                      double d_m, double k_m);
  Status update(const ControlInput& in, ControlOutput& out) noexcept override;
  const char* type_name() const noexcept override { return "impedance"; }
  GainRange gain_range() const noexcept override { return {d_m_, k_m_, m_m_, m_m_}; }

 private:
  double d_m_, k_m_;
};

/// A ControlInput sized for `model`.
ControlInput make_control_input(const RobotModel& model);
/// A ControlOutput sized for `model`.
ControlOutput make_control_output(const RobotModel& model);

}  // namespace fuzzyforce
