// A picture of a recorded run at a time t: the arm from the URDF's visual meshes posed by
// forward kinematics at the recorded q, a floor grid and the base axes, the desired
// end-effector path (the whole of it, dashed) and the actual trace up to t (solid), a legend,
// and the time and tracking error as text.
#pragma once

#include <string>
#include <vector>

#include "pera/app/recorded_table.hpp"
#include "pera/app/scenario.hpp"
#include "pera/render/camera.hpp"
#include "pera/render/end_effector_paths.hpp"
#include "pera/render/image.hpp"
#include "pera/render/scene.hpp"
#include "pera/render/scene_renderer.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

struct PictureStyle {
  Colour background{0.97f, 0.97f, 0.98f, 1.0f};
  Colour desired{0.05f, 0.35f, 0.95f, 1.0f};  ///< blue, dashed
  float desired_width_px = 2.5f;
  Colour actual{0.85f, 0.08f, 0.15f, 1.0f};  ///< red, solid
  float actual_width_px = 4.0f;
  /// Dashes of the desired path are cut by time: dash k covers
  /// [k dash_period_s, (k + dash_on_fraction) dash_period_s). With a period that divides the
  /// circle's, every lap puts its dashes on the same spots.
  double dash_period_s = 0.25;
  double dash_on_fraction = 0.6;
  /// Paths are drawn through one recorded row every trace_step_s (plus the row at t): at 1 ms
  /// recording that is every 5th row, still below a pixel between points at 1280x720.
  double trace_step_s = 0.005;
  /// The side view's plane is fitted to the desired path from this time on: after an approach
  /// phase, which leaves the circle's plane [s].
  double plane_fit_from_s = 0.0;
  Colour grid{0.80f, 0.81f, 0.84f, 1.0f};
  float grid_width_px = 1.0f;
  double grid_spacing = 0.1;      ///< [m]
  double grid_half_extent = 1.0;  ///< [m] around the base
  double axis_length = 0.15;      ///< [m]
  float axis_width_px = 3.0f;
  Colour text{0.08f, 0.08f, 0.10f, 1.0f};
};

/// What to draw; tests hide parts to look at one thing.
struct PictureLayers {
  bool arm = true;
  bool actual = true;
  bool desired = true;
  bool floor = true;
  bool axes = true;
  bool overlay = true;
};

class RunPicture {
 public:
  /// `robot` must outlive this object. Uploads the robot's visual meshes and computes the
  /// end-effector paths of `table` once. Throws RenderError or std::runtime_error.
  RunPicture(const urdf::RobotDescription& robot, const app::RecordedTable& table, int width,
             int height, const PictureStyle& style = {});

  const EndEffectorPaths& paths() const { return paths_; }
  double start_time() const { return paths_.t.empty() ? 0.0 : paths_.t.front(); }
  double end_time() const { return paths_.t.empty() ? 0.0 : paths_.t.back(); }
  double floor_height() const { return floor_z_; }

  /// The camera of a view ("3d" or "side") as the snapshot spec asks, framed on this run.
  Camera camera(const std::string& view, const app::SnapshotSpec& spec) const;
  /// Everything the default framing keeps in the picture: the paths and the arm at the first
  /// and the last recorded row.
  const std::vector<Eigen::Vector3d>& content() const { return content_; }

  /// The scene at time t (the last recorded row at or before t).
  Scene scene(double t, const PictureLayers& layers, const std::string& title);
  void render(double t, const Camera& camera, const PictureLayers& layers, const std::string& title,
              Image& out);

 private:
  struct Part {
    int link;
    int mesh;
    Colour colour;
  };
  void add_overlay(Scene& scene, std::size_t row, const std::string& title);

  const urdf::RobotDescription& robot_;
  PictureStyle style_;
  SceneRenderer renderer_;
  std::vector<Part> parts_;
  EndEffectorPaths paths_;
  std::vector<Vector> q_, e_;  // per row
  std::vector<Eigen::Vector3d> content_;
  double floor_z_ = 0.0;
  std::size_t stride_ = 1;
};

}  // namespace pera::render
