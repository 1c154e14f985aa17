// `pera tune TUNE.yaml --out DIR`: the command line of the gain tuning (pera/studies/tune.hpp).
#pragma once

#include <string>
#include <vector>

namespace pera::cli {

/// `pera tune` (its arguments after "tune"); returns the exit code.
int tune_command(const std::vector<std::string>& args);
}  // namespace pera::cli
