#include "pera/render/run_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pera/render/font_locator.hpp"
#include "pera/render/render_error.hpp"
#include "pera/render/view_framing.hpp"

namespace pera::render {

namespace {

std::string format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// The style's numbers that become counts and loops (grid lines, dashes, trace points) must be
// positive and give a bounded count: a style is code, not input, but a wrong one must not turn
// into an endless loop or an out-of-range conversion.
void check_style(const PictureStyle& style) {
  const double grid_lines = 2.0 * style.grid_half_extent / style.grid_spacing;
  if (!(style.grid_spacing > 0.0 && style.grid_half_extent >= 0.0 && grid_lines <= 1e4)) {
    throw RenderError("picture style: the floor grid needs a spacing > 0 and at most 1e4 lines");
  }
  if (!(style.dash_period_s > 0.0 && style.trace_step_s > 0.0)) {
    throw RenderError("picture style: dash_period_s and trace_step_s must be > 0");
  }
}

}  // namespace

RunPicture::RunPicture(const urdf::RobotDescription& robot, const sim::RecordedTable& table,
                       int width, int height, const PictureStyle& style)
    : robot_(robot),
      style_(style),
      renderer_(width, height, find_font()),
      paths_(compute_end_effector_paths(robot, table, end_effector_link(robot))) {
  if (table.rows() == 0) throw RenderError("the trajectory has no rows to render");
  check_style(style_);
  const int n = robot.dof();
  const bool has_error = [&] {
    try {
      table.column_index("e1_rad");
      return true;
    } catch (const std::out_of_range&) {
      return false;
    }
  }();
  for (std::size_t r = 0; r < table.rows(); ++r) {
    q_.push_back(joint_row(table, r, "q", n));
    e_.push_back(has_error ? joint_row(table, r, "e", n) : Vector::Zero(n));
  }
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    for (const urdf::Geometry& g : robot.links()[l].visuals) {
      parts_.push_back({static_cast<int>(l), renderer_.add_mesh(g.mesh), g.rgba});
    }
  }
  if (paths_.t.size() > 1) {
    const double row_dt =
        (paths_.t.back() - paths_.t.front()) / static_cast<double>(paths_.t.size() - 1);
    // Range-checked before the conversion: rows a hair apart make the ratio huge or infinite
    // (and a stride past the last row draws what the last row would).
    const double steps = std::floor(style_.trace_step_s / row_dt + 1e-9);
    const auto rows = static_cast<double>(paths_.t.size());
    stride_ = steps >= rows ? paths_.t.size() : static_cast<std::size_t>(std::max(1.0, steps));
  }

  // Framing content: both paths and the arm's surface at the first and last recorded rows
  // (every 8th vertex is plenty to bound the meshes).
  content_ = paths_.desired;
  content_.insert(content_.end(), paths_.actual.begin(), paths_.actual.end());
  double lowest = 1e300;
  for (const auto& p : content_) lowest = std::min(lowest, p.z());
  for (std::size_t row : {std::size_t{0}, q_.size() - 1}) {
    const std::vector<Eigen::Isometry3d> poses = robot.link_poses(q_[row]);
    for (const Part& part : parts_) {
      const auto& link = robot.links()[static_cast<std::size_t>(part.link)];
      for (const urdf::Geometry& g : link.visuals) {
        for (std::size_t v = 0; v < g.mesh.vertices.size(); v += 8) {
          const Eigen::Vector3d p =
              poses[static_cast<std::size_t>(part.link)] * g.mesh.vertices[v].cast<double>();
          content_.push_back(p);
          lowest = std::min(lowest, p.z());
        }
      }
    }
  }
  // The floor a little below everything the run shows, on a whole grid line.
  floor_z_ = std::floor((lowest - 0.05) / style_.grid_spacing) * style_.grid_spacing;
}

