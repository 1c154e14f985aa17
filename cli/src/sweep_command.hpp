// `pera sweep SWEEP.yaml ...` and `pera sweep merge SHARD_DIR... --out DIR`.
#pragma once

#include <string>
#include <vector>

namespace pera::cli {

/// The command's arguments after "sweep"; returns the exit code.
int sweep_command(const std::vector<std::string>& args);

}  // namespace pera::cli
