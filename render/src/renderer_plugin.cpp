// The entry point of the renderer module (renderer_plugin.hpp): the one symbol it exports.
#include "pera/render/renderer_plugin.hpp"

#include <exception>
#include <type_traits>

#include "pera/render/render_error.hpp"
#include "pera/render/run_rendering.hpp"

namespace pera::render {

namespace {

template <class Draw>
RenderOutcome outcome_of(Draw&& draw) {
  RenderOutcome out;
  try {
    out.timing = draw();
  } catch (const RenderInterrupted&) {
    out.interrupted = true;
    out.error = "interrupted";
  } catch (const std::exception& e) {
    out.error = e.what();
    if (out.error.empty()) out.error = "unknown error";
  } catch (...) {
    out.error = "unknown error";
  }
  return out;
}

RenderOutcome plugin_render_snapshots(const RunToDraw& run, const sim::RecordedTable& table,
                                      const urdf::RobotDescription& robot,
                                      const std::vector<scenario::SnapshotRequest>& requests) {
  return outcome_of([&] { return render_snapshots(run, table, robot, requests); });
}

RenderOutcome plugin_render_frames(const RunToDraw& run, const sim::RecordedTable& table,
                                   const urdf::RobotDescription& robot, double fps,
                                   const std::string& view) {
  return outcome_of([&] { return render_frames(run, table, robot, fps, view); });
}

RenderOutcome plugin_render_video(const RunToDraw& run, const sim::RecordedTable& table,
                                  const urdf::RobotDescription& robot,
                                  const scenario::VideoRequest& request) {
  return outcome_of([&] { return render_video(run, table, robot, request); });
}

constexpr RendererPlugin kPlugin{kRendererPluginVersion, &plugin_render_snapshots,
                                 &plugin_render_frames, &plugin_render_video};

}  // namespace

}  // namespace pera::render

extern "C" __attribute__((visibility("default"))) const pera::render::RendererPlugin*
pera_renderer_plugin() {
  return &pera::render::kPlugin;
}

static_assert(std::is_same_v<decltype(pera_renderer_plugin), pera::render::RendererPluginEntry>,
              "the entry point must have the type the loader casts it to");
