#pragma once
/// \file sensing.hpp
/// What the controller measures (paper Remarks 2-3, docs/robustness.md): the contact force
/// through a sensor pipeline (transport delay, bias and its drift, white Gaussian noise,
/// saturation at the range, first-order low-pass, in that order) over a wrench of any size,
/// noisy joint positions and velocities (optionally through an encoder, whose velocity is the
/// difference of its quantised positions over one control period, then a transport delay, the
/// noise and a first-order low-pass), and the contact normal estimated from the measured force.
/// Sampled once per step, at the step boundary, and held over the step.
///
/// Configure (the constructor) allocates the delay line; sample() allocates nothing and never
/// throws. Everything that evolves is in State (plus the delay line), so a run can be saved and
/// continued.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include "fuzzyforce/control/factory.hpp"
#include "fuzzyforce/control/spec.hpp"
#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/sim/spec.hpp"

namespace fuzzyforce {

class Sensors {
 public:
  /// \param[in] spec the imperfections; \param[in] dt the step, s; \param[in] wrench_size
  /// components of the measured force; \param[in] dof joints; \param[in] normal where the
  /// controller takes its normal from, with `normal_min_force` (N) below which the estimate
  /// is kept.
  /// \param[in] control_steps the control period in steps (1: continuous control), over which
  /// an encoder's velocity is differenced.
  Sensors(const SensorSpec& spec, double dt, int wrench_size, int dof, NormalSource normal,
          double normal_min_force, long control_steps = 1);

  /// Everything that evolves, fixed-size.
  struct State {
    std::mt19937_64 rng;  ///< the noise, seeded with sensor.seed
    /// the Gaussian draws: part of the state, since it caches every second value it makes
    std::normal_distribution<double> gauss{0.0, 1.0};
    std::size_t delay_head = 0;
    VectorW filtered, measured;
    VectorX normal;  ///< the normal estimate (measured_force)
    VectorQ q_noise, dq_noise;
    long samples = 0;  ///< boundary samples taken (the drift's clock: samples * dt)
    // the sampled joint signals (SensorSpec::joints_sampled)
    std::size_t q_head = 0, dq_head = 0;  ///< heads of the encoder's and the velocity's lines
    VectorQ q_measured, dq_measured, dq_filtered;
  };

  /// Start from the geometric normal `n0` (the first estimate) and the joint state (q0, dq0),
  /// which the sampled joint signals report until the first sample.
  void reset(const VectorX& n0, const VectorQ& q0, const VectorQ& dq0) noexcept;
  /// One sample of the sensors at a step boundary. \param[in] f_true the true force (wrench) on
  /// the robot, wrench_size components; \param[in] q, dq the true joint state.
  void sample(const VectorW& f_true, const VectorQ& q, const VectorQ& dq) noexcept;

  /// The measured force (wrench_size) and the joint noise to add to q and dq.
  const VectorW& force() const noexcept { return st_.measured; }
  const VectorQ& q_noise() const noexcept { return st_.q_noise; }
  const VectorQ& dq_noise() const noexcept { return st_.dq_noise; }
  /// With SensorSpec::joints_sampled(): the measured joint positions and velocities (noise
  /// included), held from the last boundary sample.
  const VectorQ& q_measured() const noexcept { return st_.q_measured; }
  const VectorQ& dq_measured() const noexcept { return st_.dq_measured; }
  /// The normal estimated from the measured force (for NormalSource::kMeasuredForce).
  const VectorX& normal_estimate() const noexcept { return st_.normal; }

  const State& state() const noexcept { return st_; }
  const std::vector<VectorW>& delay_line() const noexcept { return delay_line_; }
  /// The encoder's quantised positions over one control period, then the velocity delay line.
  const std::vector<VectorQ>& joint_lines() const noexcept { return joint_lines_; }
  /// Continue from a saved state and its lines (of this configuration). No allocation.
  void restore(const State& s, const std::vector<VectorW>& delay_line,
               const std::vector<VectorQ>& joint_lines) noexcept;

 private:
  SensorSpec spec_;
  bool estimate_normal_;
  double normal_min_force_;
  double filter_alpha_ = 1.0;  ///< dt / (tau_f + dt) of the low-pass
  double velocity_alpha_ = 1.0;  ///< the same for the velocity low-pass
  double dt_ = 0.0;
  double q_step_ = 0.0;          ///< the encoder's resolution, 2 pi / counts (0: none)
  double difference_time_ = 0.0; ///< the encoder's differencing interval, s
  VectorW bias_, drift_;
  bool has_drift_ = false;  ///< (adding a zero drift would turn a -0 component into +0)
  std::vector<VectorW> delay_line_;  ///< past true forces, one per step
  /// [0, q_lines_): the encoder's last control_steps + 1 quantised positions; then the
  /// velocity delay line (velocity_delay / dt + 1 entries)
  std::vector<VectorQ> joint_lines_;
  std::size_t q_lines_ = 0;
  State st_;
};

/// The force/torque sensor at the tool: it measures the wrench on the robot at the tool point,
/// the contact's and the weight m g of the payload it carries (at the payload's centre: on a
/// pose task also its moment (R c) x m g about the tool point). Configure sizes it; measure()
/// allocates nothing.
class ToolSensor {
 public:
  ToolSensor() = default;
  /// \param[in] payload the payload the tool carries (none, or mass 0: the contact wrench
  /// alone); \param[in] wrench_size components of the wrench (task_dim).
  ToolSensor(const std::optional<NominalPayload>& payload, int wrench_size);
  /// The wrench measured with contact wrench `contact` (wrench_size) and the tool's rotation R
  /// (base frame). Returns `contact` itself without a payload.
  const VectorX& measure(const VectorX& contact, const Eigen::Matrix3d& R) noexcept {
    return has_payload_ ? weigh(contact, R) : contact;
  }

 private:
  const VectorX& weigh(const VectorX& contact, const Eigen::Matrix3d& R) noexcept;
  bool has_payload_ = false;
  NominalPayload payload_;
  VectorX measured_;
};

}  // namespace fuzzyforce
