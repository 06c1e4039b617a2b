// building a simulator: the parts from the scenario, the checks before anything runs, the start
// state, and the messages (load-time warnings, the probable cause of a failure)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/sim/simulator.hpp"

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

}  // namespace

SimSample make_sim_sample(int n, int m) {
  SimSample s;
  s.q = VectorQ::Zero(n);
  s.dq = VectorQ::Zero(n);
  s.qdd = VectorQ::Zero(n);
  s.x = VectorX::Zero(m);
  s.xdot = VectorX::Zero(m);
  s.xddot = VectorX::Zero(m);
  s.ref = make_reference(m);
  s.force = VectorX::Zero(m);
  s.normal = VectorX::Zero(m);
  s.tangents = MatrixXT::Zero(m, m - 1);
  s.fdist = VectorX::Zero(m);
  s.tau = VectorQ::Zero(n);
  s.ctrl.tau = VectorQ::Zero(n);
  return s;
}

Simulator::~Simulator() = default;

Simulator::Simulator(const Scenario& sc)
    : sc_(sc),
      // the simulation integrates the true arm; the controller uses the nominal one (Remark 3)
      plant_(built(sc.source, [&] { return make_robot(sc.plant_given ? sc.plant : sc.robot); })),
      nominal_(built(sc.source, [&] { return make_robot(sc.robot); })),
      surface_(built(sc.source, [&] { return make_surface(sc.surface); })),
      contact_(make_contact_model(sc.contact)),
      controller_(built(sc.source,
                        [&] {
                          return make_controller(sc.controller, nominal_,
                                                 make_force_targets(sc.force));
                        })),
      trajectory_(built(sc.source,
                        [&] {
                          return Trajectory(sc.trajectory, plant_->task_dim(), surface_.get());
                        })),
      sensors_(sc.sensor, sc.simulation.dt, plant_->task_dim(), plant_->dof(),
               sc.controller.normal, sc.controller.normal_min_force) {
  const std::string& src = sc.source;
  dt_ = sc.simulation.dt;
  n_steps_ = std::llround(sc.simulation.duration / dt_);
  control_every_ =
      sc.simulation.control_period > 0.0 ? std::llround(sc.simulation.control_period / dt_) : 0;
  if (sc.simulation.control_period > 0.0 && control_every_ < 1) control_every_ = 1;
  constraint_ = contact_->is_constraint();
  sensing_ = sc.sensor.active() || sc.controller.normal == NormalSource::kMeasuredForce;

  const int n = plant_->dof(), m = plant_->task_dim();
  st_.now = make_sim_sample(n, m);
  stage_ = make_sim_sample(n, m);
  probe_ = make_sim_sample(n, m);
  pd_ = make_data(*plant_);
  sq_ = make_surface_query(m);
  cin_ = make_control_input(*plant_);
  // compute() rather than the size constructor: the latter leaves m_info uninitialised (UBSan)
  llt_.compute(MatrixQ::Identity(n, n));
  st_.held_tau = VectorQ::Zero(n);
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
    if (d.direction == DisturbanceDirection::kFixed && static_cast<int>(d.vector.size()) != m) {
      throw ScenarioError(fmt::format("{}: disturbances[{}].direction: expected {} components, found {}",
                                      src, i, m, d.vector.size()));
    }
  }
  if (surface_->dim() != m) {
    throw ScenarioError(fmt::format(
        "{}: robot.task: expected a task of {} axes, the dimension of surface {} (3-D surfaces and "
        "tasks come with 3-D force control), found {}",
        src, surface_->dim(), sc.surface.type, m));
  }
  controller_->activate();

  // the whole reference must stay inside the arm's workspace: checked every millisecond (and at
  // the end) by inverse kinematics, before anything runs; an iterative solver starts from the
  // rest posture and then from the last solution
  VectorQ rest = VectorQ::Zero(n);
  for (int i = 0; i < n && i < static_cast<int>(sc.initial.q_rest.size()); ++i) {
    rest[i] = sc.initial.q_rest[static_cast<std::size_t>(i)];
  }
  Reference r = make_reference(m);
  VectorQ q = rest, dq = VectorQ::Zero(n);
  const double T = sc.simulation.duration;
  const long samples = std::max(1L, std::lround(T / 1e-3));
  for (long i = 0; i <= samples; ++i) {
    const double t = T * static_cast<double>(i) / static_cast<double>(samples);
    trajectory_.evaluate(t, r);
    if (!plant_->inverse_kinematics(r.x, sc.initial.elbow_positive, q)) {
      throw ScenarioError(fmt::format(
          "{}: trajectory: the reference leaves the arm's workspace at t = {:.4g} s, point {} m",
          src, t, tuple(r.x)));
    }
  }

  // start state
  if (sc.initial.at_reference) {
    trajectory_.evaluate(0.0, r);
    q = rest;
    if (!plant_->inverse_kinematics(r.x, sc.initial.elbow_positive, q)) {
      throw ScenarioError(fmt::format(
          "{}: initial.at: the reference at t = 0, {} m, is out of reach of the arm", src,
          tuple(r.x)));
    }
  } else {
    for (int i = 0; i < n; ++i) q[i] = sc.initial.q[static_cast<size_t>(i)];
    if (!sc.initial.dq.empty()) {
      for (int i = 0; i < n; ++i) dq[i] = sc.initial.dq[static_cast<size_t>(i)];
    }
  }
  start(q, dq);
}

void Simulator::start(const VectorQ& q, const VectorQ& dq) {
  const std::string& src = sc_.source;
  VectorX x0;
  plant_->forward_kinematics(q, x0);
  surface_->query(x0, sq_);
  const ContactModelType cm = contact_->type();
  if (contact_->is_constraint()) {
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
  sensors_.reset(sq_.normal);
  const Status st = evaluate_mode(0.0, q, dq, true, 0.5 * dt_, st_.now, false);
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
  const double m_m = sc_.controller.inertia;
  const double rate = std::max(std::sqrt(g.k_max / m_m), g.d_max / m_m);
  if (dt_ * rate > kSafeRatio) {
    warnings_.push_back(fmt::format(
        "{}: simulation.dt: {} s is too coarse for the impedance: dt * max(sqrt(k_m / m_m), d_m / "
        "m_m) = {:.3g}; largest safe dt {:.3g} s",
        src, dt_, dt_ * rate, kSafeRatio / rate));
  }
}

double Simulator::apparent_mass() const noexcept {
  // the mass the contact sees: the controller imposes m_m (eq. 6); the bare arm has
  // m_eff = 1 / (n^T J M^-1 J^T n); the lighter one sets the contact frequency
  RobotData d = pd_;
  plant_->compute(st_.now.q, st_.now.dq, d);
  return std::min(fuzzyforce::apparent_mass(d, st_.now.normal), sc_.controller.inertia);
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

}  // namespace fuzzyforce
