// The top of a sweep or tune file (studies' own YAML files): read as every user file is
// (bounded, a regular file only, common/bounded_file.hpp), parsed, and checked to be a mapping
// of the known keys, each error naming the file (and line:col where YAML gives one).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace pera::studies {

/// The file at `path` ("sweep" or "tune" its `kind`, for messages) into `text` and its root
/// mapping, whose keys must be among `keys` (listed in messages in that order; `first_keys`
/// names them in "expected a mapping (first_keys, ...)"). Throws scenario::ScenarioError.
YAML::Node read_study_file(const std::string& path, const char* kind, const char* first_keys,
                           const std::vector<std::string>& keys, std::string& text);

}  // namespace pera::studies
