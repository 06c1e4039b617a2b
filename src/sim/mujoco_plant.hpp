#pragma once
// The MuJoCo plant behind the Simulator (plant.engine mujoco, docs/plants.md): it owns MuJoCo's
// model and data; the Simulator hands it the held torque (plus J^T of the disturbance) and takes
// back q, dq and the tool's contact after each step of dt. Private to ff_sim: the public side is
// sim/mujoco.hpp.

#include <memory>
#include <string>

#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/sim/spec.hpp"

struct mjModel_;
struct mjData_;

namespace fuzzyforce {

/// The compiled scene of a scenario and its MJCF text.
struct MujocoScene {
  struct ModelDeleter {
    void operator()(mjModel_* m) const noexcept;
  };
  std::unique_ptr<mjModel_, ModelDeleter> model;
  std::string xml;
  int tool_geom = -1;  ///< the tool's sphere
};

/// Compile the scenario's plant (mujoco_scene's text). Throws ScenarioError.
MujocoScene compile_mujoco_scene(const Scenario& scenario);

/// The tool's contact after a step (or a forward): the sum over MuJoCo's contacts of the tool's
/// geom.
struct MujocoContact {
  int count = 0;       ///< contacts of the tool geom
  double fn = 0.0;     ///< normal force on the tool, N (>= 0)
  double depth = 0.0;  ///< deepest penetration, m (the tool point's distance into the solid)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward normal at the deepest contact
};

class MujocoPlant {
 public:
  /// Throws ScenarioError for a scenario MuJoCo's plant cannot run.
  explicit MujocoPlant(const Scenario& scenario);
  ~MujocoPlant();
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  /// Put MuJoCo at (q, dq) with the generalized force tau applied, and run its forward dynamics
  /// there (the contact of that state). No heap.
  Status forward(const VectorQ& q, const VectorQ& dq, const VectorQ& tau) noexcept;
  /// One mj_step of dt from (q, dq) with tau held, then the forward dynamics at the new state;
  /// q, dq become MuJoCo's. kNonFinite when MuJoCo reports a bad acceleration. No heap.
  Status step(const VectorQ& tau, VectorQ& q, VectorQ& dq) noexcept;
  const MujocoContact& contact() const noexcept { return contact_; }
  const std::string& xml() const noexcept { return scene_.xml; }

 private:
  void read_contact() noexcept;
  MujocoScene scene_;
  mjData_* data_ = nullptr;
  int n_ = 0;
  MujocoContact contact_;
};

}  // namespace fuzzyforce
