// The list of snapshot files a SnapshotSpec asks for. Header-only: the pera command needs it to
// know whether a run wants pictures at all (and so whether to load the renderer).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pera/scenario/picture_settings.hpp"

namespace pera::scenario {

struct SnapshotRequest {
  double time = 0.0;  ///< [s]
  std::string view;   ///< "3d" | "side"
  std::string file;   ///< name inside snapshots/, e.g. 3d_t0012.500.png, side_final.png
};

/// The snapshots `spec` asks for in a run recorded up to `end_time`: the given times, every
/// `every` seconds from 0, and the final one, each from every view; in time order, no repeats.
inline std::vector<SnapshotRequest> snapshot_requests(const SnapshotSpec& spec, double end_time) {
  std::vector<double> times = spec.times;
  if (spec.every > 0.0) {
    // k * every rather than a running sum, so that the times are what the user wrote.
    for (long k = 0; static_cast<double>(k) * spec.every <= end_time + 1e-9; ++k) {
      times.push_back(static_cast<double>(k) * spec.every);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              times.end());
  std::vector<SnapshotRequest> out;
  for (double t : times) {
    if (t > end_time + 1e-9) continue;  // a run that stopped early has no picture after its end
    for (const std::string& view : spec.views) {
      char name[64];
      std::snprintf(name, sizeof name, "%s_t%08.3f.png", view.c_str(), t);
      out.push_back({t, view, name});
    }
  }
  if (spec.final) {
    for (const std::string& view : spec.views) out.push_back({end_time, view, view + "_final.png"});
  }
  return out;
}

}  // namespace pera::scenario
