#pragma once
/// \file classic.hpp
/// Internal to the scenario loader: the keys of the classic controller types (force_pi,
/// impedance_force_tracking, admittance, hybrid, parallel; docs/controllers.md).

#include <string_view>
#include <vector>

#include "fuzzyforce/scenario/detail/reader.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce::detail {

/// The keys a classic type adds to the common ones (empty for any other type).
std::vector<std::string_view> classic_controller_keys(ControllerType type);

/// Reads and validates the classic type's own keys of the controller map `f` into spec.classic
/// (impedance_force_tracking: also inertia, damping, stiffness); every key is optional except
/// those three. Throws ScenarioError naming FILE:LINE and the key.
void read_classic_controller(const Reader& r, const Field& f, ControllerSpec& spec);

}  // namespace fuzzyforce::detail
