// The renderer as a plugin: the pera command loads it with dlopen only when a run asks for
// pictures, so that a run that draws nothing does not link OSMesa and LLVM (tens of ms of
// dynamic linking before main). The module exports one C function returning a table of
// function pointers. C++ types cross it: the module and the command are built together, by the
// same compiler; the version says which table layout the module has. No exception crosses it:
// failures come back as a message.
#pragma once

#include <string>
#include <vector>

#include "pera/render/render_timing.hpp"
#include "pera/render/run_to_draw.hpp"
#include "pera/scenario/snapshot_requests.hpp"
#include "pera/scenario/video_request.hpp"
#include "pera/sim/recorded_table.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

/// Raised whenever RendererPlugin changes, its functions or what they take.
inline constexpr int kRendererPluginVersion = 2;
/// The name of the module's entry point, of type RendererPluginEntry.
inline constexpr const char* kRendererPluginEntry = "pera_renderer_plugin";
/// The module's file name (next to the pera executable, or in <prefix>/lib/pera/).
inline constexpr const char* kRendererPluginFile = "pera_render.so";

struct RenderOutcome {
  RenderTiming timing;
  std::string error;         ///< empty on success, else one line saying what failed
  bool interrupted = false;  ///< stopped by the caller (VideoRequest::stop): nothing written
};

struct RendererPlugin {
  int version = 0;  ///< kRendererPluginVersion of the module; checked first, at load
  /// render_snapshots of run_rendering.hpp.
  RenderOutcome (*render_snapshots)(
      const RunToDraw& run, const sim::RecordedTable& table, const urdf::RobotDescription& robot,
      const std::vector<scenario::SnapshotRequest>& requests) = nullptr;
  /// render_frames of run_rendering.hpp.
  RenderOutcome (*render_frames)(const RunToDraw& run, const sim::RecordedTable& table,
                                 const urdf::RobotDescription& robot, double fps,
                                 const std::string& view) = nullptr;
  /// render_video of run_rendering.hpp (since version 2).
  RenderOutcome (*render_video)(const RunToDraw& run, const sim::RecordedTable& table,
                                const urdf::RobotDescription& robot,
                                const scenario::VideoRequest& request) = nullptr;
};

extern "C" {
using RendererPluginEntry = const RendererPlugin*();
}

}  // namespace pera::render
