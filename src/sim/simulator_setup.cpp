// building a simulator: the parts from the scenario, the checks before anything runs, the start
// state, the messages (load-time warnings, the probable cause of a failure), and a run's state
// saved and restored
#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sim/start.hpp"
#include "guarded_move.hpp"
#include "mujoco_plant.hpp"

namespace fuzzyforce {

namespace {

// a start closer to the surface than this counts as on it (rigid models), m
constexpr double kOnSurfaceTol = 1e-9;
// 0.5 keeps RK4's amplitude error per step near 1e-4 on an oscillator of that frequency
constexpr double kSafeRatio = 0.5;

// a builder's std::invalid_argument becomes the scenario's one-line error
template <class F>
auto built(const std::string& source, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
}

// "(a, b, ...)" with each component as {:.6g}
template <class Vec>
std::string tuple(const Vec& v) {
  std::string out = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += fmt::format("{:.6g}", v[i]);
  }
  return out + ")";
}

// when the tool frame at x with the `given` approach axis is out of reach: the first other axis
// (of approach_axes()) whose frame along the inward normal `normal` a posture reaches, or ""
// (`R_rest` the tool frame the approach frame's x axis is kept near)
std::string reaching_axis(const RobotModel& plant, const VectorX& x, const VectorX& normal,
                          const Eigen::Matrix3d& R_rest, const VectorQ& rest,
                          const std::string& given) {
  const Eigen::Vector3d z = -normal.head<3>().normalized();
  for (const std::string& axis : approach_axes()) {
    if (axis == given) continue;
    const Eigen::Matrix3d Q = approach_rotation(axis);
    const Eigen::Matrix3d R = normal_frame(z, (R_rest * Q.transpose()).col(0)) * Q;
    if (find_posture_pose(plant, x.head<3>(), R, rest).reached) return axis;
  }
  return {};
}

// the payload a robot spec holds at its tool, with its gravity (none for a planar arm)
std::optional<NominalPayload> payload_of(const RobotSpec& r) {
  if (!r.payload || r.type != "urdf" || r.gravity.size() != 3) return std::nullopt;
  NominalPayload p;
  p.mass = r.payload->mass;
  for (int i = 0; i < 3; ++i) {
    p.com[i] = r.payload->com[static_cast<std::size_t>(i)];
    p.gravity[i] = r.gravity[static_cast<std::size_t>(i)];
  }
  return p;
}

}  // namespace

SimSample make_sim_sample(int n, int m) {
  SimSample s;
  s.q = VectorQ::Zero(n);
  s.dq = VectorQ::Zero(n);
  s.qdd = VectorQ::Zero(n);
  const int p = position_rows(m);
  s.x = VectorX::Zero(p);
  s.xdot = VectorX::Zero(m);
  s.xddot = VectorX::Zero(m);
  s.ref = make_reference(p);
  s.force = VectorX::Zero(m);
  s.normal = VectorX::Zero(m);
  s.tangents = MatrixXT::Zero(p, p - 1);
  s.fdist = VectorX::Zero(m);
  s.tau = VectorQ::Zero(n);
  s.ctrl.tau = VectorQ::Zero(n);
  return s;
}

Simulator::~Simulator() = default;

Simulator::Simulator(const Scenario& sc) : Simulator(sc, nullptr) {}

