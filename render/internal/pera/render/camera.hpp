// A pinhole or orthographic camera: where it is, where it looks, and the OpenGL matrices that
// follow (right-handed world, clip space in [-1, 1]^3). Tests project points with these same
// matrices to know where things must appear in a picture.
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace pera::render {

struct Camera {
  enum class Projection { kPerspective, kOrthographic };

  Projection projection = Projection::kPerspective;
  Eigen::Vector3d eye{2.0, -2.0, 1.0};
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< need not be orthogonal to the view line
  double fov_y_rad = 0.6;                         ///< perspective: vertical field of view
  double ortho_height = 1.0;                      ///< orthographic: visible height [m]
  double near_plane = 0.05;                       ///< [m] in front of the eye
  double far_plane = 20.0;                        ///< [m]
  int width = 1280;                               ///< [px]
  int height = 720;                               ///< [px]

  double aspect() const { return static_cast<double>(width) / height; }
  Eigen::Matrix4d view_matrix() const;
  Eigen::Matrix4d projection_matrix() const;
  Eigen::Matrix4d view_projection() const { return projection_matrix() * view_matrix(); }

  /// Pixel coordinates of a world point: x to the right from the left edge, y down from the top
  /// edge, so pixel (i, j) covers [i, i+1) x [j, j+1). Empty behind the eye.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world) const;
  /// Unit vector from the eye towards the target.
  Eigen::Vector3d forward() const { return (target - eye).normalized(); }
};

}  // namespace pera::render
