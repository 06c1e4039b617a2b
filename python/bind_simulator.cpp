// fuzzyforce.ControlInput, State, Simulator: the library's Simulator stepped from Python, with
// the scenario's controller or one written in Python.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce::python {

namespace {

/// The state at one instant, copied out of the simulator.
struct PyState {
  double t = 0.0, fn = 0.0, delta = 0.0;
  long step = 0;
  bool contact = false, saturated = false;
  std::string phase;  ///< the task supervisor's phase name ("none" without phases and safety)
  Array q, dq, x, xdot, force, normal, tau, x_d;
};

PyState state_of(const Simulator& s) {
  const SimSample& a = s.sample();
  PyState st;
  st.t = a.t;
  st.fn = a.fn;
  st.delta = a.delta;
  st.step = s.step_index();
  st.contact = a.fn > 0.0;
  st.saturated = a.saturated;
  st.phase = std::string(kPhaseNames[static_cast<std::size_t>(a.phase)]);
  st.q = vector_array(a.q);
  st.dq = vector_array(a.dq);
  st.x = vector_array(a.x);
  st.xdot = vector_array(a.xdot);
  st.force = vector_array(a.force);
  st.normal = vector_array(a.normal);
  st.tau = vector_array(a.tau);
  st.x_d = vector_array(a.ref.x);
  return st;
}

/// A steppable simulation of one scenario, with the scenario's controller or a Python one.
class PySimulator {
 public:
  PySimulator(const py::object& scenario, const py::object& controller, const py::object& set)
      : p_(scenario_of(scenario, set)), controller_obj_(controller) {
    std::unique_ptr<Controller> c = controller_of(controller, p_.sc, slot_);
    try {
      sim_ = std::make_unique<Simulator>(p_.sc, std::move(c));
    } catch (...) {
      if (slot_) slot_->rethrow();
      throw;
    }
    if (slot_) slot_->rethrow();
    start_ = sim_->snapshot();
    reset_metrics();
  }

  void step() {
    Status st;
    {
      py::gil_scoped_release nogil;
      st = sim_->step();
      if (st == Status::kOk) acc_->add(sim_->sample(), sim_->dt());
    }
    check(st);
  }

  void run(const std::optional<double>& until) {
    const long n =
        until ? std::min(sim_->total_steps(), static_cast<long>(std::llround(*until / sim_->dt())))
              : sim_->total_steps();
    Status st = Status::kOk;
    {
      py::gil_scoped_release nogil;
      st = step_until(*sim_, n, acc_.get());
    }
    check(st);
  }

  void reset() {
    // the simulator and a built-in controller's state (the snapshot holds both); a Python
    // controller's own state through its reset()
    sim_->restore(start_);
    reset_metrics();
    failed_ = false;
    if (slot_) {
      slot_->error.reset();
      if (py::hasattr(controller_obj_, "reset")) controller_obj_.attr("reset")();
    }
  }

  PyState state() const { return state_of(*sim_); }
  const Simulator& sim() const { return *sim_; }
  const PyScenario& scenario() const { return p_; }
  long calls() const { return slot_ ? slot_->calls : 0; }
  /// The metrics of the steps so far, as run()'s (metrics.json's keys; wall_time_s 0), with the
  /// task supervisor's status.
  py::dict metrics() const {
    Metrics m = acc_->finish(sim_->step_index(), 0.0);
    add_supervisor_outcome(*sim_, m);
    return metrics_dict(m);
  }

 private:
  void reset_metrics() {
    double t_dist = std::numeric_limits<double>::infinity();
    for (const auto& d : p_.sc.disturbances) t_dist = std::min(t_dist, d.start);
    acc_ = std::make_unique<MetricsAccumulator>(p_.sc.metrics.from, p_.sc.force.desired,
                                                p_.sc.force.max, t_dist);
    acc_->set_links(sim_->plant(), sim_->surface());  // as run_scenario's
    acc_->add(sim_->sample(), 0.0);
  }
  void check(Status st) {
    if (slot_) slot_->rethrow();
    if (st != Status::kOk) {
      failed_ = true;
      throw SimulationError(sim_->failure().empty() ? std::string(to_string(st)) : sim_->failure());
    }
  }
  PyScenario p_;
  py::object controller_obj_;
  std::shared_ptr<PythonControllerSlot> slot_;
  std::unique_ptr<Simulator> sim_;
  Simulator::Snapshot start_;
  std::unique_ptr<MetricsAccumulator> acc_;
  bool failed_ = false;
};

}  // namespace

