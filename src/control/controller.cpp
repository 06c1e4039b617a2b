#include "fuzzyforce/control/controller.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fuzzyforce/core/fixed_size.hpp"

namespace fuzzyforce {

namespace {

void require_positive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw std::invalid_argument(std::string(what) + ": expected a finite number > 0, got " +
                                std::to_string(v));
  }
}

void require_non_negative(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0.0)) {
    throw std::invalid_argument(std::string(what) + ": expected a finite number >= 0, got " +
                                std::to_string(v));
  }
}

// below: N joints and M task rows, fixed (the planar 2-link arm, 2 x 2) or kAnySize (the
// run-time sizes), one code for both (core/fixed_size.hpp)

template <int N, int M>
bool all_finite(const ControlInput& in) noexcept {
  return std::isfinite(in.t) && sized<N>(in.q).allFinite() && sized<N>(in.dq).allFinite() &&
         sized<M>(in.force).allFinite() && sized<M>(in.normal).allFinite() &&
         sized<M>(in.x_d).allFinite() && sized<M>(in.v_d).allFinite() &&
         sized<M>(in.a_d).allFinite();
}

// e = r_d - r on the position rows (a pose's angular rows are set apart), e_dot = v_d - J dq
template <int M>
void task_errors(const ControlInput& in, const RobotData& d, int position_rows, VectorX& e,
                 VectorX& e_dot) noexcept {
  e.template head<M>(position_rows) = in.x_d.template head<M>(position_rows) - sized<M>(d.x);
  sized<M>(e_dot) = sized<M>(in.v_d) - sized<M>(d.xdot);
}

// w = r_ddot_d + m_m^-1 (d_m e_dot + k_m e + f - f_d), f_d = f_dm n (eq. 7, 8)
template <int M>
void impedance_acceleration(const ControlInput& in, const VectorX& e, const VectorX& e_dot,
                            const VectorX& f, double f_dm, double d_m, double k_m, double m_m,
                            VectorX& w) noexcept {
  sized<M>(w) =
      sized<M>(in.a_d) +
      (d_m * sized<M>(e_dot) + k_m * sized<M>(e) + sized<M>(f) - f_dm * sized<M>(in.normal)) / m_m;
}

// tau = J^T [M_r w + C_r r_dot + G_r - f_sub] for N joints and M task rows (kAnySize: the
// run-time sizes; 2 x 2, the planar arm, with fixed-size products)
template <int N, int M>
void task_torque(const RobotData& d, const TaskSpaceData& ts, const VectorX& w,
                 const VectorX& f_sub, VectorQ& tau) noexcept {
  SizedVector<M, kMaxTask> task = sized<M, M>(ts.Mr) * sized<M>(w);
  task += sized<M>(ts.Cr_rdot) + sized<M>(ts.Gr) - sized<M>(f_sub);
  tau.resize(d.J.cols());
  sized<N>(tau).noalias() = sized<M, N>(d.J).transpose() * task;
}

}  // namespace

ControlInput make_control_input(const RobotModel& model) {
  ControlInput in;
  in.q = VectorQ::Zero(model.dof());
  in.dq = VectorQ::Zero(model.dof());
  in.force = VectorX::Zero(model.task_dim());
  in.normal = VectorX::Zero(model.task_dim());
  in.x_d = VectorX::Zero(model.task_dim());
  in.v_d = VectorX::Zero(model.task_dim());
  in.a_d = VectorX::Zero(model.task_dim());
  return in;
}

ControlOutput make_control_output(const RobotModel& model) {
  ControlOutput out;
  out.tau = VectorQ::Zero(model.dof());
  return out;
}

