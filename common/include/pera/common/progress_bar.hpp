// Progress of a long job on stderr: a bar redrawn in place on a terminal, a plain line every 10%
// otherwise (a log file or a pipe gets ten lines, not thousands of carriage returns). Used by
// `pera sweep` (runs) and by the videos (frames).
#pragma once

#include <chrono>
#include <string>

namespace pera::common {

class ProgressBar {
 public:
  /// `label` starts the plain lines ("sweep", "video"), `unit` names what is counted ("runs",
  /// "frames"); `already` of the `total` were done before (not counted in the rate); `quiet`:
  /// print nothing.
  ProgressBar(std::string label, std::string unit, long total, long already, bool quiet);
  /// `done` of the total are done now. Not thread-safe: callers serialise.
  void update(long done);
  /// The job ended at `done`, which may be short of the total (a total that is only a bound,
  /// as the torque certificate's box budget): once anything was shown, a last line (on a
  /// terminal the bar's line ended). Nothing when nothing was shown.
  void finish(long done);

 private:
  std::string label_, unit_;
  long total_, already_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_;
  long last_tenth_ = 0;
  bool shown_ = false;
};

}  // namespace pera::common
