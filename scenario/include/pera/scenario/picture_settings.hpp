// What pictures of a run to make and how to frame them (output.snapshots of a scenario). Owned
// by the scenario (plain data, header-only), read by the renderer, which links nothing of the
// scenario for it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace pera::scenario {

/// The least time between the recorded rows the pictures trace the end-effector's paths through
/// [s]: PictureStyle::trace_step_s's default, and the spacing of the rows a run keeps for its
/// snapshots (PictureRows).
inline constexpr double kTraceStep = 0.005;

/// The perspective view (`3d`): an oblique look at the arm; unset values are framed
/// automatically from the arm and the paths.
struct Camera3dSpec {
  std::optional<Eigen::Vector3d> target;  ///< point looked at [m]
  double azimuth_deg = -140.0;            ///< about z, from +x, of the eye seen from the target
  double elevation_deg = 20.0;            ///< above the horizontal
  std::optional<double> distance;         ///< eye to target [m]
  double fov_deg = 35.0;                  ///< vertical field of view
};

/// The orthographic view (`side`) along the normal of the desired path's plane.
struct CameraSideSpec {
  std::optional<Eigen::Vector3d> target;  ///< centre of the picture [m]
  std::optional<double> height;           ///< visible height [m]
  /// From the target towards the eye (any length but 0): the view looks along its opposite.
  /// Unset: the normal of the plane fitted to the desired path, from the path's side.
  std::optional<Eigen::Vector3d> direction;
};

/// Pictures of the run: at given times, every `every` seconds, and/or at the end with the whole
/// trace, from each of `views`, written to <run folder>/snapshots/.
struct SnapshotSpec {
  std::vector<double> times;  ///< [s]
  double every = 0.0;         ///< [s], 0: none
  bool final = true;
  std::vector<std::string> views{"3d", "side"};
  int width = 1280;  ///< [px]
  int height = 720;  ///< [px]
  Camera3dSpec camera_3d;
  CameraSideSpec camera_side;
};

}  // namespace pera::scenario
