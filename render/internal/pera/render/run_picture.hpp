// A picture of a recorded run at a time t: the arm from the URDF's visual meshes posed by
// forward kinematics at the recorded q, a floor grid and the base axes, the desired
// end-effector path (the whole of it, dashed) and the actual trace up to t (solid), a legend,
// and the time and tracking error as text.
#pragma once

#include <string>
#include <vector>

#include "pera/render/camera.hpp"
#include "pera/render/end_effector_paths.hpp"
#include "pera/render/image.hpp"
#include "pera/render/picture_style.hpp"
#include "pera/render/scene.hpp"
#include "pera/render/scene_renderer.hpp"
#include "pera/scenario/picture_settings.hpp"
#include "pera/sim/recorded_table.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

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
  RunPicture(const urdf::RobotDescription& robot, const sim::RecordedTable& table, int width,
             int height, const PictureStyle& style = {});

  const EndEffectorPaths& paths() const { return paths_; }
  double start_time() const { return paths_.t.empty() ? 0.0 : paths_.t.front(); }
  double end_time() const { return paths_.t.empty() ? 0.0 : paths_.t.back(); }
  double floor_height() const { return floor_z_; }

  /// The camera of a view ("3d" or "side") as the snapshot spec asks, framed on this run.
  Camera camera(const std::string& view, const scenario::SnapshotSpec& spec) const;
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