Camera RunPicture::camera(const std::string& view, const scenario::SnapshotSpec& spec) const {
  if (view == "3d") return frame_3d_view(spec.camera_3d, content_, spec.width, spec.height);
  if (view == "side") {
    if (spec.camera_side.direction) {
      return frame_side_view(spec.camera_side, *spec.camera_side.direction, content_, spec.width,
                             spec.height);
    }
    // The circle of the paper lies close to a plane x = const; its fitted normal is the side
    // view's direction (x when the desired path is a single point, a hold trajectory).
    std::vector<Eigen::Vector3d> on_path;
    for (std::size_t r = 0; r < paths_.t.size(); ++r) {
      if (paths_.t[r] >= style_.plane_fit_from_s - 1e-9) on_path.push_back(paths_.desired[r]);
    }
    if (on_path.empty()) on_path = paths_.desired;  // a run that ended inside the approach
    Eigen::Vector3d normal = fit_plane_normal(on_path, -Eigen::Vector3d::UnitX());
    // Look from the side the path lies on, as seen from the base: the circle in front of the arm.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : on_path) centre += p;
    centre /= static_cast<double>(on_path.size());
    if (normal.dot(centre) < 0.0) normal = -normal;
    return frame_side_view(spec.camera_side, normal, content_, spec.width, spec.height);
  }
  throw RenderError("unknown view '" + view + "' (expected 3d or side)");
}

Scene RunPicture::scene(double t, const PictureLayers& layers, const std::string& title) {
  Scene s;
  s.background = style_.background;
  const std::size_t row = paths_.row_at(t);

  if (layers.arm) {
    const std::vector<Eigen::Isometry3d> poses = robot_.link_poses(q_[row]);
    for (const Part& p : parts_) {
      s.meshes.push_back({p.mesh, poses[static_cast<std::size_t>(p.link)], p.colour});
    }
  }
  if (layers.floor) {
    const double h = style_.grid_half_extent;
    // At most 1e4: check_style bounded it.
    const int lines = static_cast<int>(std::lround(2.0 * h / style_.grid_spacing));
    for (int i = 0; i <= lines; ++i) {
      const double c = -h + i * style_.grid_spacing;
      s.lines.push_back({{{c, -h, floor_z_}, {c, h, floor_z_}}, style_.grid, style_.grid_width_px});
      s.lines.push_back({{{-h, c, floor_z_}, {h, c, floor_z_}}, style_.grid, style_.grid_width_px});
    }
  }
  if (layers.axes) {
    const Eigen::Vector3d o = Eigen::Vector3d::Zero();
    const double l = style_.axis_length;
    s.lines.push_back({{o, {l, 0, 0}}, {0.85f, 0.20f, 0.20f, 1.0f}, style_.axis_width_px});
    s.lines.push_back({{o, {0, l, 0}}, {0.20f, 0.65f, 0.25f, 1.0f}, style_.axis_width_px});
    s.lines.push_back({{o, {0, 0, l}}, {0.25f, 0.25f, 0.80f, 1.0f}, style_.axis_width_px});
  }
  // The trace first and the dashes over it: where the arm tracks well the two coincide, and the
  // wider red trace then shows on both sides of the blue dashes and in their gaps.
  if (layers.actual) {
    Polyline trace{{}, style_.actual, style_.actual_width_px};
    for (std::size_t r = 0; r <= row; r += stride_) trace.points.push_back(paths_.actual[r]);
    if (row % stride_ != 0) trace.points.push_back(paths_.actual[row]);
    if (trace.points.size() == 1) trace.points.push_back(trace.points.front());  // a dot at t0
    s.lines.push_back(std::move(trace));
  }
  if (layers.desired) {
    const double period = style_.dash_period_s;
    const double on = style_.dash_on_fraction * period;
    Polyline dash{{}, style_.desired, style_.desired_width_px};
    // Dash numbers stay doubles: a long run's time over a short dash period may not fit a long.
    double current = -1.0;
    auto flush = [&] {
      if (dash.points.size() >= 2) s.lines.push_back(dash);
      dash.points.clear();
    };
    for (std::size_t r = 0; r < paths_.t.size(); ++r) {
      const double tr = paths_.t[r];
      const double k = std::floor(tr / period + 1e-9);
      const bool in_dash = tr - k * period < on - 1e-9;
      if (!in_dash || k != current) flush();
      if (!in_dash) continue;
      current = k;
      // Keep every stride-th row, and the rows that start and end a dash exactly.
      const bool last_of_dash =
          r + 1 == paths_.t.size() || paths_.t[r + 1] - k * period >= on - 1e-9;
      if (dash.points.empty() || r % stride_ == 0 || last_of_dash) {
        dash.points.push_back(paths_.desired[r]);
      }
    }
    flush();
  }
  if (layers.overlay) add_overlay(s, row, title);
  return s;
}

