// The paper's figures of a run (joints vs desired, errors with the 0.05 rad band, torques with
// the motor limits), drawn by tools/plot_run.py with matplotlib into <run folder>/figures/.
// matplotlib is found where it is: Debian's python3-matplotlib only works with /usr/bin/python3,
// while the python3 on PATH may be another interpreter (docs/rendering.md, "Figures on their own").
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace pera::io {

/// The plotting script of this source tree.
std::string plot_script_path();

/// The first interpreter that can import matplotlib: $PERA_PYTHON if set, then
/// /usr/bin/python3, then python3 on PATH. Empty if none can.
std::optional<std::string> find_matplotlib_python();

struct FiguresOutcome {
  bool produced = false;
  std::string message;  ///< what was written, or why nothing was
};

/// Runs the script on `run_dir` (its output goes to this process's stderr), from the run's
/// trajectory file there (trajectory.csv, or trajectory.npy: output.format).
FiguresOutcome make_run_figures(const std::string& run_dir,
                                const std::string& trajectory_file = "trajectory.csv");

/// Runs a plotting script on a folder; `produced` is the message when it succeeds.
/// `arguments` go after the folder.
FiguresOutcome run_plot_script_for(const std::string& script, const std::string& dir,
                                   const std::string& produced = "plots written",
                                   const std::vector<std::string>& arguments = {});

/// Runs a plotting script with these arguments (no shell); `produced` is the message when it
/// succeeds. A missing script or matplotlib is an outcome, not an error.
FiguresOutcome run_plot_script(const std::string& script, const std::vector<std::string>& args,
                               const std::string& produced);

/// The sweep's plots (tools/plot_sweep.py) into <sweep folder>/plots.
FiguresOutcome make_sweep_plots(const std::string& sweep_dir);

}  // namespace pera::io
