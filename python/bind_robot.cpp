// fuzzyforce.Robot, robot: an arm model (M, C dq, G, J) from a scenario or a URDF, as the CLI's
// `fuzzyforce dynamics` builds it (model/build.hpp: urdf_file_spec, make_robot).
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/sim/simulator.hpp"  // position_rows

namespace fuzzyforce::python {

namespace {

struct PyRobot {
  std::shared_ptr<const RobotModel> model;
};

// a URDF or a scenario file given by its path: the arm's spec (urdf_file_spec's message as a
// ScenarioError)
RobotSpec robot_spec_of(const std::string& source, bool links_named) {
  std::optional<RobotSpec> urdf;
  try {
    urdf = urdf_file_spec(source);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  if (!urdf) return load_scenario(source).robot;
  if (!links_named) {
    throw ScenarioError(fmt::format(
        "{}: robot: expected base= and tip= (the links the chain starts from and the tool is "
        "attached to) with a URDF file",
        source));
  }
  return *urdf;
}

PyRobot robot_py(const py::object& what, const std::optional<std::string>& base,
                 const std::optional<std::string>& tip, const std::optional<std::string>& task,
                 const std::optional<std::vector<double>>& gravity) {
  RobotSpec spec;
  std::string source;
  if (py::isinstance<PyScenario>(what)) {
    spec = what.cast<const PyScenario&>().sc.robot;
    source = what.cast<const PyScenario&>().sc.source;
  } else {
    source = py::str(what).cast<std::string>();
    spec = robot_spec_of(source, base && tip);
  }
  if (base) spec.base = *base;
  if (tip) spec.tip = *tip;
  if (task) {
    const std::vector<std::string>& names = task_names();
    std::size_t i = 0;
    while (i < names.size() && names[i] != *task) ++i;
    if (i == names.size()) {
      throw ScenarioError(
          fmt::format("task: expected one of planar, position, pose, found '{}'", *task));
    }
    spec.task = static_cast<TaskKind>(i);
  }
  if (gravity) spec.gravity = *gravity;
  try {
    return PyRobot{make_robot(spec)};
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
}

py::dict compute_py(const PyRobot& r, const py::object& q, const py::object& dq) {
  const RobotModel& m = *r.model;
  const VectorQ qv = joint_vector(q, m.dof(), "q");
  const VectorQ dqv = dq.is_none() ? VectorQ::Zero(m.dof()) : joint_vector(dq, m.dof(), "dq");
  RobotData d = make_data(m);
  m.compute(qv, dqv, d);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  m.tool_frame(qv, p, R);
  py::dict out;
  out["M"] = matrix_array(d.M);
  out["c"] = vector_array(d.c);
  out["g"] = vector_array(d.g);
  out["J"] = matrix_array(d.J);
  out["Jdot_dq"] = vector_array(d.Jdot_dq);
  out["x"] = vector_array(p);
  out["R"] = matrix_array(R);
  out["x_task"] = vector_array(d.x);
  out["xdot"] = vector_array(d.xdot);
  out["kinetic_energy"] = m.kinetic_energy(qv, dqv);
  out["potential_energy"] = m.potential_energy(qv);
  return out;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<PyRobot>(m, "Robot", "An arm model (fuzzyforce.robot).")
      .def_property_readonly("dof", [](const PyRobot& r) { return r.model->dof(); })
      .def_property_readonly("task_dim", [](const PyRobot& r) { return r.model->task_dim(); })
      .def_property_readonly("type",
                             [](const PyRobot& r) { return std::string(r.model->type_name()); })
      .def("compute", &compute_py, py::arg("q"), py::arg("dq") = py::none(),
           R"(The dynamics at (q, dq) (dq default zeros), as `fuzzyforce dynamics` prints them:

    M (dof x dof), c = C(q, dq) dq, g = G(q), J (task x dof), Jdot_dq, x and R (the tool
    frame), plus x_task (the task position, 2 rows for a planar task), xdot = J dq and the
    kinetic and potential energies. numpy float64.)")
      .def(
          "forward_kinematics",
          [](const PyRobot& r, const py::object& q) {
            VectorX x = VectorX::Zero(position_rows(r.model->task_dim()));
            r.model->forward_kinematics(joint_vector(q, r.model->dof(), "q"), x);
            return vector_array(x);
          },
          py::arg("q"), "The task position phi(q) (eq. 2), m.");

  m.def("robot", &robot_py, py::arg("source"), py::arg("base") = py::none(),
        py::arg("tip") = py::none(), py::arg("task") = py::none(), py::arg("gravity") = py::none(),
        R"(An arm model: from a Scenario, a scenario file (its robot), or a URDF file with base=
and tip= (task= planar / position / pose, default pose; gravity= default 0, 0, -9.81 for a
URDF). Returns a Robot; Robot.compute(q, dq) gives M, c, g, J, Jdot_dq.)");
}

}  // namespace fuzzyforce::python
