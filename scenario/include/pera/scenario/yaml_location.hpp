// Errors in a study file (sweep, tune) the way the scenario loader words them: file:line:col of
// the YAML node, the key path, what is wrong (a ScenarioError).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "pera/scenario/scenario_loader.hpp"

namespace pera::scenario {

/// "file:line:col" of the node, or the file alone when the node has no mark.
inline std::string yaml_location(const std::string& source, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

[[noreturn]] inline void fail_at_node(const std::string& source, const YAML::Node& node,
                                      const std::string& key, const std::string& message) {
  throw ScenarioError(yaml_location(source, node), key, message);
}

}  // namespace pera::scenario
