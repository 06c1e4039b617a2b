#pragma once
/// \file override.hpp
/// `--set key.path=value`: one edit of a scenario (or sweep, arena) document before validation.

#include <string>

namespace fuzzyforce {

/// An override `key.path=value` applied to the YAML tree before validation (e.g.
/// `contact.stiffness=1e5`, `disturbances[0].direction=tangent`). The value is parsed as YAML.
struct Override {
  std::string path;
  std::string value;
};

/// Parse `key.path=value`; throws ScenarioError on a malformed string.
Override parse_override(const std::string& text);

}  // namespace fuzzyforce
