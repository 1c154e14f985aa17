#include "pera/render/view_framing.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace pera::render {

namespace {

// Content fills at most 1/1.15 of the picture: room for the overlay and a visible border.
constexpr double kMargin = 1.15;

Eigen::Vector3d box_centre(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 0.5 * (lo + hi);
}

// Picture-up: world z made orthogonal to the view direction (y if looking along z).
Eigen::Vector3d picture_up(const Eigen::Vector3d& forward) {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(forward.dot(up)) > 0.99) up = Eigen::Vector3d::UnitY();
  return (up - forward.dot(up) * forward).normalized();
}

}  // namespace

Eigen::Vector3d fit_plane_normal(const std::vector<Eigen::Vector3d>& points,
                                 const Eigen::Vector3d& fallback) {
  if (points.size() < 3) return fallback.normalized();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  covariance /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  // A plane needs two directions of real spread: the middle eigenvalue at least 1e-6 of the
  // largest (a circle of 0.2 m gives 1; a hold trajectory's single point gives 0).
  if (!(lambda(2) > 1e-12) || lambda(1) < 1e-6 * lambda(2)) return fallback.normalized();
  return eig.eigenvectors().col(0).normalized();
}

Camera frame_3d_view(const scenario::Camera3dSpec& spec,
                     const std::vector<Eigen::Vector3d>& content, int width, int height) {
  Camera c;
  c.projection = Camera::Projection::kPerspective;
  c.width = width;
  c.height = height;
  c.fov_y_rad = spec.fov_deg * std::numbers::pi / 180.0;
  const double az = spec.azimuth_deg * std::numbers::pi / 180.0;
  const double el = spec.elevation_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d to_eye(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
  c.target = spec.target ? *spec.target : box_centre(content);
  const Eigen::Vector3d forward = -to_eye;
  c.up = picture_up(forward);
  double distance = 1.0;
  if (spec.distance) {
    distance = *spec.distance;
  } else {
    // Smallest distance at which each point is inside the frustum: |lateral| <= tan(fov/2) *
    // depth, with depth = distance + (point beyond the target along the view).
    const Eigen::Vector3d side = forward.cross(c.up).normalized();
    const double tan_y = std::tan(c.fov_y_rad / 2.0) / kMargin;
    const double tan_x = tan_y * c.aspect();
    for (const auto& p : content) {
      const Eigen::Vector3d r = p - c.target;
      const double beyond = r.dot(forward);
      distance = std::max(distance, std::abs(r.dot(side)) / tan_x - beyond);
      distance = std::max(distance, std::abs(r.dot(c.up)) / tan_y - beyond);
    }
  }
  c.eye = c.target + distance * to_eye;
  c.near_plane = std::max(0.01, 0.05 * distance);
  c.far_plane = 20.0 * distance;
  return c;
}

Camera frame_side_view(const scenario::CameraSideSpec& spec, const Eigen::Vector3d& normal,
                       const std::vector<Eigen::Vector3d>& content, int width, int height) {
  Camera c;
  c.projection = Camera::Projection::kOrthographic;
  c.width = width;
  c.height = height;
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d forward = -n;
  c.up = picture_up(forward);
  const Eigen::Vector3d side = forward.cross(c.up).normalized();
  // Centre of the content's extent in the picture plane (and along the view for the depth).
  double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0, lo_d = 0, hi_d = 0;
  if (!content.empty()) {
    lo_x = lo_y = lo_d = 1e300;
    hi_x = hi_y = hi_d = -1e300;
    for (const auto& p : content) {
      lo_x = std::min(lo_x, p.dot(side));
      hi_x = std::max(hi_x, p.dot(side));
      lo_y = std::min(lo_y, p.dot(c.up));
      hi_y = std::max(hi_y, p.dot(c.up));
      lo_d = std::min(lo_d, p.dot(n));
      hi_d = std::max(hi_d, p.dot(n));
    }
  }
  c.target = spec.target ? *spec.target
                         : Eigen::Vector3d(0.5 * (lo_x + hi_x) * side + 0.5 * (lo_y + hi_y) * c.up +
                                           0.5 * (lo_d + hi_d) * n);
  if (spec.height) {
    c.ortho_height = *spec.height;
  } else {
    const Eigen::Vector3d t = c.target;
    double half_x = 0.05, half_y = 0.05;
    for (const auto& p : content) {
      half_x = std::max(half_x, std::abs((p - t).dot(side)));
      half_y = std::max(half_y, std::abs((p - t).dot(c.up)));
    }
    c.ortho_height = 2.0 * kMargin * std::max(half_y, half_x / c.aspect());
  }
  // The eye sits well outside the content along the normal; the depth range covers it all.
  const double depth = std::max(1.0, 2.0 * (hi_d - lo_d) + 1.0);
  c.eye = c.target + depth * n;
  c.near_plane = 0.01;
  c.far_plane = 3.0 * depth;
  return c;
}

}  // namespace pera::render
