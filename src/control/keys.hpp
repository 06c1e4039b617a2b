#pragma once
// Private to the control layer: the readers of the built-in controller kinds' own keys, one
// per row of registry.cpp (each fails with ScenarioError naming FILE:LINE and the key).

#include "fuzzyforce/control/spec.hpp"
#include "fuzzyforce/schema/reader.hpp"

namespace fuzzyforce::detail {

using namespace fuzzyforce::schema;  // the schema reads of schema/reader.hpp

// keys.cpp: impedance, the paper's rule sets, ours
void read_impedance_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_rule_set_2_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_rule_set_1_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_unidirectional_keys(const Reader& r, const Field& f, ControllerSpec& spec);

// rule_base_keys.cpp: controller.rule_base of fuzzy_rule_base (format in docs/scenario.md)
RuleBaseSpec read_rule_base(const Reader& r, const Field& f);
void read_rule_base_keys(const Reader& r, const Field& f, ControllerSpec& spec);

// classic_keys.cpp: the classic controllers (docs/controllers.md); every key is optional except
// impedance_force_tracking's inertia, damping and stiffness
void read_force_pi_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_impedance_force_tracking_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_admittance_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_hybrid_keys(const Reader& r, const Field& f, ControllerSpec& spec);
void read_parallel_keys(const Reader& r, const Field& f, ControllerSpec& spec);

}  // namespace fuzzyforce::detail