TaskSpaceController::TaskSpaceController(std::shared_ptr<const RobotModel> nominal,
                                         const ForceTargets& targets, double m_m)
    : model_(std::move(nominal)), targets_(targets), m_m_(m_m) {
  if (model_ == nullptr) throw std::invalid_argument("controller: expected a model, got none");
  const RobotModel& model = *model_;
  if (model.task_dim() > model.dof()) {
    throw std::invalid_argument(
        "controller: eq. 7 needs at least as many joints as task rows, got dof " +
        std::to_string(model.dof()) + " and task_dim " + std::to_string(model.task_dim()));
  }
  require_positive(m_m, "controller.inertia (m_m)");
  require_non_negative(targets.f_min, "force.min");
  require_positive(targets.f_max, "force.max");
  if (!(targets.f_max > targets.f_min)) {
    throw std::invalid_argument("force: expected max > min, got max " +
                                std::to_string(targets.f_max) + " and min " +
                                std::to_string(targets.f_min));
  }
  if (!std::isfinite(targets.f_dm)) throw std::invalid_argument("force.desired: expected finite");
  data_ = make_data(model);
  ts_ = make_task_space_data(model);
  e_ = VectorX::Zero(model.task_dim());
  e_dot_ = VectorX::Zero(model.task_dim());
  w_ = VectorX::Zero(model.task_dim());
  position_rows_ = model.task_dim() == 6 ? 3 : model.task_dim();
  planar_2x2_ = model.dof() == 2 && model.task_dim() == 2;
  q_rest_ = VectorQ::Zero(model.dof());
  tau0_ = VectorQ::Zero(model.dof());
  tau_null_ = VectorQ::Zero(model.dof());
}

void TaskSpaceController::set_null_space(double stiffness, double damping,
                                         const std::vector<double>& q_rest) {
  require_non_negative(stiffness, "controller.null_space.stiffness");
  require_non_negative(damping, "controller.null_space.damping");
  if (!q_rest.empty() && static_cast<int>(q_rest.size()) != dof()) {
    throw std::invalid_argument("initial.q_rest: expected " + std::to_string(dof()) +
                                " values, got " + std::to_string(q_rest.size()));
  }
  kn_ = stiffness;
  dn_ = damping;
  for (int i = 0; i < dof(); ++i) {
    q_rest_[i] = q_rest.empty() ? 0.0 : q_rest[static_cast<std::size_t>(i)];
  }
}

void TaskSpaceController::set_payload_compensation(double mass, const Eigen::Vector3d& com,
                                                   const Eigen::Vector3d& gravity) {
  require_non_negative(mass, "robot.payload.mass");
  if (mass > 0.0 && position_rows_ != 3) {
    throw std::invalid_argument(
        "controller.payload_compensation: expected a spatial task (position or pose), got a "
        "planar one");
  }
  payload_mass_ = mass;
  payload_com_ = com;
  gravity_ = gravity;
  f_comp_ = VectorX::Zero(e_.size());
}

void TaskSpaceController::set_orientation(double stiffness, double damping) {
  require_non_negative(stiffness, "controller.orientation.stiffness");
  require_non_negative(damping, "controller.orientation.damping");
  ko_ = stiffness;
  do_ = damping;
}

void TaskSpaceController::set_singularity_handling(double w_min, double mu_max) {
  require_non_negative(w_min, "controller.singular_threshold");
  require_non_negative(mu_max, "controller.singular_damping");
  w_min_ = w_min;
  mu_max_ = mu_max;
}

