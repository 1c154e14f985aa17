// `pera render RUN_DIR [--view 3d|side] [--at t | --frames FPS]`: pictures of a finished run
// from its trajectory.csv and scenario.yaml, without simulating again.
#pragma once

#include <string>
#include <vector>

namespace pera::cli {

/// Runs the command on its arguments (those after `render`); returns the process exit code
/// (0 success, 1 bad arguments or run folder, or no renderer to load; 3 pictures could not be
/// written).
int render_command(const std::vector<std::string>& args);

}  // namespace pera::cli
