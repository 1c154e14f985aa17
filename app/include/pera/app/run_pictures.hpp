// What `pera run` adds to a run folder once the recording is written: the snapshots the
// scenario asks for (snapshots/, through the renderer plugin, loaded only then) and the paper's
// figures (figures/, when a python with matplotlib exists). Each step reports one line; a
// missing plotting tool is said, not fatal.
#pragma once

#include <string>
#include <vector>

#include "pera/app/recorded_table.hpp"
#include "pera/app/scenario.hpp"

namespace pera::app {

struct RunPicturesReport {
  std::vector<std::string> lines;  ///< what was written, or why not
  bool failed = false;  ///< snapshots were asked for and could not be written (or no renderer)
  /// The files written, relative to the run folder (snapshots/..., figures/...), for its
  /// manifest. After a failure: those written before it.
  std::vector<std::string> files;
};

RunPicturesReport make_run_pictures(const std::string& run_dir, const Scenario& scenario,
                                    const RecordedTable& table);

}  // namespace pera::app
