#pragma once
// The built-in contact kinds' builders (src/contact/contact_model.cpp), for their registry rows
// (src/contact/registry.cpp). Private to the contact layer.

#include <memory>

#include "fuzzyforce/contact/contact_model.hpp"

namespace fuzzyforce::contact_detail {

/// Each checks its kind's own keys (std::invalid_argument naming the key), then builds.
std::unique_ptr<ContactModel> make_kelvin_voigt(const ContactSpec& s);
std::unique_ptr<ContactModel> make_hunt_crossley(const ContactSpec& s);
std::unique_ptr<ContactModel> make_rigid_bilateral(const ContactSpec& s);
std::unique_ptr<ContactModel> make_rigid_unilateral(const ContactSpec& s);
/// The tangential law's keys, which every kind shares.
void validate_friction(const FrictionSpec& f);

}  // namespace fuzzyforce::contact_detail
