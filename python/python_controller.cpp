// A Controller whose update calls a Python callable f(ControlInput) -> tau: what run(...,
// controller=f) and Simulator(..., controller=f) put where the scenario's controller would be.
#include <exception>
#include <limits>
#include <string>

#include "bindings.hpp"
#include "fuzzyforce/model/build.hpp"

namespace fuzzyforce::python {

namespace {

/// A Controller whose update() calls a Python callable f(ControlInput) -> tau with the GIL
/// re-taken. An exception in Python is kept in the slot (and re-raised by whoever ran the
/// simulation) and the update returns kNonFinite, which stops the run. Unlike the built-in
/// controllers its update allocates (the Python call does).
class PythonController final : public Controller {
 public:
  PythonController(py::object f, int dof, double f_d, std::shared_ptr<PythonControllerSlot> slot)
      : f_(std::move(f)), f_d0_(f_d), f_d_(f_d), dof_(dof), slot_(std::move(slot)) {
    if (py::hasattr(f_, "advance")) advance_ = f_.attr("advance");
    if (py::hasattr(f_, "reset")) reset_ = f_.attr("reset");
  }
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    f_ = py::object();
    advance_ = py::object();
    reset_ = py::object();
  }

  void activate() noexcept override {
    f_d_ = f_d0_;
    if (!reset_ || slot_->error) return;
    py::gil_scoped_acquire gil;
    try {
      reset_();
    } catch (py::error_already_set& e) {
      keep(e);
    }
  }
  void advance(double dt) noexcept override {
    if (!advance_ || slot_->error) return;
    py::gil_scoped_acquire gil;
    try {
      advance_(dt);
    } catch (py::error_already_set& e) {
      keep(e);
    }
  }
  /// the task supervisor's ramp: the callable reads it as ControlInput.f_d
  void set_force_target(double f_dm) noexcept override { f_d_ = f_dm; }
  Status update(const ControlInput& in, ControlOutput& out) noexcept override {
    out.tau.setZero();
    if (slot_->error) return Status::kNonFinite;
    py::gil_scoped_acquire gil;
    try {
      ++slot_->calls;
      const py::object r = f_(PyControlInput{in, f_d_});
      const Array a = Array::ensure(r);
      if (!a || a.ndim() != 1 || a.shape(0) != dof_) {
        PyErr_Clear();  // Array::ensure's own conversion error, if any
        fail(fmt::format("expected it to return {} joint torques (N m), found {}", dof_,
                         py::str(py::repr(r)).cast<std::string>()),
             in);
      }
      const auto v = a.unchecked<1>();
      for (int i = 0; i < dof_; ++i) out.tau[i] = v(i);
      out.d_m = out.k_m = out.s = 0.0;
      out.f_m = in.force.size() == in.normal.size() ? in.normal.dot(in.force) : 0.0;
      if (!out.tau.allFinite()) {
        fail(fmt::format("returned a torque that is not finite, {}", vec(out.tau)), in);
      }
      return Status::kOk;
    } catch (py::error_already_set& e) {
      // the callable's own exception keeps its type and message; a note says when and on what
      if (!own_error_ && !slot_->error) {
        add_note(e, fmt::format("raised by the Python controller {}", given(in)));
      }
      own_error_ = false;
      keep(e);
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
      py::error_already_set kept;
      keep(kept);
    }
    out.tau.setZero();
    return Status::kNonFinite;
  }
  const char* type_name() const noexcept override { return "python"; }
  GainRange gain_range() const noexcept override {
    // nothing known about the law: no impedance warning; the contact sees the arm's own mass
    const double inf = std::numeric_limits<double>::infinity();
    return {0.0, 0.0, inf, inf};
  }

 private:
  /// "[a, b, ...]" of a vector (joints or a wrench), 6 significant digits
  template <class Vector>
  static std::string vec(const Vector& v) {
    std::string out = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) out += fmt::format("{}{:.6g}", i ? ", " : "", v[i]);
    return out + "]";
  }
  /// "at t = ... s, given q = [...] rad, dq = [...] rad/s, force = [...] N"
  static std::string given(const ControlInput& in) {
    return fmt::format("at t = {:.6g} s, given q = {} rad, dq = {} rad/s, force = {} N", in.t,
                       vec(in.q), vec(in.dq), vec(in.force));
  }
  /// Raises the controller's ValueError `controller: WHAT at t = ..., given ...` (kept in the
  /// slot by the catch in update, and re-raised by whoever ran the simulation).
  [[noreturn]] void fail(const std::string& what, const ControlInput& in) {
    own_error_ = true;
    const std::string message = fmt::format("controller: {} {}", what, given(in));
    PyErr_SetString(PyExc_ValueError, message.c_str());
    throw py::error_already_set();
  }
  /// Python 3.11's BaseException.add_note; older interpreters keep the exception as it is.
  static void add_note(py::error_already_set& e, const std::string& note) noexcept {
    try {
      const py::object value = e.value();
      if (py::hasattr(value, "add_note")) value.attr("add_note")(note);
    } catch (...) {
      PyErr_Clear();  // the note is a help; the exception itself is what is re-raised
    }
  }
  void keep(py::error_already_set& e) noexcept {
    if (!slot_->error) slot_->error.emplace(std::move(e));
  }
  py::object f_, advance_, reset_;
  double f_d0_, f_d_;  ///< force.desired; the target now
  bool own_error_ = false;  ///< the exception in flight is fail()'s (its message says when)
  int dof_;
  std::shared_ptr<PythonControllerSlot> slot_;
};

}  // namespace

void PythonControllerSlot::rethrow() {
  if (!error) return;
  py::error_already_set e = std::move(*error);
  error.reset();
  throw e;
}

std::unique_ptr<Controller> controller_of(const py::object& controller, const Scenario& sc,
                                          std::shared_ptr<PythonControllerSlot>& slot) {
  slot.reset();
  if (controller.is_none()) return nullptr;
  if (!PyCallable_Check(controller.ptr())) {
    throw py::type_error("controller: expected None or a callable f(ControlInput) -> tau");
  }
  const int dof = make_robot(sc.robot)->dof();
  slot = std::make_shared<PythonControllerSlot>();
  return std::make_unique<PythonController>(controller, dof, sc.force.desired, slot);
}

}  // namespace fuzzyforce::python
