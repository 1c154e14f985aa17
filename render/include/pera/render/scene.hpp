// What one picture shows, independent of OpenGL: lit meshes at world poses, polylines of a
// given pixel width, and a 2D overlay (rectangles and text in pixel coordinates).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace pera::render {

using Colour = Eigen::Vector4f;  ///< linear RGBA in [0, 1]

struct MeshDraw {
  int mesh = -1;                                           ///< id from SceneRenderer::add_mesh
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< mesh frame -> world
  Colour colour{0.7f, 0.7f, 0.7f, 1.0f};
};

/// A connected line through `points` (world, metres), `width_px` wide on screen whatever the
/// distance, so that a trace reads the same in a perspective and an orthographic view.
struct Polyline {
  std::vector<Eigen::Vector3d> points;
  Colour colour{0.0f, 0.0f, 0.0f, 1.0f};
  float width_px = 2.0f;
};

/// An axis-aligned rectangle of the overlay; pixel coordinates, y down from the top.
struct OverlayRect {
  float x = 0, y = 0, width = 0, height = 0;
  Colour colour{1.0f, 1.0f, 1.0f, 1.0f};
};

/// A line of text; (x, y) is the left end of the baseline in pixels, y down from the top.
struct OverlayText {
  std::string text;  ///< ASCII
  float x = 0, y = 0;
  int size_px = 18;
  Colour colour{0.0f, 0.0f, 0.0f, 1.0f};
};

struct Scene {
  Colour background{1.0f, 1.0f, 1.0f, 1.0f};
  /// Direction the key light shines from (towards the light), world frame.
  Eigen::Vector3d key_light = Eigen::Vector3d(-0.4, -0.6, 0.7).normalized();
  float ambient = 0.35f;  ///< fraction of the material colour lit without the key light
  std::vector<MeshDraw> meshes;
  /// Depth-tested against the meshes, drawn after them and over each other in list order.
  std::vector<Polyline> lines;
  std::vector<OverlayRect> rects;  ///< drawn over everything, in order, then the texts
  std::vector<OverlayText> texts;
};

}  // namespace pera::render
