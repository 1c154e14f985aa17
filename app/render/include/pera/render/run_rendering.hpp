// Pictures of a run folder: the snapshots a scenario asks for (output.snapshots) and frame
// sequences, written as PNG files under the run folder. Used by `pera run` after it writes the
// folder and by `pera render`, which re-renders from trajectory.csv without simulating.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pera/app/recorded_table.hpp"
#include "pera/app/scenario.hpp"
#include "pera/render/run_picture.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

/// The URDF the pictures show when the plant is not a URDF robot: the PERA's
/// (assets/pera/pera.urdf of this source tree), whose kinematics are the paper model's
/// (DESIGN.md, "The PERA models").
std::string default_robot_urdf();

/// The robot a scenario's pictures show: the plant's URDF robot if it has one, else the PERA.
std::shared_ptr<const urdf::RobotDescription> robot_to_draw(const app::Scenario& scenario);

/// The picture style for a scenario: for a circle, dashes that divide its period (40 a lap),
/// so the laps overlay dash on dash; the side view's plane fitted after the approach phase.
PictureStyle picture_style_for(const app::Scenario& scenario);

struct SnapshotRequest {
  double time = 0.0;  ///< [s]
  std::string view;   ///< "3d" | "side"
  std::string file;   ///< name inside snapshots/, e.g. 3d_t0012.500.png, side_final.png
};

/// The snapshots `spec` asks for in a run recorded up to `end_time`: the given times, every
/// `every` seconds from 0, and the final one, each from every view; in time order, no repeats.
std::vector<SnapshotRequest> snapshot_requests(const app::SnapshotSpec& spec, double end_time);

struct RenderTiming {
  int pictures = 0;
  double render_s = 0.0;  ///< building scenes and rendering, summed
  double encode_s = 0.0;  ///< PNG encoding and writing, summed (on the encoder thread for frames)
  double wall_s = 0.0;    ///< the whole call
};

/// Renders and writes run_dir/snapshots/<request.file> for each request. Returns the timing;
/// throws RenderError, DescriptionError or std::runtime_error.
RenderTiming render_snapshots(const std::string& run_dir, const app::Scenario& scenario,
                              const app::RecordedTable& table,
                              const std::vector<SnapshotRequest>& requests);

/// Writes run_dir/frames/frame_00000.png ... at `fps` frames a second of simulated time, from
/// one view. A second thread encodes frame k while frame k+1 renders.
RenderTiming render_frames(const std::string& run_dir, const app::Scenario& scenario,
                           const app::RecordedTable& table, double fps, const std::string& view);

}  // namespace pera::render
