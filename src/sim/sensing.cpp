#include "fuzzyforce/sim/sensing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fuzzyforce {

Sensors::Sensors(const SensorSpec& spec, double dt, int wrench_size, int dof, NormalSource normal,
                 double normal_min_force, long control_steps)
    : spec_(spec),
      estimate_normal_(normal == NormalSource::kMeasuredForce),
      normal_min_force_(normal_min_force),
      dt_(dt) {
  bias_ = VectorW::Zero(wrench_size);
  drift_ = VectorW::Zero(wrench_size);
  for (int i = 0; i < wrench_size && i < static_cast<int>(spec.force_bias.size()); ++i) {
    bias_[i] = spec.force_bias[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < wrench_size && i < static_cast<int>(spec.force_bias_drift.size()); ++i) {
    drift_[i] = spec.force_bias_drift[static_cast<std::size_t>(i)];
    has_drift_ = has_drift_ || drift_[i] != 0.0;
  }
  if (spec.force_cutoff > 0.0) {
    const double tau_f = 1.0 / (2.0 * M_PI * spec.force_cutoff);
    filter_alpha_ = dt / (tau_f + dt);
  }
  if (spec.velocity_cutoff > 0.0) {
    const double tau_v = 1.0 / (2.0 * M_PI * spec.velocity_cutoff);
    velocity_alpha_ = dt / (tau_v + dt);
  }
  delay_line_.assign(static_cast<std::size_t>(std::lround(spec.force_delay / dt)) + 1,
                     VectorW::Zero(wrench_size));
  if (spec.joints_sampled()) {
    const long period = std::max(1L, control_steps);
    if (spec.encoder_counts > 0) {
      q_step_ = 2.0 * M_PI / static_cast<double>(spec.encoder_counts);
      difference_time_ = static_cast<double>(period) * dt;
      q_lines_ = static_cast<std::size_t>(period) + 1;
    }
    const std::size_t dq_lines =
        static_cast<std::size_t>(std::lround(spec.velocity_delay / dt)) + 1;
    joint_lines_.assign(q_lines_ + dq_lines, VectorQ::Zero(dof));
  }
  st_.rng.seed(spec.seed);
  st_.filtered = VectorW::Zero(wrench_size);
  st_.measured = VectorW::Zero(wrench_size);
  st_.normal = VectorX::Zero(std::min(wrench_size, kMaxSpace));
  st_.q_noise = VectorQ::Zero(dof);
  st_.dq_noise = VectorQ::Zero(dof);
  st_.q_measured = VectorQ::Zero(dof);
  st_.dq_measured = VectorQ::Zero(dof);
  st_.dq_filtered = VectorQ::Zero(dof);
}

namespace {

// the encoder's reading of q: the nearest multiple of its resolution (none: q itself)
double quantised(double q, double step) noexcept {
  return step > 0.0 ? step * std::round(q / step) : q;
}

}  // namespace

void Sensors::reset(const VectorX& n0, const VectorQ& q0, const VectorQ& dq0) noexcept {
  st_.normal = n0;
  if (!spec_.joints_sampled()) return;
  // at rest before the first sample: every line holds the start state
  for (Eigen::Index i = 0; i < q0.size(); ++i) st_.q_measured[i] = quantised(q0[i], q_step_);
  for (std::size_t k = 0; k < q_lines_; ++k) joint_lines_[k] = st_.q_measured;
  // an encoder's velocity starts from the differences of the held start position: zero
  const VectorQ v0 = q_lines_ > 0 ? VectorQ(VectorQ::Zero(dq0.size())) : dq0;
  for (std::size_t k = q_lines_; k < joint_lines_.size(); ++k) joint_lines_[k] = v0;
  st_.dq_filtered = v0;
  st_.dq_measured = v0;
}

void Sensors::sample(const VectorW& f_true, const VectorQ& q, const VectorQ& dq) noexcept {
  ++st_.samples;
  // transport delay: a ring of past true forces, one per step
  delay_line_[st_.delay_head] = f_true;
  st_.delay_head = (st_.delay_head + 1) % delay_line_.size();
  VectorW f = delay_line_[st_.delay_head] + bias_;
  if (has_drift_) f += (static_cast<double>(st_.samples) * dt_) * drift_;
  // one draw per component, in order, then the joints: the stream a seed gives is fixed
  for (Eigen::Index i = 0; i < f.size(); ++i) f[i] += spec_.force_noise * st_.gauss(st_.rng);
  // the sensor's range: its converter clips the signal, noise included
  if (spec_.force_range > 0.0) {
    f = f.cwiseMax(-spec_.force_range).cwiseMin(spec_.force_range);
  }
  // first-order low-pass, discretised with the step
  st_.filtered += filter_alpha_ * (f - st_.filtered);
  st_.measured = spec_.force_cutoff > 0.0 ? st_.filtered : f;
  // the normal from the force part of the wrench (a moment alone says nothing of it)
  if (estimate_normal_) {
    const auto f_force = st_.measured.head(st_.normal.size());
    if (f_force.norm() >= normal_min_force_) st_.normal = f_force.normalized();
  }
  for (Eigen::Index i = 0; i < st_.q_noise.size(); ++i) {
    st_.q_noise[i] = spec_.position_noise * st_.gauss(st_.rng);
  }
  for (Eigen::Index i = 0; i < st_.dq_noise.size(); ++i) {
    st_.dq_noise[i] = spec_.velocity_noise * st_.gauss(st_.rng);
  }
  if (!spec_.joints_sampled()) return;
  // the encoder: quantised positions, the velocity their difference over one control period
  VectorQ& velocity = st_.dq_measured;  // the raw velocity first, the measured one below
  if (q_lines_ > 0) {
    VectorQ& newest = joint_lines_[st_.q_head];
    for (Eigen::Index i = 0; i < q.size(); ++i) newest[i] = quantised(q[i], q_step_);
    st_.q_measured = newest;
    st_.q_head = (st_.q_head + 1) % q_lines_;
    velocity = (st_.q_measured - joint_lines_[st_.q_head]) / difference_time_;  // oldest entry
  } else {
    st_.q_measured = q;
    velocity = dq;
  }
  // the velocity's transport delay (a ring after the encoder's)
  const std::size_t dq_lines = joint_lines_.size() - q_lines_;
  joint_lines_[q_lines_ + st_.dq_head] = velocity;
  st_.dq_head = (st_.dq_head + 1) % dq_lines;
  velocity = joint_lines_[q_lines_ + st_.dq_head] + st_.dq_noise;
  st_.q_measured += st_.q_noise;
  if (spec_.velocity_cutoff > 0.0) {
    st_.dq_filtered += velocity_alpha_ * (velocity - st_.dq_filtered);
    st_.dq_measured = st_.dq_filtered;
  }
}

void Sensors::restore(const State& s, const std::vector<VectorW>& delay_line,
                      const std::vector<VectorQ>& joint_lines) noexcept {
  st_ = s;  // fixed-size members only: no allocation
  // same size by construction: copy element-wise, no allocation
  std::copy(delay_line.begin(), delay_line.end(), delay_line_.begin());
  std::copy(joint_lines.begin(), joint_lines.end(), joint_lines_.begin());
}

ToolSensor::ToolSensor(const std::optional<NominalPayload>& payload, int wrench_size)
    : has_payload_(payload && payload->mass > 0.0), measured_(VectorX::Zero(wrench_size)) {
  if (has_payload_) payload_ = *payload;
}

const VectorX& ToolSensor::weigh(const VectorX& contact, const Eigen::Matrix3d& R) noexcept {
  const Eigen::Vector3d w = payload_.mass * payload_.gravity;
  measured_ = contact;
  measured_.head<3>() += w;
  if (measured_.size() == 6) measured_.tail<3>() += (R * payload_.com).cross(w);
  return measured_;
}

}  // namespace fuzzyforce
