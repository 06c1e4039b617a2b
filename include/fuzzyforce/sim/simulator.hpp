#pragma once
/// \file simulator.hpp
/// Fixed-step simulation of the constrained arm (paper eq. 1 with the disturbance of Section 4):
///   M(q) qdd + C(q, dq) dq + G(q) = tau + J^T (f + f_dist)
/// with the contact force f from one of four environment models (docs/contact.md):
///  - kelvin_voigt, hunt_crossley: compliant, f = f_m(delta, ddelta) n, f_m >= 0;
///  - rigid_bilateral: holonomic constraint d(x) = 0 at acceleration level with Baumgarte
///    stabilisation d_ddot + 2 w d_dot + w^2 d = 0; f = lambda n with lambda signed;
///  - rigid_unilateral: the same while lambda >= 0; when lambda would turn negative the contact
///    opens (located inside the step) and the arm flies free; a re-contact (located inside the
///    step) is an impact with restitution e that resets the normal velocity.
/// With continuous control (control_period 0) the controller runs at every integrator stage; for
/// the rigid models the torque depends on the constraint force and the force on the torque (an
/// algebraic loop), solved at every stage by a secant iteration to machine precision (exact in
/// one secant step when the controller is affine in the force, as the impedance controller is).
///
/// Construction (build) validates and allocates; step() allocates nothing, never throws and
/// returns a Status.

#include <Eigen/Cholesky>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/geometry/surface.hpp"
#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/scenario/scenario.hpp"
#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fuzzyforce {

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
  VectorX normal;   ///< outward normal at the closest surface point
  VectorX tangent;
  double delta = 0.0;          ///< signed distance into the solid, m
  VectorX fdist;               ///< disturbance force, N
  VectorQ tau;                 ///< applied joint torques, N m
  ControlOutput ctrl;          ///< the controller's last output (d_m, k_m, s, strengths)
  bool saturated = false;      ///< a torque limit clipped the controller's torque
  bool contact_mode = false;   ///< rigid models: the constraint is active
  int loop_iterations = 0;     ///< secant iterations of the algebraic loop (rigid models)
  double loop_residual = 0.0;  ///< |constraint acceleration residual| at the solution, m/s^2
};

/// The simulator of one scenario.
class Simulator {
 public:
  /// Build every object from a validated scenario. Throws ScenarioError (scenario/loader.hpp)
  /// when the scenario cannot be simulated (an unreachable start, a singular start pose).
  explicit Simulator(const Scenario& scenario);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advance one dt. noexcept, no heap; on a failure the state is left at the last good step.
  Status step() noexcept;

  /// Everything that evolves during a run (the models are immutable), so that a run can be
  /// continued from a saved instant: margin searches simulate the common prefix once.
  struct State {
    long k = 0;  ///< steps done
    bool contact_mode = false;
    long openings = 0, impacts = 0;
    double lambda_warm = 0.0;  ///< last constraint force, the rigid loop's first guess
    VectorQ held_tau;          ///< torque held between control instants (ZOH)
    SimSample now;
    std::mt19937_64 rng;  ///< sensor noise
    std::size_t delay_head = 0;
    Eigen::Vector2d f_filtered = Eigen::Vector2d::Zero();
    Eigen::Vector2d f_measured = Eigen::Vector2d::Zero();
    Eigen::Vector2d n_estimate = Eigen::Vector2d::Zero();
    VectorQ q_noise, dq_noise;
    bool held_saturated = false;
  };
  struct Snapshot {
    State state;
    std::vector<Eigen::Vector2d> delay_line;  ///< the force delay line (sensor.force_delay)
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
  /// Why the last failing step failed (empty while all is well).
  const std::string& failure() const noexcept { return failure_; }
  /// One-line load-time warnings (dt too large for the contact or the impedance), each naming
  /// the key and the largest safe value.
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  /// Count of contact openings and impacts located inside steps (rigid_unilateral).
  long openings() const noexcept { return st_.openings; }
  long impacts() const noexcept { return st_.impacts; }

 private:
  Status evaluate(double t, const VectorQ& q, const VectorQ& dq, bool control_now, double t_dist,
                  bool contact_mode, SimSample& out) noexcept;
  Status solve_rigid(double t, const VectorQ& q, const VectorQ& dq, bool control_now,
                     SimSample& out) noexcept;
  Status control(SimSample& s) noexcept;
  void accelerations(SimSample& s) noexcept;
  Status advance(double h, bool control_now, bool contact_mode, const SimSample& k1, VectorQ& q,
                 VectorQ& dq) noexcept;
  void impact(VectorQ& q, VectorQ& dq) noexcept;
  bool control_instant(long k) const noexcept;
  void set_failure(Status st, const char* where) noexcept;
  void sense() noexcept;
  Status finish_step(double t1) noexcept;
  double stiffness_ratio() const noexcept;
  double apparent_mass() const noexcept;
  void make_warnings();

  Scenario sc_;
  std::unique_ptr<RobotModel> plant_;
  std::unique_ptr<RobotModel> nominal_;
  std::unique_ptr<Surface> surface_;
  std::unique_ptr<Controller> controller_;
  Trajectory trajectory_;
  double dt_ = 0.0;
  long n_steps_ = 0;
  long control_every_ = 0;  // 0: continuous
  State st_;                // everything that evolves (snapshot/restore)
  SimSample stage_, probe_;
  RobotData pd_;
  SurfaceQuery sq_;
  ControlInput cin_;
  Eigen::LLT<MatrixQ> llt_;
  std::string failure_;
  std::vector<std::string> warnings_;
  // sensors (docs/robustness.md): sampled at step boundaries, held over the step
  bool sensing_ = false;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::vector<Eigen::Vector2d> delay_line_;
  double filter_alpha_ = 1.0;
  VectorQ tau_limits_;
  VectorQ probe_q_, probe_dq_;
};

}  // namespace fuzzyforce