void bind_simulator(py::module_& m) {
  py::class_<PyControlInput>(m, "ControlInput",
                             R"(What a controller reads at one update (copies, numpy float64).

    t: s; q, dq: measured joints (dof); force: measured contact force on the robot (task rows,
    N); normal: outward unit surface normal; x_d, v_d, a_d: reference position, velocity,
    acceleration; R_d: desired tool rotation (pose tasks); f_d: the desired normal force now, N
    (force.desired, or under a task supervisor its ramp's value).)")
      .def_property_readonly("f_d", [](const PyControlInput& c) { return c.f_d; })
      .def_property_readonly("t", [](const PyControlInput& c) { return c.in.t; })
      .def_property_readonly("q", [](const PyControlInput& c) { return vector_array(c.in.q); })
      .def_property_readonly("dq", [](const PyControlInput& c) { return vector_array(c.in.dq); })
      .def_property_readonly("force",
                             [](const PyControlInput& c) { return vector_array(c.in.force); })
      .def_property_readonly("normal",
                             [](const PyControlInput& c) { return vector_array(c.in.normal); })
      .def_property_readonly("x_d", [](const PyControlInput& c) { return vector_array(c.in.x_d); })
      .def_property_readonly("v_d", [](const PyControlInput& c) { return vector_array(c.in.v_d); })
      .def_property_readonly("a_d", [](const PyControlInput& c) { return vector_array(c.in.a_d); })
      .def_property_readonly("R_d", [](const PyControlInput& c) { return matrix_array(c.in.R_d); });

  py::class_<PyState>(m, "State", "The simulation state at one instant (copies).")
      .def_readonly("t", &PyState::t, "s")
      .def_readonly("step", &PyState::step, "steps done")
      .def_readonly("q", &PyState::q, "joint positions (dof), rad or m")
      .def_readonly("dq", &PyState::dq, "joint velocities (dof)")
      .def_readonly("x", &PyState::x, "tool position (position rows of the task), m")
      .def_readonly("xdot", &PyState::xdot, "task velocity J dq (task rows)")
      .def_readonly("x_d", &PyState::x_d, "reference position, m")
      .def_readonly("force", &PyState::force, "contact force on the robot (task rows), N")
      .def_readonly("fn", &PyState::fn, "signed normal force along the outward normal, N")
      .def_readonly("normal", &PyState::normal, "outward surface normal")
      .def_readonly("contact", &PyState::contact, "fn > 0")
      .def_readonly("delta", &PyState::delta, "signed distance into the solid, m")
      .def_readonly("tau", &PyState::tau, "applied joint torques, N m")
      .def_readonly("saturated", &PyState::saturated, "a torque limit clipped the controller")
      .def_readonly("phase", &PyState::phase,
                    "the task supervisor's phase: none (no phases, safety), approach, ramp, "
                    "track, brake, retract, hold or stop")
      .def("__repr__", [](const PyState& s) {
        return fmt::format("<fuzzyforce.State t={:.6g} fn={:.6g} contact={}>", s.t, s.fn,
                           s.contact);
      });

  py::class_<PySimulator>(m, "Simulator", R"(A steppable simulation of one scenario.

    Simulator(scenario, controller=None, set=None)

scenario: a Scenario or a path; controller: None for the scenario's own controller, or a
Python callable f(ControlInput) -> tau (a numpy array of dof joint torques, N m), called at the
control period inside the real simulator (same plant, contact, sensors, actuator limits,
disturbances) exactly where the built-in controller would be: with continuous control
(simulation.control_period 0) at every integrator stage, so f must be a function of its input
(keep state in an optional f.advance(dt), called once per control period before the updates,
and reset it in an optional f.reset()). An exception in f stops the run and is re-raised.)")
      .def(py::init<const py::object&, const py::object&, const py::object&>(), py::arg("scenario"),
           py::arg("controller") = py::none(), py::arg("set") = py::none())
      .def("step", &PySimulator::step,
           "Advance one dt. Raises SimulationError when the step fails numerically.")
      .def("run", &PySimulator::run, py::arg("until") = py::none(),
           "Step until time `until` (s; default the scenario's end), GIL released (a Python "
           "controller re-takes it).")
      .def("reset", &PySimulator::reset, "Back to the start state (and the controller's reset).")
      .def_property_readonly("state", &PySimulator::state, "The State now.")
      .def_property_readonly(
          "t", [](const PySimulator& s) { return s.sim().time(); }, "s")
      .def_property_readonly(
          "dt", [](const PySimulator& s) { return s.sim().dt(); }, "s")
      .def_property_readonly(
          "steps", [](const PySimulator& s) { return s.sim().step_index(); }, "steps done")
      .def_property_readonly("total_steps",
                             [](const PySimulator& s) { return s.sim().total_steps(); })
      .def_property_readonly(
          "done",
          [](const PySimulator& s) { return s.sim().step_index() >= s.sim().total_steps(); })
      .def_property_readonly("controller_calls", &PySimulator::calls,
                             "How often a Python controller was called.")
      .def_property_readonly("warnings", [](const PySimulator& s) { return s.sim().warnings(); })
      .def_property_readonly(
          "phase",
          [](const PySimulator& s) {
            return std::string(kPhaseNames[static_cast<std::size_t>(s.sim().sample().phase)]);
          },
          "The task supervisor's phase now (State.phase).")
      .def_property_readonly(
          "status",
          [](const PySimulator& s) {
            const Supervisor* sup = s.sim().supervisor();
            return std::string(sup ? sup->status() : "ok");
          },
          "'ok', 'safety_stop' or 'no_contact': how the task supervisor has ended the task so far")
      .def_property_readonly(
          "safety_stop_reason",
          [](const PySimulator& s) {
            const Supervisor* sup = s.sim().supervisor();
            return sup && sup->state().outcome == TaskOutcome::kSafetyStop ? sup->reason()
                                                                             : std::string();
          },
          "The limit, its value, its bound and the time ('' unless safety_stop).")
      .def_property_readonly(
          "reapproaches",
          [](const PySimulator& s) {
            const Supervisor* sup = s.sim().supervisor();
            return sup ? sup->state().reapproaches : 0L;
          },
          "Approaches after a loss so far.")
      .def_property_readonly("metrics", &PySimulator::metrics,
                             "dict of the metrics so far, as Result.metrics (docs/outputs.md: "
                             "first_contact_s, first_contact_peak_N, reapproaches, phase_s with "
                             "phases)")
      .def_property_readonly("scenario", &PySimulator::scenario);
}

}  // namespace fuzzyforce::python
