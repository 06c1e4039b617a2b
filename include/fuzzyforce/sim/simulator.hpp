#pragma once
/// \file simulator.hpp
/// Fixed-step simulation of the constrained arm (paper eq. 1 with the disturbance of Section 4):
///   M(q) qdd + C(q, dq) dq + G(q) = tau + J^T (f + f_dist)
/// composed of parts that know nothing of each other (docs/architecture.md):
///  - the plant (model/): M, C, G, J at a state;
///  - the environment (contact/contact_model.hpp): a compliant force law, or a rigid constraint
///    whose multiplier is the signed normal force, with its opening test and impact law, and
///    the tangential law (Coulomb friction);
///  - the controller (control/), fed by the sensors (sim/sensing.hpp) at the control instants
///    and held between them (zero-order hold), its torque clipped by the actuators;
///  - the disturbance pulses (sim/disturbance.hpp);
///  - the integrator (sim/integrator.hpp): RK4 or semi-implicit Euler over (q, dq).
/// With continuous control (control_period 0) the controller runs at every integrator stage; for
/// a rigid contact the torque depends on the constraint force and the force on the torque (an
/// algebraic loop) that the contact's solve closes at every stage to machine precision. For a
/// unilateral contact, an opening (the multiplier turning negative) or a re-contact (an impact)
/// is located inside the step by bisection on the sub-step, and the step continues in the new
/// mode.
///
/// Construction validates and allocates; step() allocates nothing, never throws and returns a
/// Status.

#include <Eigen/Cholesky>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/geometry/surface.hpp"
#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/sim/sensing.hpp"
#include "fuzzyforce/sim/spec.hpp"
#include "fuzzyforce/sim/supervisor.hpp"
#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fuzzyforce {

class GuardedMove;
class MujocoPlant;
class SupervisedLaw;

/// Everything known at one instant of the simulation (one integrator stage or a step boundary).
struct SimSample {
  double t = 0.0;
  VectorQ q, dq, qdd;
  VectorX x;        ///< end-effector position, m
  VectorX xdot;     ///< m/s
  VectorX xddot;    ///< m/s^2 (J qdd + Jdot dq)
  Reference ref;    ///< r_d, its velocity and acceleration
  VectorX force;    ///< contact force on the robot, N
  double fn = 0.0;  ///< signed normal force along the outward normal, N
  /// outward normal at the closest surface point (the contact force's direction); the controller
  /// is given this one, or the surface's smooth normal where it has one (the mesh)
  VectorX normal;
  MatrixXT tangents;           ///< tangent basis at the closest surface point
  double delta = 0.0;          ///< signed distance into the solid, m
  VectorX fdist;               ///< disturbance force, N
  VectorQ tau;                 ///< applied joint torques, N m
  ControlOutput ctrl;          ///< the controller's last output (d_m, k_m, s, strengths)
  bool saturated = false;      ///< a torque limit clipped the controller's torque
  bool contact_mode = false;   ///< rigid models: the constraint is active
  int loop_iterations = 0;     ///< secant iterations of the algebraic loop (rigid models)
  double loop_residual = 0.0;  ///< |constraint acceleration residual| at the solution, m/s^2
  double friction_power = 0.0; ///< power of the friction force on the tool, f_t^T v_t, W (<= 0)
  int phase = 0;               ///< the task supervisor's Phase (sim/supervisor.hpp), 0 without
};

/// A SimSample sized for `dof` joints and a task of `task_dim` axes: x, ref and tangents have
/// the position rows of the task (2 planar, 3 otherwise: a pose's angular rows have no
/// reference position), xdot, force, normal and fdist all task_dim rows (a pose's normal and
/// contact force are zero on the angular rows).
SimSample make_sim_sample(int dof, int task_dim);

/// Rows of a task that are a position (2 for a planar task, 3 for position and pose), the
/// dimension of the space its surface lives in.
inline int position_rows(int task_dim) noexcept { return task_dim == 6 ? 3 : task_dim; }

/// The simulator of one scenario.
class Simulator {
 public:
  /// Build every object from a validated scenario. Throws ScenarioError (core/error.hpp)
  /// when the scenario cannot be simulated (an unreachable start, a singular start pose).
  explicit Simulator(const Scenario& scenario);
  /// Same with a controller of the caller's in place of the scenario's controller section (a
  /// user's own law, e.g. the Python bindings' callable); null: the scenario's own. It must be
  /// sized for the scenario's robot (dof and task); the simulator calls activate() once here and
  /// update()/advance() exactly as for a built-in controller.
  Simulator(const Scenario& scenario, std::unique_ptr<Controller> controller);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advance one dt. noexcept, no heap; on a failure the state is left at the last good step.
  Status step() noexcept;