Simulator::Simulator(const Scenario& sc, std::unique_ptr<Controller> user_controller)
    : sc_(sc),
      // the simulation integrates the true arm; the controller uses the nominal one (Remark 3)
      plant_(built(sc.source, [&] { return make_robot(sc.plant_given ? sc.plant : sc.robot); })),
      // without a separate plant the two are one model (immutable), which lets the controller
      // reuse the plant's evaluation at each stage (Simulator::control)
      nominal_(sc.plant_given ? built(sc.source, [&] { return make_robot(sc.robot); }) : plant_),
      surface_(built(sc.source, [&] { return make_surface(sc.surface); })),
      contact_(built(sc.source, [&] { return make_contact_model(sc.contact); })),
      // a caller's controller replaces the scenario's controller section
      controller_(user_controller
                      ? std::move(user_controller)
                      : built(sc.source,
                              [&] {
                                return make_controller(sc.controller, nominal_,
                                                       make_force_targets(sc.force),
                                                       sc.initial.q_rest, payload_of(sc.robot),
                                                       sc.actuators.torque_limits);
                              })),
      trajectory_(built(sc.source,
                        [&] {
                          return Trajectory(sc.trajectory, position_rows(plant_->task_dim()),
                                            surface_.get());
                        })),
      sensors_(sc.sensor, sc.simulation.dt, plant_->task_dim(), plant_->dof(),
               sc.controller.normal, sc.controller.normal_min_force,
               sc.simulation.control_period > 0.0
                   ? std::llround(sc.simulation.control_period / sc.simulation.dt)
                   : 1) {
  const std::string& src = sc.source;
  dt_ = sc.simulation.dt;
  n_steps_ = std::llround(sc.simulation.duration / dt_);
  control_every_ =
      sc.simulation.control_period > 0.0 ? std::llround(sc.simulation.control_period / dt_) : 0;
  if (sc.simulation.control_period > 0.0 && control_every_ < 1) control_every_ = 1;
  // on MuJoCo's plant a rigid model is MuJoCo's own contact: no constraint of ours
  constraint_ = contact_->is_constraint() && sc.plant_engine != PlantEngine::kMujoco;
  sensing_ = sc.sensor.active() || sc.controller.normal == NormalSource::kMeasuredForce;
  joints_sampled_ = sc.sensor.joints_sampled();

  const int n = plant_->dof(), m = plant_->task_dim();
  space_ = position_rows(m);
  planar_2x2_ = n == 2 && m == 2;
  pose_ = m == 6;
  if (sc.trajectory.orientation.mode == OrientationMode::kFixed) {
    const auto& a = sc.trajectory.orientation.rpy;
    fixed_R_ = rpy_rotation(a.at(0), a.at(1), a.at(2));
    fixed_orientation_ = true;
  }
  friction_ = contact_->has_friction();
  smooth_normal_ = surface_->has_smooth_normal();
  // the force/torque sensor at the tool carries the plant's payload: its weight is measured
  tool_sensor_ = ToolSensor(payload_of(sc.plant_given ? sc.plant : sc.robot), m);
  fr_ = make_friction_data(space_);
  st_.now = make_sim_sample(n, m);
  stage_ = make_sim_sample(n, m);
  probe_ = make_sim_sample(n, m);
  ref_ = make_reference(space_);
  pd_ = make_data(*plant_);
  sq_ = make_surface_query(space_);
  cin_ = make_control_input(*plant_);
  mass_factor_ = MatrixQ::Identity(n, n);
  // evaluate factorises M for more than 2 joints (the 2x2 path uses Cramer's rule); the
  // controller reads the factor only with model_data, which control() sets per stage
  cin_.mass_factor = n > 2 ? &mass_factor_ : nullptr;
  st_.held_tau = VectorQ::Zero(n);
  if (sc.plant_engine == PlantEngine::kMujoco) {
    mujoco_ = std::make_unique<MujocoPlant>(sc);
    mujoco_tau_ = VectorQ::Zero(n);
  }
  special_contact_ = constraint_ || mujoco_;
  end_q_ = VectorQ::Zero(n);
  end_dq_ = VectorQ::Zero(n);
  if (!sc.actuators.torque_limits.empty()) {
    if (static_cast<int>(sc.actuators.torque_limits.size()) != n) {
      throw ScenarioError(fmt::format("{}: actuators.torque_limits: expected {} values, found {}",
                                      src, n, sc.actuators.torque_limits.size()));
    }
    tau_limits_ = VectorQ::Zero(n);
    for (int i = 0; i < n; ++i) tau_limits_[i] = sc.actuators.torque_limits[static_cast<size_t>(i)];
  }
  for (std::size_t i = 0; i < sc.disturbances.size(); ++i) {
    const DisturbanceSpec& d = sc.disturbances[i];
    const int given = static_cast<int>(d.vector.size());
    if (d.direction == DisturbanceDirection::kFixed && given != m && given != space_) {
      throw ScenarioError(fmt::format(
          "{}: disturbances[{}].direction: expected {} components{}, found {}", src, i, space_,
          m != space_ ? fmt::format(" (or {}, a force and a moment)", m) : std::string(), given));
    }
  }
  if (surface_->dim() != space_) {
    throw ScenarioError(fmt::format(
        "{}: robot.task: surface {} lives in {} dimensions, the task's position has {} (a planar "
        "task needs a curve: circle, line, ellipse; position and pose a 3-D surface)",
        src, sc.surface.type, surface_->dim(), space_));
  }
  controller_->activate();
  law_ = controller_.get();
  setup_supervisor(payload_of(sc.robot));

  // the whole reference must stay inside the arm's workspace: checked every millisecond (and at
  // the end) by inverse kinematics, before anything runs; an iterative solver starts from the
  // rest posture and then from the last solution
  VectorQ rest = VectorQ::Zero(n);
  for (int i = 0; i < n && i < static_cast<int>(sc.initial.q_rest.size()); ++i) {
    rest[i] = sc.initial.q_rest[static_cast<std::size_t>(i)];
  }
  Reference r = make_reference(space_);
  VectorQ q = rest, dq = VectorQ::Zero(n);
  const double T = sc.simulation.duration;
  const long samples = std::max(1L, std::lround(T / 1e-3));
  for (long i = 0; i <= samples; ++i) {
    const double t = T * static_cast<double>(i) / static_cast<double>(samples);
    trajectory_.evaluate(t, r);
    if (plant_->inverse_kinematics(r.x, sc.initial.elbow_positive, q)) continue;
    // the continuation lost the reference: every start of the multi-start search
    const Posture found = find_posture(*plant_, r.x, sc.initial.elbow_positive, rest, false);
    if (!found.reached) {
      throw ScenarioError(fmt::format(
          "{}: trajectory: the reference leaves the arm's workspace at t = {:.4g} s, point {} m: "
          "{}; move or shrink the reference (trajectory, surface)",
          src, t, tuple(r.x), posture_residual(*plant_, found, false)));
    }
    q = found.q;
  }

  // start state
  // the approach frame R Q^T has the approach axis as its z
  approach_z_ = sc.robot.approach_axis == "z";
  approach_ = approach_rotation(sc.robot.approach_axis);
  Eigen::Matrix3d R_start = Eigen::Matrix3d::Identity();
  if (pose_) {
    // R_d keeps the approach frame's x axis near the one of the rest posture (or of the given
    // start)
    Eigen::Vector3d p;
    if (sc.initial.at_reference) {
      plant_->tool_frame(rest, p, R_start);
    } else {
      for (int i = 0; i < n; ++i) q[i] = sc.initial.q[static_cast<size_t>(i)];
      plant_->tool_frame(q, p, R_start);
    }
    tool_x_ref_ = approach_z_ ? Eigen::Vector3d(R_start.col(0))
                              : Eigen::Vector3d((R_start * approach_.transpose()).col(0));
  }
  if (sc.initial.at_reference) {
    trajectory_.evaluate(0.0, r);
    to_standoff(r.x);
    if (pose_) {
      // the tool on the reference with its axis along the inward normal there
      surface_->query(r.x, sq_);
      VectorX n_task = VectorX::Zero(m);
      n_task.head(space_) = sq_.normal;
      const Eigen::Matrix3d R = desired_rotation(n_task);
      const Posture found = find_posture_pose(*plant_, r.x.head<3>(), R, rest);
      // out of reach: which other approach axis would reach is part of the message
      q = found.reached ? found.q
                        : reach_start(*plant_, r.x, &R, sc.initial.elbow_positive, rest, src,
                                      fixed_orientation_
                                          ? std::string()
                                          : reaching_axis(*plant_, r.x, n_task, R_start, rest,
                                                          sc.robot.approach_axis));
    } else {
      q = reach_start(*plant_, r.x, nullptr, sc.initial.elbow_positive, rest, src);
    }
  } else {
    for (int i = 0; i < n; ++i) q[i] = sc.initial.q[static_cast<size_t>(i)];
    if (!sc.initial.dq.empty()) {
      for (int i = 0; i < n; ++i) dq[i] = sc.initial.dq[static_cast<size_t>(i)];
    }
  }
  start(q, dq);
}