void RunPicture::add_overlay(Scene& s, std::size_t row, const std::string& title) {
  const float scale = static_cast<float>(renderer_.height()) / 720.0f;
  const int big = std::max(10, static_cast<int>(std::lround(20.0f * scale)));
  const int small = std::max(9, static_cast<int>(std::lround(17.0f * scale)));
  const float left = 18.0f * scale;
  float y = 30.0f * scale;
  const float line = 1.45f * static_cast<float>(big);
  if (!title.empty()) {
    s.texts.push_back({title, left, y, big, style_.text});
    y += line;
  }
  s.texts.push_back({"t = " + format("%.3f", paths_.t[row]) + " s", left, y, big, style_.text});
  y += line;
  std::string e = "joint error e = [";
  for (Eigen::Index i = 0; i < e_[row].size(); ++i) {
    e += (i ? ", " : "") + format("%+.2e", e_[row](i));
  }
  s.texts.push_back({e + "] rad", left, y, small, style_.text});
  y += 1.4f * static_cast<float>(small);
  const double tip_error = (paths_.actual[row] - paths_.desired[row]).norm();
  s.texts.push_back({"end-effector error |p - p_d| = " + format("%.3f", tip_error * 1e3) + " mm",
                     left, y, small, style_.text});

  // Legend, top right: a line sample and a label per path.
  const std::string labels[2] = {"desired end-effector path", "actual end-effector trace"};
  const int label_w =
      std::max(renderer_.text_width(small, labels[0]), renderer_.text_width(small, labels[1]));
  const float swatch = 44.0f * scale, pad = 10.0f * scale, gap = 10.0f * scale;
  const float row_h = 1.6f * static_cast<float>(small);
  const float box_w = pad + swatch + gap + static_cast<float>(label_w) + pad;
  const float box_h = 2.0f * pad + 2.0f * row_h;
  const float box_x = static_cast<float>(renderer_.width()) - 18.0f * scale - box_w;
  const float box_y = 14.0f * scale;
  s.rects.push_back({box_x - 1, box_y - 1, box_w + 2, box_h + 2, {0.6f, 0.6f, 0.65f, 1.0f}});
  s.rects.push_back({box_x, box_y, box_w, box_h, {1.0f, 1.0f, 1.0f, 0.92f}});
  for (int i = 0; i < 2; ++i) {
    const float cy = box_y + pad + row_h * (static_cast<float>(i) + 0.5f);
    const float sx = box_x + pad;
    if (i == 0) {
      const float w = style_.desired_width_px;
      for (int d = 0; d < 4; ++d) {  // dashed, 60% on as in the picture
        const float x0 = sx + static_cast<float>(d) * swatch / 4.0f;
        s.rects.push_back({x0, cy - w / 2, 0.6f * swatch / 4.0f, w, style_.desired});
      }
    } else {
      const float w = style_.actual_width_px;
      s.rects.push_back({sx, cy - w / 2, swatch, w, style_.actual});
    }
    s.texts.push_back(
        {labels[i], sx + swatch + gap, cy + 0.35f * static_cast<float>(small), small, style_.text});
  }
}

void RunPicture::render(double t, const Camera& camera, const PictureLayers& layers,
                        const std::string& title, Image& out) {
  renderer_.render(scene(t, layers, title), camera, out);
}

}  // namespace pera::render
