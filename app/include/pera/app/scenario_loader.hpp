// Reading a scenario from YAML, with overrides from the command line, and validating every key.
//
// Errors are ScenarioError: one line that says where (file:line:col, or the --set that brought
// the value), which key (a path like controller.alpha[2]) and what was expected. Unknown keys,
// duplicate keys, wrong types, wrong vector lengths and out-of-range values are all rejected.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pera/app/scenario.hpp"

namespace pera::app {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string location, std::string key_path, std::string message);
  const std::string& location() const { return location_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string location_, key_path_, detail_;
};

/// One `--set key.path=value` override; value is YAML (a number, a word, or [1, 2, 3]).
struct Override {
  std::string text;  ///< as given, "controller.alpha=[1,2,3]"
};

/// Loads and validates the scenario in `path` with `overrides` applied in order.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from YAML text; `source_name` stands for the file name in messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides = {});

}  // namespace pera::app
