// How many frames a sequence has and how many may be asked for. Header-only: the pera command
// counts the frames and refuses too many before it loads the renderer, and the renderer counts
// them the same way to draw them.
#pragma once

#include <cmath>

namespace pera::scenario {

/// The frames `pera render --frames` writes at most unless --max-frames says otherwise:
/// 100000 frames of about 100 kB and 25-30 ms each (docs/rendering.md, "Cost") are some 10 GB
/// and 45 minutes of rendering; the 30 s paper run at the largest rate (1000 a second) is 30001.
inline constexpr long kDefaultMaxFrames = 100000;
/// The most --max-frames may allow, and the most render_frames draws: 1e6 frames are about
/// 100 GB and 8 hours here, and the manifest then lists a million files.
inline constexpr long kMaxFramesCeiling = 1000000;

/// The frames of a sequence at `fps` frames per second over [start, end] seconds: one at start
/// and one every 1/fps up to end (1e-9 keeps a frame that falls on end up to rounding). A
/// double, to be compared with a budget before any conversion to an integer: it is not finite,
/// or huge, for times no recording has.
inline double frame_count(double start, double end, double fps) {
  return std::floor((end - start) * fps + 1e-9) + 1.0;
}

}  // namespace pera::scenario
