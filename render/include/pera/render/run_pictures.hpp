// What `pera run` adds to a run folder once the recording is written: the snapshots the
// scenario asks for (snapshots/, through the renderer plugin, loaded only then), its video
// (video_3d.mp4, with output.video) and the paper's figures (figures/, when a python with
// matplotlib exists). Each step reports one line; a
// missing plotting tool is said, not fatal.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "pera/scenario/scenario.hpp"
#include "pera/sim/recorded_table.hpp"

namespace pera::render {

struct RunPicturesReport {
  std::vector<std::string> lines;  ///< what was written, or why not
  bool failed = false;       ///< snapshots or the video were asked for and could not be written
  bool interrupted = false;  ///< `stop` was set while the video was encoded: it is not written
  /// The files written, relative to the run folder (snapshots/..., figures/...), for its
  /// manifest. After a failure: those written before it.
  std::vector<std::string> files;
};

/// `stop`: set by a signal; the video stops at the next frame. `quiet`: no progress bar while
/// the video is encoded (it goes to stderr otherwise).
RunPicturesReport make_run_pictures(const std::string& run_dir, const scenario::Scenario& scenario,
                                    const sim::RecordedTable& table,
                                    const std::atomic<bool>* stop = nullptr, bool quiet = false);

}  // namespace pera::render
