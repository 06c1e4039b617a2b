#pragma once
/// \file phases.hpp
/// Internal to the scenario loader: the task supervisor's sections, phases and safety
/// (sim/supervisor.hpp, docs/scenario.md).

#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce::detail {

/// phases: approach, ramp, on_loss, retract (each optional, with the documented defaults).
/// Throws ScenarioError naming FILE:LINE and the key.
PhasesSpec read_phases(const schema::Reader& r, const schema::Field& f, const SimulationSpec& sim);
/// safety: max_force, max_tool_speed, max_force_rate (each optional, > 0).
SafetySpec read_safety(const schema::Reader& r, const schema::Field& f);

}  // namespace fuzzyforce::detail
