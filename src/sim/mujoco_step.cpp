// The Simulator's step on the MuJoCo plant (plant.engine mujoco): the controller's held torque
// and the disturbance go in as MuJoCo's applied generalized force, MuJoCo's state and the tool's
// contact come out; everything else of the step (sensing, control, supervisor, checks) is the
// same code as on our engine (simulator.cpp).
#include "fuzzyforce/sim/simulator.hpp"
#include "mujoco_plant.hpp"

namespace fuzzyforce {

Status Simulator::mujoco_step(VectorQ& q, VectorQ& dq) noexcept {
  // held over the step: the torque of the last control instant and J^T f_dist with the pulse of
  // the step's midpoint (the evaluation at the step's start computed both, and J, at this state)
  mujoco_tau_ = st_.held_tau;
  mujoco_tau_.noalias() += pd_.J.transpose() * st_.now.fdist;
  return mujoco_->step(mujoco_tau_, q, dq);
}

double Simulator::mujoco_contact(SimSample& out) const noexcept {
  // MuJoCo's contact at its current state (the evaluation's q, dq): its penetration and normal
  // replace our surface's where the tool touches; elsewhere the surface query's stay (the same
  // geometry: the workpiece geom is the surface offset by the tool's radius)
  const MujocoContact& c = mujoco_->contact();
  if (c.count > 0) {
    out.delta = c.depth;
    out.normal.head(space_) = c.normal.head(space_);
  }
  return c.fn;
}

}  // namespace fuzzyforce
