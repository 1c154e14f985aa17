#include "pera/render/line_geometry.hpp"

#include <cmath>

namespace pera::render {

void append_line_quads(const Polyline& line, const Eigen::Matrix4d& view_projection, int width_px,
                       int height_px, double depth_bias, std::vector<LineVertex>& out) {
  const std::size_t n = line.points.size();
  if (n < 2) return;
  std::vector<Eigen::Vector4d> clip(n);
  for (std::size_t i = 0; i < n; ++i) clip[i] = view_projection * line.points[i].homogeneous();
  // Half a pixel in NDC is 1/width (x) and 1/height (y).
  const double half_w = 0.5 * line.width_px;
  const Eigen::Vector2d px_to_ndc(2.0 / width_px, 2.0 / height_px);
  auto push = [&](const Eigen::Vector4d& c, const Eigen::Vector2d& offset_px) {
    LineVertex v;
    // Offsets are in pixels of the NDC plane: scaled by w so they survive the divide.
    v.clip[0] = static_cast<float>(c.x() + offset_px.x() * px_to_ndc.x() * c.w());
    v.clip[1] = static_cast<float>(c.y() + offset_px.y() * px_to_ndc.y() * c.w());
    v.clip[2] = static_cast<float>(c.z() - depth_bias * c.w());
    v.clip[3] = static_cast<float>(c.w());
    for (int k = 0; k < 4; ++k) v.rgba[k] = line.colour[k];
    out.push_back(v);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector4d& a = clip[i];
    const Eigen::Vector4d& b = clip[i + 1];
    if (!(a.w() > 1e-9) || !(b.w() > 1e-9)) continue;
    // Direction in pixels on screen.
    const Eigen::Vector2d pa(a.x() / a.w() / px_to_ndc.x(), a.y() / a.w() / px_to_ndc.y());
    const Eigen::Vector2d pb(b.x() / b.w() / px_to_ndc.x(), b.y() / b.w() / px_to_ndc.y());
    Eigen::Vector2d d = pb - pa;
    const double length = d.norm();
    if (length < 1e-9) {
      d = Eigen::Vector2d::UnitX();  // a dot: draw a square of the line's width
    } else {
      d /= length;
    }
    const Eigen::Vector2d along = d * half_w;
    const Eigen::Vector2d across(-d.y() * half_w, d.x() * half_w);
    push(a, -along + across);
    push(a, -along - across);
    push(b, along + across);
    push(b, along + across);
    push(a, -along - across);
    push(b, along - across);
  }
}

}  // namespace pera::render
