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

}  // namespace fuzzyforce
