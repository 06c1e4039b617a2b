#pragma once
/// \file contact_model.hpp
/// Compliant unilateral contact laws: the normal force magnitude from the penetration delta
/// (signed distance of the end effector into the solid, m) and its rate ddelta (m/s). The force
/// on the robot is f = f_m n with n the outward normal; f_m >= 0 always (a contact never pulls).
///
///  - kelvin_voigt:  f_m = max(0, k_e delta + c_e ddelta)              while delta > 0, else 0
///  - hunt_crossley: f_m = max(0, k_e delta^p (1 + c_hc ddelta))       while delta > 0, else 0
///    (Hunt & Crossley 1975: the damping term scales with the penetration, so the force is
///    continuous at first contact; c_hc in s/m relates to the restitution e at impact velocity
///    v_in by c_hc ~ 3 (1 - e) / (2 v_in) (Marhefka & Orin 1999).)
///
/// The rigid models (rigid_bilateral, rigid_unilateral) are constraints, solved by the simulator
/// (sim/simulator.hpp), not force laws.

#include <cmath>

#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce {

/// Normal force magnitude of a compliant model, N. For a rigid model it returns 0.
inline double compliant_normal_force(const ContactSpec& c, double delta, double ddelta) noexcept {
  if (!(delta > 0.0)) return 0.0;
  switch (c.model) {
    case ContactModelType::kKelvinVoigt: {
      const double f = c.stiffness * delta + c.damping * ddelta;
      return f > 0.0 ? f : 0.0;
    }
    case ContactModelType::kHuntCrossley: {
      const double f = c.stiffness * std::pow(delta, c.exponent) * (1.0 + c.damping * ddelta);
      return f > 0.0 ? f : 0.0;
    }
    case ContactModelType::kRigidBilateral:
    case ContactModelType::kRigidUnilateral:
      return 0.0;
  }
  return 0.0;
}

/// True for the two constraint models.
inline bool is_rigid(ContactModelType m) noexcept {
  return m == ContactModelType::kRigidBilateral || m == ContactModelType::kRigidUnilateral;
}

/// Scenario name of a contact model.
inline const char* to_string(ContactModelType m) noexcept {
  switch (m) {
    case ContactModelType::kKelvinVoigt: return "kelvin_voigt";
    case ContactModelType::kHuntCrossley: return "hunt_crossley";
    case ContactModelType::kRigidBilateral: return "rigid_bilateral";
    case ContactModelType::kRigidUnilateral: return "rigid_unilateral";
  }
  return "unknown";
}

}  // namespace fuzzyforce