Status TaskSpaceController::prepare(const ControlInput& in) noexcept {
  if (!(planar_2x2_ ? all_finite<2, 2>(in) : all_finite<kAnySize, kAnySize>(in))) {
    return Status::kNonFinite;
  }
  if (in.model_data != nullptr) {
    data_at_ = in.model_data;
  } else {
    model_->compute(in.q, in.dq, data_);
    data_at_ = &data_;
  }
  const RobotData& d = *data_at_;
  const Status st = compute_task_space(d, ts_, w_min_, mu_max_,
                                       in.model_data != nullptr ? in.mass_factor : nullptr);
  if (st != Status::kOk) return st;
  if (payload_mass_ > 0.0) {
    // the nominal payload's weight m g at its centre c, and its moment about the tool point
    const Eigen::Vector3d w = payload_mass_ * gravity_;
    f_comp_ = in.force;
    f_comp_.head<3>() -= w;
    if (f_comp_.size() == 6) f_comp_.tail<3>() -= (d.R * payload_com_).cross(w);
  }
  if (planar_2x2_) {
    task_errors<2>(in, d, position_rows_, e_, e_dot_);
  } else {
    task_errors<kAnySize>(in, d, position_rows_, e_, e_dot_);
  }
  if (position_rows_ == e_.size()) return Status::kOk;
  // a pose: the angular rows from the rotation vector of R_d R^T
  const Eigen::AngleAxisd err(in.R_d * d.R.transpose());
  rot_err_ = err.angle();
  e_.tail<3>() = err.angle() * err.axis();
  if (!e_.allFinite()) return Status::kNonFinite;
  return Status::kOk;
}

Status TaskSpaceController::torque(const ControlInput& in, double d_m, double k_m,
                                   ControlOutput& out) noexcept {
  const VectorX& f = force(in);
  if (planar_2x2_) {
    impedance_acceleration<2>(in, e_, e_dot_, f, targets_.f_dm, d_m, k_m, m_m_, w_);
  } else {
    impedance_acceleration<kAnySize>(in, e_, e_dot_, f, targets_.f_dm, d_m, k_m, m_m_, w_);
  }
  return torque_from_task_acceleration(in, f, d_m, k_m, out);
}

Status TaskSpaceController::torque_from_task_acceleration(const ControlInput& in,
                                                          const VectorX& f_sub, double d_m,
                                                          double k_m, ControlOutput& out) noexcept {
  return planar_2x2_ ? torque_sized<2, 2>(in, f_sub, d_m, k_m, out)
                     : torque_sized<kAnySize, kAnySize>(in, f_sub, d_m, k_m, out);
}

template <int N, int M>
Status TaskSpaceController::torque_sized(const ControlInput& in, const VectorX& f_sub, double d_m,
                                         double k_m, ControlOutput& out) noexcept {
  if (position_rows_ != w_.size()) {
    // orientation impedance on the angular rows of a pose
    w_.tail<3>() = in.a_d.tail<3>() + ko_ * e_.tail<3>() + do_ * e_dot_.tail<3>();
  }
  const RobotData& d = data();
  task_torque<N, M>(d, ts_, w_, f_sub, out.tau);
  if (ts_.operational) {
    // a redundant arm: tau_0 = C dq + G - k (q - q_rest) - d dq, projected by N^T
    tau0_ = d.c + d.g - kn_ * (in.q - q_rest_) - dn_ * in.dq;
    null_space_torque(d, ts_, tau0_, tau_null_);
    out.tau += tau_null_;
  }
  out.d_m = d_m;
  out.k_m = k_m;
  out.f_m = sized<M>(in.normal).dot(sized<M>(force(in)));
  out.damped_inverse = ts_.damped;
  out.rot_err = rot_err_;
  if (!sized<N>(out.tau).allFinite()) {
    out.tau.setZero();
    return Status::kNonFinite;
  }
  return Status::kOk;
}

ImpedanceController::ImpedanceController(std::shared_ptr<const RobotModel> nominal,
                                         const ForceTargets& targets, double m_m, double d_m,
                                         double k_m)
    : TaskSpaceController(std::move(nominal), targets, m_m), d_m_(d_m), k_m_(k_m) {
  require_non_negative(d_m, "controller.damping (d_m)");
  require_non_negative(k_m, "controller.stiffness (k_m)");
}

Status ImpedanceController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  out.s = 0.0;
  out.fuzzy_fallback = false;
  return torque(in, d_m_, k_m_, out);
}

}  // namespace fuzzyforce
