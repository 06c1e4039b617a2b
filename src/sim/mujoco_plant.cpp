// The MuJoCo plant's run-time side: state in, mj_step over dt with the torque held, the tool's
// contact out (mujoco_plant.hpp). No heap after construction: MuJoCo works in mjData's arena.
#include "mujoco_plant.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "fuzzyforce/core/error.hpp"

namespace fuzzyforce {

MujocoPlant::MujocoPlant(const Scenario& sc) : scene_(compile_mujoco_scene(sc)) {
  const mjModel* m = scene_.model.get();
  data_ = mj_makeData(m);
  if (data_ == nullptr) {
    throw ScenarioError(fmt::format("{}: plant.engine: mujoco: mj_makeData failed", sc.source));
  }
  n_ = m->nv;
}

MujocoPlant::~MujocoPlant() {
  if (data_) mj_deleteData(data_);
}

Status MujocoPlant::forward(const VectorQ& q, const VectorQ& dq, const VectorQ& tau) noexcept {
  const mjModel* m = scene_.model.get();
  for (int i = 0; i < n_; ++i) {
    data_->qpos[i] = q[i];
    data_->qvel[i] = dq[i];
    data_->qfrc_applied[i] = tau[i];
  }
  mj_forward(m, data_);
  read_contact();
  return Status::kOk;
}

Status MujocoPlant::step(const VectorQ& tau, VectorQ& q, VectorQ& dq) noexcept {
  const mjModel* m = scene_.model.get();
  // the state is the caller's (a restored snapshot, say): MuJoCo starts from it
  for (int i = 0; i < n_; ++i) {
    data_->qpos[i] = q[i];
    data_->qvel[i] = dq[i];
    data_->qfrc_applied[i] = tau[i];
  }
  const int bad = data_->warning[mjWARN_BADQACC].number;
  mj_step(m, data_);
  // MuJoCo resets a state whose acceleration is not finite and says so in a warning
  if (data_->warning[mjWARN_BADQACC].number != bad) return Status::kNonFinite;
  mj_forward(m, data_);
  for (int i = 0; i < n_; ++i) {
    q[i] = data_->qpos[i];
    dq[i] = data_->qvel[i];
  }
  read_contact();
  return Status::kOk;
}

void MujocoPlant::read_contact() noexcept {
  const mjModel* m = scene_.model.get();
  contact_.count = 0;
  contact_.fn = 0.0;
  contact_.depth = 0.0;
  contact_.normal.setZero();
  mjtNum f[6];
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const bool first = c.geom1 == scene_.tool_geom;
    if (!first && c.geom2 != scene_.tool_geom) continue;
    // the contact frame's normal points from geom1 to geom2; f[0] >= 0 pushes them apart
    mj_contactForce(m, data_, i, f);
    const Eigen::Vector3d n(c.frame[0], c.frame[1], c.frame[2]);
    contact_.fn += f[0];
    if (contact_.count == 0 || -c.dist > contact_.depth) {
      contact_.depth = -c.dist;
      contact_.normal = first ? Eigen::Vector3d(-n) : n;
    }
    ++contact_.count;
  }
}

}  // namespace fuzzyforce
