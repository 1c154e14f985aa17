// Pictures of a run folder: the snapshots a run asks for (output.snapshots) and frame
// sequences, written as PNG files under the run folder, and videos (MP4). Called through the
// renderer plugin (renderer_plugin.hpp) by `pera run` after it writes the folder and by `pera
// render`, which re-renders from trajectory.csv without simulating.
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

/// Renders and writes run.run_dir/snapshots/<request.file> for each request. `robot` is a
/// parsed description; its meshes are loaded here. Returns the timing; throws RenderError,
/// DescriptionError or std::runtime_error.
RenderTiming render_snapshots(const RunToDraw& run, const sim::RecordedTable& table,
                              const urdf::RobotDescription& robot,
                              const std::vector<scenario::SnapshotRequest>& requests);

/// Writes run.run_dir/frames/frame_00000.png ... at `fps` frames a second of simulated time,
/// from one view. A second thread encodes frame k while frame k+1 renders.
RenderTiming render_frames(const RunToDraw& run, const sim::RecordedTable& table,
                           const urdf::RobotDescription& robot, double fps,
                           const std::string& view);

/// Writes run.run_dir/<video_file_name(view)>, an MP4 (H.264) of frames at request.fps a second
/// of simulated time (the frames render_frames draws), encoded on a second thread while the next
/// frame renders; no PNG is written. The file appears complete or not at all. Throws
/// RenderInterrupted when request.stop is set (the temporary file removed), VideoError,
/// RenderError or std::runtime_error.
RenderTiming render_video(const RunToDraw& run, const sim::RecordedTable& table,
                          const urdf::RobotDescription& robot,
                          const scenario::VideoRequest& request);

}  // namespace pera::render
