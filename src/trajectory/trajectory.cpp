#include "fuzzyforce/trajectory/trajectory.hpp"

#include <cmath>

namespace fuzzyforce {

Reference make_reference() {
  Reference r;
  r.x = VectorX::Zero(2);
  r.v = VectorX::Zero(2);
  r.a = VectorX::Zero(2);
  return r;
}

void Trajectory::evaluate(double t, Reference& ref) const noexcept {
  ref.x.resize(2);
  ref.v.resize(2);
  ref.a.resize(2);
  switch (spec_.type) {
    case TrajectoryType::kCircle: {
      // eq. 21-22
      const double R = spec_.radius, w = spec_.angular_velocity;
      const double th = w * t + spec_.phase;
      const double s = std::sin(th), c = std::cos(th);
      ref.x << spec_.center[0] - R * s, spec_.center[1] + R * c;
      ref.v << -R * w * c, -R * w * s;
      ref.a << R * w * w * s, -R * w * w * c;
      break;
    }
    case TrajectoryType::kLine:
      ref.x << spec_.start[0] + spec_.velocity[0] * t, spec_.start[1] + spec_.velocity[1] * t;
      ref.v << spec_.velocity[0], spec_.velocity[1];
      ref.a.setZero();
      break;
    case TrajectoryType::kHold:
      ref.x << spec_.point[0], spec_.point[1];
      ref.v.setZero();
      ref.a.setZero();
      break;
  }
}

}  // namespace fuzzyforce
