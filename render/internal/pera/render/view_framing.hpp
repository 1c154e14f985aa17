// The two views of the paper's Fig. 2, framed to show what a run covers: `3d`, a perspective
// look from an oblique direction (Fig. 2a), and `side`, an orthographic look along the normal
// of the plane the desired path lies in (Fig. 2b), so that the circle shows as a circle.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "pera/render/camera.hpp"
#include "pera/scenario/picture_settings.hpp"

namespace pera::render {

/// Unit normal of the least-squares plane through `points` (the eigenvector of their
/// covariance with the smallest eigenvalue). `fallback` when the points do not span a plane
/// (fewer than three, or all on a line or one spot).
Eigen::Vector3d fit_plane_normal(const std::vector<Eigen::Vector3d>& points,
                                 const Eigen::Vector3d& fallback);

/// Perspective camera from the spec's direction; target and distance, when the spec leaves
/// them open, chosen so that every point of `content` is inside the picture with a margin.
Camera frame_3d_view(const scenario::Camera3dSpec& spec,
                     const std::vector<Eigen::Vector3d>& content, int width, int height);

/// Orthographic camera looking along `normal` (towards -normal, from the side it points to),
/// world z up in the picture; centre and height, when open, fitted to `content`.
Camera frame_side_view(const scenario::CameraSideSpec& spec, const Eigen::Vector3d& normal,
                       const std::vector<Eigen::Vector3d>& content, int width, int height);

}  // namespace pera::render
