#pragma once
/// \file rule_base.hpp
/// Internal to the scenario loader: controller.rule_base, a fuzzy rule base declared in the
/// scenario file (controller type fuzzy_rule_base; format in docs/scenario.md).

#include "fuzzyforce/scenario/detail/reader.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce::detail {

/// Reads and validates controller.rule_base; throws ScenarioError naming the key.
RuleBaseSpec read_rule_base(const Reader& r, const Field& f);

}  // namespace fuzzyforce::detail