  /// Everything that evolves during a run outside the sensors (the models are immutable), so
  /// that a run can be continued from a saved instant: margin searches simulate the common
  /// prefix once.
  struct State {
    long k = 0;  ///< steps done
    bool contact_mode = false;
    long openings = 0, impacts = 0;
    double lambda_warm = 0.0;  ///< last constraint force, the rigid loop's first guess
    VectorQ held_tau;          ///< torque held between control instants (ZOH)
    bool held_saturated = false;
    SimSample now;
    double last_control_t = 0.0;  ///< time of the last control instant (advance's dt)
    // the task supervisor (phases, safety; unused without it)
    Supervisor::State sup;
    VectorX hold_x;              ///< the pose a frozen phase (hold, stop) holds, m
    ControllerState held_law;    ///< the law's state saved when the force fell below on_loss
  };
  struct Snapshot {
    State state;
    ControllerState controller;  ///< the controller's internal state (integrals, filters)
    Sensors::State sensors;
    std::vector<VectorW> delay_line;  ///< the force delay line (sensor.force_delay)
    std::vector<VectorQ> joint_lines;  ///< the encoder's and the velocity's lines
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s) noexcept;
  /// Change one disturbance's magnitude (N) for the rest of the run; false for a bad index.
  bool set_disturbance_magnitude(std::size_t index, double magnitude) noexcept;

  /// The state at time(), with forces, torques and the controller's output.
  const SimSample& sample() const noexcept { return st_.now; }
  double time() const noexcept { return st_.now.t; }
  long step_index() const noexcept { return st_.k; }
  /// Steps of the whole scenario, duration / dt rounded.
  long total_steps() const noexcept { return n_steps_; }
  double dt() const noexcept { return dt_; }
  const Scenario& scenario() const noexcept { return sc_; }
  const Controller& controller() const noexcept { return *controller_; }
  const RobotModel& plant() const noexcept { return *plant_; }
  const Surface& surface() const noexcept { return *surface_; }
  const ContactModel& contact() const noexcept { return *contact_; }
  /// Why the last failing step failed (empty while all is well).
  const std::string& failure() const noexcept { return failure_; }
  /// One-line load-time warnings (dt too large for the contact or the impedance), each naming
  /// the key and the largest safe value.
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  /// The task supervisor (scenario keys phases, safety); null without them.
  const Supervisor* supervisor() const noexcept { return sup_.get(); }
  /// Count of contact openings and impacts located inside steps (rigid_unilateral).
  long openings() const noexcept { return st_.openings; }
  long impacts() const noexcept { return st_.impacts; }

 private:
  Status evaluate(double t, const VectorQ& q, const VectorQ& dq, bool control_now, double t_dist,
                  bool contact_mode, SimSample& out) noexcept;
  Status evaluate_mode(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                       double t_dist, SimSample& out, bool count_opening) noexcept;
  Status respond(double fn, bool control_now, SimSample& out) noexcept;
  // the sized forms behind evaluate, respond, control and accelerations: N joints and M task
  // rows, fixed (the planar 2-link arm) or kAnySize (core/fixed_size.hpp)
  template <int N, int M>
  Status evaluate_sized(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                        double t_dist, bool contact_mode, SimSample& out) noexcept;
  template <int N, int M>
  Status respond_sized(double fn, bool control_now, SimSample& out) noexcept;
  template <int N, int M>
  Status control_sized(SimSample& s) noexcept;
  /// The stick band's friction (ContactModel::stick_force) from the accelerations of a first
  /// pass without it.
  void stick_friction(double fn, SimSample& out) noexcept;
  Status constraint_force(bool control_now, SimSample& out) noexcept;
  template <int N, int M>
  void accelerations_sized(SimSample& s) noexcept;
  Status advance(double h, bool control_now, const SimSample& k1, VectorQ& q,
                 VectorQ& dq) noexcept;
  Status step_with_events(bool control_now, VectorQ& q, VectorQ& dq) noexcept;
  void impact(VectorQ& q, VectorQ& dq) noexcept;
  /// b := M^-1 b with the M of the last evaluate (pd_.M): Cramer's rule for 2 joints, else
  /// mass_factor_.
  void solve_mass(VectorQ& b) const noexcept;
  bool control_instant(long k) const noexcept;
  void set_failure(Status st, const char* where) noexcept;
  Status finish_step(double t1) noexcept;
  double stiffness_ratio() const noexcept;
  double apparent_mass() const noexcept;
  void start(const VectorQ& q, const VectorQ& dq);
  /// initial.at standoff: x (a point on or near the surface) moved to standoff off it along
  /// the outward normal; unchanged for at: reference.
  void to_standoff(VectorX& x) noexcept;
  // the task supervisor: its parts, its start, the observation of a control instant, and its
  // events at a step's end
  void setup_supervisor(const std::optional<NominalPayload>& payload);
  void begin_supervisor(const VectorX& x0);
  SupervisorObservation observation(const SimSample& s) const noexcept;
  Status supervise_step(double t1, double t_dist) noexcept;
  // the MuJoCo plant (plant.engine mujoco, sim/mujoco.hpp): one mj_step of dt with the held
  // torque and J^T of the disturbance, and the tool's contact at MuJoCo's state (its normal and
  // penetration into `out`, its normal force returned); src/sim/mujoco_step.cpp
  Status mujoco_step(VectorQ& q, VectorQ& dq) noexcept;
  double mujoco_contact(SimSample& out) const noexcept;

