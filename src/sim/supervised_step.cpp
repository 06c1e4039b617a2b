// the simulator's side of the task supervisor (sim/supervisor.hpp): its parts built from the
// scenario, the law and its input at each stage, the observation at each control instant
#include <fmt/format.h>

#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "guarded_move.hpp"

namespace fuzzyforce {

void Simulator::setup_supervisor(const std::optional<NominalPayload>& payload) {
  if (!sc_.phases.enabled && !sc_.safety.enabled()) return;
  sup_ = std::make_unique<Supervisor>(sc_.phases, sc_.safety, sc_.force.desired);
  guard_ = std::make_unique<GuardedMove>(nominal_, make_force_targets(sc_.force));
  configure_task_space(*guard_, sc_.controller, sc_.initial.q_rest, payload);
  guard_->activate();
  law_box_ = std::make_unique<SupervisedLaw>(*controller_, *guard_, *sup_, st_.hold_x, space_, cin_);
  law_ = law_box_.get();
  // the supervisor's measured normal force is the law's: without the weight it removes
  if (payload && sc_.controller.payload_compensation) payload_w_ = payload->mass * payload->gravity;
  st_.hold_x = VectorX::Zero(space_);
}

void Simulator::begin_supervisor(const VectorX& x0) {
  // the first approach starts at the start pose's height over the reference at t = 0
  if (!sup_) return;
  Reference r0 = make_reference(space_);
  trajectory_.evaluate(0.0, r0);
  SupervisorObservation o;
  o.offset = sq_.normal.dot(x0 - r0.x);
  o.gap = -sq_.distance;
  sup_->begin(o);
  st_.hold_x = x0;
  st_.now.phase = static_cast<int>(sup_->phase());
}

SupervisorObservation Simulator::observation(const SimSample& s) const noexcept {
  // what the controller measured at this instant (cin_ holds its last input), the pose from the
  // state
  SupervisorObservation o;
  o.t = s.t;
  const auto n = s.normal.head(space_);
  VectorX f = cin_.force.head(space_);
  if (space_ == 3) f -= payload_w_;
  o.fn = cin_.normal.head(space_).dot(f);
  o.offset = n.dot(s.x - s.ref.x);
  o.gap = -s.delta;
  o.vn = n.dot(s.xdot.head(space_));
  o.speed = s.xdot.head(space_).norm();
  return o;
}

Status Simulator::supervise_step(double t1, double t_dist) noexcept {
  const unsigned ev = sup_->observe(observation(st_.now));
  if (ev & kSaveLaw) controller_->save(st_.held_law);
  if (ev & kRestoreLaw) controller_->load(st_.held_law);
  st_.now.phase = static_cast<int>(sup_->phase());
  if (!(ev & kPhaseChanged)) return Status::kOk;
  st_.hold_x = st_.now.x;
  // the new phase's law from this instant on: the held torque is its
  const Status st = evaluate_mode(t1, end_q_, end_dq_, true, t_dist, st_.now, false);
  st_.now.phase = static_cast<int>(sup_->phase());
  return st;
}

}  // namespace fuzzyforce
