// What a video of a run is asked to be: its rate, its view, where it goes, and how its caller
// follows it (progress) and stops it (a signal). Plain data, header-only: the pera command
// fills it, the renderer module reads it.
#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace pera::scenario {

/// The frame rate `pera render --video` uses without a value and `output.video: true` uses.
inline constexpr double kDefaultVideoFps = 30.0;

/// A video's frame rate, at least and at most [frames per simulated second]. Below the floor the
/// encoder's time base (1/fps as a fraction of integers up to 1e6) is no longer representable:
/// libx264 refused 1e-6 fps and below, took 1e-3; the floor keeps a margin (one frame per
/// 100 s of a run). The ceiling is the frame sequences' (--frames).
inline constexpr double kMinVideoFps = 0.01;
inline constexpr double kMaxVideoFps = 1000.0;
/// The range as messages write it.
inline constexpr const char* kVideoFpsRange = "[0.01, 1000]";

/// The video's file in the run folder: one per view, so a 3d and a side video can coexist.
inline std::string video_file_name(const std::string& view) { return "video_" + view + ".mp4"; }

/// H.264 in yuv420p stores the two colour planes at half resolution in both directions: the
/// picture's width and height must be even. Empty when they are, else what is wrong.
inline std::string video_size_problem(int width, int height) {
  if (width % 2 == 0 && height % 2 == 0) return {};
  return "a video needs an even width and height (H.264 in yuv420p), not " + std::to_string(width) +
         "x" + std::to_string(height);
}

struct VideoRequest {
  double fps = kDefaultVideoFps;  ///< frames per simulated second, in [kMinVideoFps, kMaxVideoFps]
  std::string view = "3d";        ///< "3d" or "side"
  /// Set (by a signal handler) to stop: the frame being drawn is the last, nothing is written.
  const std::atomic<bool>* stop = nullptr;
  /// Called on the rendering thread after each frame is handed to the encoder: (done, total).
  std::function<void(long, long)> progress;
};

}  // namespace pera::scenario