  Scenario sc_;
  std::shared_ptr<const RobotModel> plant_;
  std::shared_ptr<const RobotModel> nominal_;
  std::shared_ptr<const Surface> surface_;
  std::unique_ptr<ContactModel> contact_;
  std::unique_ptr<Controller> controller_;
  Trajectory trajectory_;
  Sensors sensors_;
  double dt_ = 0.0;
  long n_steps_ = 0;
  long control_every_ = 0;  // 0: continuous
  bool sensing_ = false;    // the controller reads the sensors (not the true state)
  bool joints_sampled_ = false;  // ... and its joint signals are sampled and held (sensing.hpp)
  bool constraint_ = false; // contact_->is_constraint(), asked once
  bool special_contact_ = false;  // constraint_ or the MuJoCo plant: evaluate's one test
  int space_ = 0;           // position rows of the task = the surface's dimension
  bool planar_2x2_ = false; // 2 joints and 2 task rows: the fixed-size paths of the step
  bool friction_ = false;   // contact_->has_friction(), asked once
  bool smooth_normal_ = false;  // the surface has a smooth normal for the controller (the mesh)
  ToolSensor tool_sensor_;  // the wrench the force/torque sensor sees (contact + payload weight)
  FrictionData fr_;         // the friction law's workspace (position rows)
  bool pose_ = false;       // a pose task: the controller also gets R_d
  Eigen::Vector3d tool_x_ref_ = Eigen::Vector3d::UnitX();  // the tool x axis R_d keeps near
  bool fixed_orientation_ = false;  // trajectory.orientation.mode fixed
  Eigen::Matrix3d fixed_R_ = Eigen::Matrix3d::Identity();
  // Q with Q a = e_z for the approach axis a (robot.tool.approach_axis; identity for z)
  Eigen::Matrix3d approach_ = Eigen::Matrix3d::Identity();
  bool approach_z_ = true;
  Eigen::Matrix3d desired_rotation(const VectorX& normal) const noexcept;
  State st_;                // everything that evolves outside the sensors (snapshot/restore)
  SimSample stage_, probe_;
  Reference ref_;  // the reference at ref_t_ (evaluate keeps the last one)
  double ref_t_ = std::numeric_limits<double>::quiet_NaN();
  RobotData pd_;
  SurfaceQuery sq_;
  ControlInput cin_;
  // the Cholesky factor L of pd_.M (lower triangle; more than 2 joints), set by evaluate
  MatrixQ mass_factor_;
  VectorQ tau_limits_;
  VectorQ end_q_, end_dq_;
  std::string failure_;
  std::vector<std::string> warnings_;
  std::unique_ptr<Supervisor> sup_;    // null without phases and safety: the step is as before
  std::unique_ptr<GuardedMove> guard_; // the supervisor's own law
  std::unique_ptr<SupervisedLaw> law_box_;  // the scenario's law or guard_, as the phase says
  Controller* law_ = nullptr;  // what the step calls: controller_, or law_box_ when supervised
  Eigen::Vector3d payload_w_ = Eigen::Vector3d::Zero();  // the weight the law removes, N
  std::unique_ptr<MujocoPlant> mujoco_;  // null on our engine: the step is as before
  VectorQ mujoco_tau_;                   // the generalized force MuJoCo's step holds, N m
};

}  // namespace fuzzyforce
