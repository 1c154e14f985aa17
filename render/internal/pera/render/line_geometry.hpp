// Wide lines as triangles. Core-profile OpenGL draws lines only one pixel wide, and smooth
// lines would be a second anti-aliasing path; so each segment becomes a screen-aligned quad,
// built in clip space, which multisampling anti-aliases like any triangle.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "pera/render/scene.hpp"

namespace pera::render {

struct LineVertex {
  float clip[4];  ///< clip-space position
  float rgba[4];
};

/// Appends two triangles per segment of `line` to `out`. Each quad extends half a width past
/// both ends (square caps), so consecutive segments overlap at the joints and leave no gap.
/// Segments with an end behind the near plane are dropped. `depth_bias` (in NDC units) pulls
/// the line towards the eye so that it is not lost in the surface it lies on.
void append_line_quads(const Polyline& line, const Eigen::Matrix4d& view_projection, int width_px,
                       int height_px, double depth_bias, std::vector<LineVertex>& out);

}  // namespace pera::render
