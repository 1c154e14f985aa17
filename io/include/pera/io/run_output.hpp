// The files of a run folder. Every file is written to a unique temporary name, synced and
// renamed when complete, so a reader never sees half a file (run_folder.hpp):
//   trajectory.csv  the recorded rows, header with SI units in the column names (or
//                   trajectory.npy, output.format: npy)
//   summary.yaml    deterministic metrics only (bit-identical across reruns)
//   timing.yaml     wall time and real-time factor, the loop's and the writer's time apart
//                   (not deterministic)
//   scenario.yaml   the scenario as run, overrides applied
#pragma once

#include <string>
#include <vector>

#include "pera/io/run_folder.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/sim/threaded_row_sink.hpp"

namespace pera::io {

/// trajectory.csv or trajectory.npy.
const char* trajectory_file_name(scenario::TrajectoryFormat format);

std::string format_trajectory_csv(const sim::RecordedTable& table);
std::string format_summary_yaml(const scenario::Scenario& scenario, const sim::Result& result);
/// `writer`: the writer thread's timing when the rows were streamed through one (the loop and
/// writer sections); null: written after the run, the writer section null.
std::string format_timing_yaml(const scenario::Scenario& scenario, const sim::Result& result,
                               const sim::RowWriterTiming* writer = nullptr);

/// Writes scenario.yaml, summary.yaml and timing.yaml to temporary files, then takes the
/// folder's lock and renames them and the trajectory into place: `trajectory` is the streamed
/// file (finished), or null to format result.trajectory in the scenario's output.format. The
/// lock stays held for the caller's commit_manifest. Returns the names written. Throws
/// OutputError (the temporaries removed, the previous files intact).
std::vector<std::string> commit_run_files(RunFolder& folder, const scenario::Scenario& scenario,
                                          const sim::Result& result, common::TempFile* trajectory,
                                          const sim::RowWriterTiming* writer = nullptr);

/// The whole run folder from an in-memory result (library callers, tests): opens it for a run
/// (RunFolderError), writes the four files and the manifest, replacing a previous run's files
/// (OutputError).
void write_run_folder(const std::string& dir, const scenario::Scenario& scenario,
                      const sim::Result& result);

}  // namespace pera::io
