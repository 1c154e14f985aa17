#include "study_file.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "pera/common/bounded_file.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/yaml_location.hpp"

namespace pera::studies {

YAML::Node read_study_file(const std::string& path, const char* kind, const char* first_keys,
                           const std::vector<std::string>& keys, std::string& text) {
  const std::string file = std::string(kind) + " file";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw scenario::ScenarioError(path, "", "is a folder, not a " + file);
  }
  switch (common::read_bounded_file(path, scenario::kMaxScenarioBytes, text)) {
    case common::BoundedRead::kOk:
      break;
    case common::BoundedRead::kNotRegular:
      throw scenario::ScenarioError(path, "", "is not a regular file");
    case common::BoundedRead::kCannotOpen:
      throw scenario::ScenarioError(path, "", "cannot open the " + file);
    case common::BoundedRead::kTooLarge:
      throw scenario::ScenarioError(path, "", "larger than 1 MB");
  }
  YAML::Node root;
  std::optional<YAML::Mark> second;
  try {
    root = YAML::Load(text);
    second = scenario::second_document(text);
  } catch (const YAML::ParserException& e) {
    throw scenario::ScenarioError(
        path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), "",
        "YAML syntax error: " + e.msg);
  }
  std::string listed;
  for (const std::string& k : keys) listed += (listed.empty() ? "" : ", ") + k;
  if (!root.IsMap()) {
    throw scenario::ScenarioError(path, "",
                                  std::string("expected a mapping (") + first_keys + ", ...)");
  }
  std::vector<std::string> seen;
  if (second) {
    throw scenario::ScenarioError(
        path + ":" + std::to_string(second->line + 1) + ":" + std::to_string(second->column + 1),
        "", "a second YAML document (after '---'): a " + file + " is one document");
  }
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      scenario::fail_at_node(path, kv.first, k, "unknown key (expected one of: " + listed + ")");
    }
    // yaml-cpp keeps a repeated key, and root[k] finds the first: the second would be ignored.
    if (std::find(seen.begin(), seen.end(), k) != seen.end()) {
      scenario::fail_at_node(path, kv.first, k, "duplicate key");
    }
    seen.push_back(k);
  }
  return root;
}

}  // namespace pera::studies
