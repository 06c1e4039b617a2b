#include "fuzzyforce/sim/sensing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fuzzyforce {

Sensors::Sensors(const SensorSpec& spec, double dt, int wrench_size, int dof, NormalSource normal,
                 double normal_min_force)
    : spec_(spec),
      estimate_normal_(normal == NormalSource::kMeasuredForce),
      normal_min_force_(normal_min_force) {
  bias_ = VectorW::Zero(wrench_size);
  for (int i = 0; i < wrench_size && i < static_cast<int>(spec.force_bias.size()); ++i) {
    bias_[i] = spec.force_bias[static_cast<std::size_t>(i)];
  }
  if (spec.force_cutoff > 0.0) {
    const double tau_f = 1.0 / (2.0 * M_PI * spec.force_cutoff);
    filter_alpha_ = dt / (tau_f + dt);
  }
  delay_line_.assign(static_cast<std::size_t>(std::lround(spec.force_delay / dt)) + 1,
                     VectorW::Zero(wrench_size));
  st_.rng.seed(spec.seed);
  st_.filtered = VectorW::Zero(wrench_size);
  st_.measured = VectorW::Zero(wrench_size);
  st_.normal = VectorX::Zero(std::min(wrench_size, kMaxSpace));
  st_.q_noise = VectorQ::Zero(dof);
  st_.dq_noise = VectorQ::Zero(dof);
}

void Sensors::reset(const VectorX& n0) noexcept { st_.normal = n0; }

void Sensors::sample(const VectorW& f_true) noexcept {
  // transport delay: a ring of past true forces, one per step
  delay_line_[st_.delay_head] = f_true;
  st_.delay_head = (st_.delay_head + 1) % delay_line_.size();
  VectorW f = delay_line_[st_.delay_head] + bias_;
  // one draw per component, in order, then the joints: the stream a seed gives is fixed
  for (Eigen::Index i = 0; i < f.size(); ++i) f[i] += spec_.force_noise * st_.gauss(st_.rng);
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
}

void Sensors::restore(const State& s, const std::vector<VectorW>& delay_line) noexcept {
  st_ = s;  // fixed-size members only: no allocation
  // same size by construction: copy element-wise, no allocation
  std::copy(delay_line.begin(), delay_line.end(), delay_line_.begin());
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
