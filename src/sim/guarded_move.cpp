// the task supervisor's guarded move (guarded_move.hpp)
#include "guarded_move.hpp"

namespace fuzzyforce {

GuardedMove::GuardedMove(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets)
    : TaskSpaceController(std::move(nominal), targets, 1.0) {
  zero_ = VectorX::Zero(model().task_dim());
}

Status GuardedMove::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Status st = prepare(in);
  if (st != Status::kOk) {
    out.tau.setZero();
    return st;
  }
  const int p = position_rows();
  w_.head(p) = in.a_d.head(p) + kGuardedStiffness * e().head(p) + kGuardedDamping * e_dot().head(p);
  out.s = 0.0;
  out.fuzzy_fallback = false;
  return torque_from_task_acceleration(in, zero_, 0.0, 0.0, out);
}

SupervisedLaw::SupervisedLaw(Controller& law, GuardedMove& guard, const Supervisor& sup,
                             const VectorX& hold_x, int space, const ControlInput& prototype)
    : law_(law), guard_(guard), sup_(sup), hold_x_(hold_x), space_(space), in_(prototype) {}

Status SupervisedLaw::update(const ControlInput& in, ControlOutput& out) noexcept {
  const SupervisorCommand c = sup_.command(in.t);
  in_ = in;  // fixed-size members: no allocation
  const auto n = in.normal.head(space_);
  if (c.frozen) {
    in_.x_d.head(space_) = hold_x_;
    in_.v_d.setZero();
    in_.a_d.setZero();
  } else {
    in_.x_d.head(space_) += c.offset * n;
    in_.v_d.head(space_) += c.offset_rate * n;
  }
  if (!c.law) return guard_.update(in_, out);
  law_.set_force_target(c.f_d);
  return law_.update(in_, out);
}

}  // namespace fuzzyforce