void Simulator::to_standoff(VectorX& x) noexcept {
  // initial.at standoff: the start point moves off the surface along its outward normal at the
  // reference's closest surface point; the posture is then found exactly as for at: reference
  if (!(sc_.initial.standoff > 0.0)) return;
  surface_->query(x, sq_);
  x += sq_.distance * sq_.normal;  // onto the surface (distance > 0 inside the solid)
  x += sc_.initial.standoff * sq_.normal;
}

Eigen::Matrix3d Simulator::desired_rotation(const VectorX& normal) const noexcept {
  // trajectory.orientation fixed: the given frame; normal (the default): the tool's approach
  // axis (z unless robot.tool.approach_axis says otherwise) along the inward normal, the
  // approach frame's x axis the reference axis made orthogonal
  if (fixed_orientation_) return fixed_R_;
  const Eigen::Matrix3d R = normal_frame(-normal.head<3>().normalized(), tool_x_ref_);
  return approach_z_ ? R : Eigen::Matrix3d(R * approach_);
}

void Simulator::start(const VectorQ& q, const VectorQ& dq) {
  const std::string& src = sc_.source;
  VectorX x0;
  plant_->forward_kinematics(q, x0);
  surface_->query(x0, sq_);
  const ContactModelType cm = contact_->type();
  if (constraint_) {
    // a constraint holds only on the surface; a unilateral one may also start in flight
    if (sq_.distance > kOnSurfaceTol ||
        (!contact_->can_open() && std::abs(sq_.distance) > kOnSurfaceTol)) {
      throw ScenarioError(fmt::format(
          "{}: initial: a {} contact needs the end effector on the surface at t = 0, found it "
          "{:.3g} m {} it",
          src, to_string(cm), std::abs(sq_.distance), sq_.distance > 0 ? "inside" : "outside"));
    }
    st_.contact_mode = std::abs(sq_.distance) <= kOnSurfaceTol;
  }
  // a compliant contact takes any depth, but a start deeper than the fault bound fails at the
  // first step as a "penetration beyond bound" of unknown cause: said here, with what to change
  if (!constraint_ && sq_.distance > sc_.simulation.max_penetration) {
    throw ScenarioError(fmt::format(
        "{}: initial: the tool starts {:.4g} mm inside the workpiece at t = 0, deeper than "
        "simulation.max_penetration = {:.4g} mm allows; start on or outside the surface: {}",
        src, 1e3 * sq_.distance, 1e3 * sc_.simulation.max_penetration,
        sc_.initial.at_reference
            ? "the start is the reference at t = 0, so put the trajectory on the surface "
              "(trajectory.project: true, or its points on the part) or move the surface"
            : "give an initial.q whose tool is outside the part, or use initial.at: reference "
              "with a trajectory on the surface"));
  }
  sensors_.reset(sq_.normal, q, dq);  // the estimate has the surface's rows
  if (mujoco_) mujoco_->forward(q, dq, st_.held_tau);  // the contact the start evaluates
  begin_supervisor(x0);
  Status st = evaluate_mode(0.0, q, dq, true, 0.5 * dt_, st_.now, false);
  if (st == Status::kOk && sup_) {
    end_q_ = q;  // what a phase change at t = 0 evaluates again
    end_dq_ = dq;
    st = supervise_step(0.0, 0.5 * dt_);
  }
  if (st != Status::kOk) {
    throw ScenarioError(
        fmt::format("{}: initial: the start state cannot be simulated ({})", src, to_string(st)));
  }

  // dt warnings: the contact's frequency, then the impedance's
  const double r = stiffness_ratio();
  if (r > kSafeRatio) {
    warnings_.push_back(fmt::format(
        "{}: simulation.dt: {} s is too coarse for the contact stiffness: dt * sqrt(k / m) = "
        "{:.3g} with m = {:.3g} kg; largest safe dt {:.3g} s",
        src, dt_, r, apparent_mass(), kSafeRatio * dt_ / r));
  }
  // the gains the active controller can choose (a rule base: its declared output centres)
  const GainRange g = controller_->gain_range();
  // the mass the gains act on: the law's own (m_m), or the arm's apparent mass (+inf)
  const double m_m = std::isinf(g.mass) ? apparent_mass() : g.mass;
  const double rate = std::max(std::sqrt(g.k_max / m_m), g.d_max / m_m);
  if (dt_ * rate > kSafeRatio) {
    warnings_.push_back(fmt::format(
        "{}: simulation.dt: {} s is too coarse for the impedance: dt * max(sqrt(k_m / m_m), d_m / "
        "m_m) = {:.3g}; largest safe dt {:.3g} s",
        src, dt_, dt_ * rate, kSafeRatio / rate));
  }
}

