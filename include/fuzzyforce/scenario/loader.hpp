#pragma once
/// \file loader.hpp
/// Parse and validate a scenario file. Every problem becomes one ScenarioError whose what() is a
/// single line `FILE:LINE: key.path: expected ..., found ...`; nothing is guessed, an unknown key
/// (a typo) is an error, never a silent default.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/scenario/scenario.hpp"
#include "fuzzyforce/schema/override.hpp"

namespace fuzzyforce {

/// The loader raises ScenarioError (core/error.hpp); what() is the whole one-line message
/// (without the leading "error: ").


/// Load, apply overrides, validate. Throws ScenarioError.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

/// Same from text; `source` names it in messages.
Scenario load_scenario_from_string(const std::string& text, const std::string& source,
                                   const std::vector<Override>& overrides = {});

}  // namespace fuzzyforce
