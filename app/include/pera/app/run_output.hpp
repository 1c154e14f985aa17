// The files of a run folder. Every file is written to a temporary name and renamed when
// complete, so a reader never sees half a file:
//   trajectory.csv  the recorded rows, header with SI units in the column names
//   summary.yaml    deterministic metrics only (bit-identical across reruns)
//   timing.yaml     wall time and real-time factor (not deterministic)
//   scenario.yaml   the scenario as run, overrides applied
#pragma once

#include <string>

#include "pera/app/atomic_file.hpp"
#include "pera/app/runner.hpp"
#include "pera/app/scenario.hpp"

namespace pera::app {

std::string format_trajectory_csv(const RecordedTable& table);
std::string format_summary_yaml(const Scenario& scenario, const Result& result);
std::string format_timing_yaml(const Scenario& scenario, const Result& result);

/// Creates the folder if needed and writes the four files. Throws std::runtime_error.
void write_run_folder(const std::string& dir, const Scenario& scenario, const Result& result);

}  // namespace pera::app