double Simulator::apparent_mass() const noexcept {
  // the mass the contact sees: the controller imposes its own m_m (eq. 6; GainRange's
  // normal_inertia, +inf for none); the bare arm has m_eff = 1 / (n^T J M^-1 J^T n); the lighter
  // one sets the contact frequency
  RobotData d = pd_;
  plant_->compute(st_.now.q, st_.now.dq, d);
  return std::min(fuzzyforce::apparent_mass(d, st_.now.normal),
                  controller_->gain_range().normal_inertia);
}

double Simulator::stiffness_ratio() const noexcept {
  const double k = contact_->stiffness(st_.now.delta, sc_.force.desired);
  if (!(k > 0.0)) return 0.0;
  return dt_ * std::sqrt(k / apparent_mass());
}

void Simulator::set_failure(Status st, const char* where) noexcept {
  // the only allocation outside configure, and only once the run has already failed
  try {
    std::string cause = "unknown: check the gains, the limits and the surface";
    const double r = stiffness_ratio();
    if (r > 1.0) {
      cause = fmt::format(
          "dt too large for contact stiffness: dt * sqrt(k_e / m_eff) = {:.3g} "
          "(largest safe dt {:.3g} s)",
          r, 0.5 * dt_ / r);
    } else if (st_.now.ctrl.damped_inverse) {
      cause = "near a kinematic singularity (damped inverse active)";
    } else if (st == Status::kSingular) {
      cause = "kinematic singularity: the Jacobian cannot be inverted";
    }
    failure_ = fmt::format("{} at t = {:.6f} s ({}); q = {}, dq = {}, penetration {:.3g} m; "
                           "probable cause: {}",
                           to_string(st), st_.now.t, where, tuple(st_.now.q), tuple(st_.now.dq),
                           st_.now.delta, cause);
  } catch (...) {
    failure_.clear();
  }
}

Simulator::Snapshot Simulator::snapshot() const {
  Snapshot s{st_, {}, sensors_.state(), sensors_.delay_line(), sensors_.joint_lines()};
  if (sup_) s.state.sup = sup_->state();
  controller_->save(s.controller);
  return s;
}

void Simulator::restore(const Snapshot& s) noexcept {
  st_ = s.state;  // fixed-size members only: no allocation
  if (sup_) sup_->set_state(s.state.sup);
  controller_->load(s.controller);
  sensors_.restore(s.sensors, s.delay_line, s.joint_lines);
  failure_.clear();
}

bool Simulator::set_disturbance_magnitude(std::size_t index, double magnitude) noexcept {
  if (index >= sc_.disturbances.size()) return false;
  sc_.disturbances[index].magnitude = magnitude;
  return true;
}

}  // namespace fuzzyforce
