#include "pera/render/camera.hpp"

#include <cmath>

namespace pera::render {

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d f = forward();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(eye);
  v(1, 3) = -u.dot(eye);
  v(2, 3) = f.dot(eye);
  return v;
}

Eigen::Matrix4d Camera::projection_matrix() const {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double n = near_plane, f = far_plane;
  if (projection == Projection::kPerspective) {
    const double t = 1.0 / std::tan(fov_y_rad / 2.0);
    p(0, 0) = t / aspect();
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
  } else {
    const double half_h = ortho_height / 2.0;
    const double half_w = half_h * aspect();
    p(0, 0) = 1.0 / half_w;
    p(1, 1) = 1.0 / half_h;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  }
  return p;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = view_projection() * world.homogeneous();
  if (!(clip.w() > 0.0)) return std::nullopt;
  const double x_ndc = clip.x() / clip.w();
  const double y_ndc = clip.y() / clip.w();
  // NDC -1..1 spans the whole viewport; rows count down from the top (the image's row order).
  return Eigen::Vector2d((x_ndc + 1.0) * 0.5 * width, (1.0 - y_ndc) * 0.5 * height);
}

}  // namespace pera::render
