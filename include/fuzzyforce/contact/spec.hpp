#pragma once
/// \file spec.hpp
/// contact: how the environment produces the force (the paper does not say; docs/contact.md).
/// The kinds and their keys are rows of the contact registry (contact/registry.hpp).

#include <any>
#include <string>

namespace fuzzyforce {

/// The built-in models, and kRegistered for a kind registered from outside the library
/// (ContactSpec::registered names it).
enum class ContactModelType {
  kKelvinVoigt,
  kHuntCrossley,
  kRigidBilateral,
  kRigidUnilateral,
  kRegistered
};

/// contact.friction.model: how the Coulomb law is made a function of the sliding velocity.
enum class FrictionModel {
  kRegularized,  ///< f_t = -mu f_n v_t / max(|v_t|, v_s): viscous below v_s, Coulomb above
  kStickSlip,    ///< Karnopp: below v_s the tool sticks (the force that stops the sliding, up
                 ///< to mu f_n), above it slides with mu f_n against v_t
};

/// contact.friction: Coulomb friction on the tool's tangential motion (off by default).
struct FrictionSpec {
  double coefficient = 0.0;  ///< mu >= 0 (0: no friction)
  FrictionModel model = FrictionModel::kRegularized;
  double velocity_threshold = 1e-3;  ///< v_s, m/s, > 0
};

/// contact: the environment model and its parameters, SI units.
struct ContactSpec {
  ContactModelType model = ContactModelType::kKelvinVoigt;
  double stiffness = 0.0;    ///< k_e: N/m (kelvin_voigt), N/m^p (hunt_crossley)
  double damping = 0.0;      ///< c_e: N s/m (kelvin_voigt); c_hc: s/m (hunt_crossley)
  double exponent = 1.5;     ///< p (hunt_crossley)
  double restitution = 0.0;  ///< e in [0, 1] (rigid_unilateral)
  /// Baumgarte stabilisation of the rigid constraint: d_ddot + 2 w d_dot + w^2 d = 0, w in rad/s
  double baumgarte_frequency = 50.0;
  FrictionSpec friction;  ///< every model
  /// A registered kind (model == kRegistered): its name (contact.model) and its own parameters,
  /// of the type its row's reader stores (std::any_cast in its builder). Unused otherwise.
  std::string registered;
  std::any params;
};

/// True for the two constraint models.
constexpr bool is_rigid(ContactModelType m) noexcept {
  return m == ContactModelType::kRigidBilateral || m == ContactModelType::kRigidUnilateral;
}

/// Scenario name of a built-in contact model ("registered" for a registered one: contact_name()
/// in contact/registry.hpp gives every kind's name).
constexpr const char* to_string(ContactModelType m) noexcept {
  switch (m) {
    case ContactModelType::kKelvinVoigt: return "kelvin_voigt";
    case ContactModelType::kHuntCrossley: return "hunt_crossley";
    case ContactModelType::kRigidBilateral: return "rigid_bilateral";
    case ContactModelType::kRigidUnilateral: return "rigid_unilateral";
    case ContactModelType::kRegistered: return "registered";
  }
  return "unknown";
}

}  // namespace fuzzyforce
