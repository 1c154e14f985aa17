// Shared helpers of the render tests: simple meshes, synthetic recordings of the paper's circle,
// the PERA's forward kinematics written out from docs/pera_models.md (independent of the URDF
// loader and the renderer), and pixel measurements.
#pragma once

#include <png.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "pera/planning/circle_trajectory.hpp"
#include "pera/render/image.hpp"
#include "pera/render/scene.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/sim/recorded_table.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render::testing {

// Rendering must work headless: no X server to find even if the test runner has one.
inline void forget_display() { unsetenv("DISPLAY"); }

inline std::string pera_urdf() { return std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"; }

// Width and height of a PNG file as libpng reads it back ({0, 0} if it cannot).
inline std::pair<unsigned, unsigned> png_size(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return {0, 0};
  const std::pair<unsigned, unsigned> size{image.width, image.height};
  png_image_free(&image);
  return size;
}

// An axis-aligned box with per-face normals, centred at the origin.
inline urdf::TriangleMesh box_mesh(const Eigen::Vector3f& half) {
  urdf::TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      Eigen::Vector3f u = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      const Eigen::Vector3f v = n.cross(u);
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      const float cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        m.vertices.push_back((n + cu[k] * u + cv[k] * v).cwiseProduct(half));
        m.normals.push_back(n);
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
  }
  return m;
}

// docs/pera_models.md, "Kinematics that reproduce V": R1 = Ry(q1), R2 = R1 Rz(q2), R3 = R2 Ry(q3);
// elbow = R2 (0,0,-L1); a point at distance d below the elbow on the forearm = elbow + R3 (0,0,-d).
constexpr double kL1 = 0.32, kL2 = 0.48;

inline Eigen::Vector3d forearm_point(const Eigen::Vector3d& q, double d) {
  const Eigen::Matrix3d r1 = Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d r2 = r1 * Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d r3 = r2 * Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitY());
  return r2 * Eigen::Vector3d(0, 0, -kL1) + r3 * Eigen::Vector3d(0, 0, -d);
}
inline Eigen::Vector3d tip(const Eigen::Vector3d& q) { return forearm_point(q, kL2); }

// The paper's circle (r = 0.2 m, T = 10 s), recorded every `dt` for `duration`, with the arm at
// q = q_d + offset (so e = offset); the other columns are zero.
inline sim::RecordedTable circle_recording(double duration, const Eigen::Vector3d& offset,
                                           double dt = 1e-3) {
  const planning::CircleTrajectory circle(0.2, 10.0, kL2);
  sim::RecordedTable table(sim::trajectory_columns(3));
  const long rows = std::lround(duration / dt);
  for (long k = 0; k <= rows; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vector q_d = circle.sample(t).q;
    double* row = table.append_row();
    for (std::size_t c = 0; c < table.cols(); ++c) row[c] = 0.0;
    row[table.column_index("t_s")] = t;
    for (int i = 0; i < 3; ++i) {
      const std::string j = std::to_string(i + 1);
      row[table.column_index("q" + j + "_rad")] = q_d(i) + offset(i);
      row[table.column_index("q_meas" + j + "_rad")] = q_d(i) + offset(i);
      row[table.column_index("q_d" + j + "_rad")] = q_d(i);
      row[table.column_index("e" + j + "_rad")] = offset(i);
    }
  }
  return table;
}

inline Eigen::Vector3d circle_q_d(double t) {
  const planning::CircleTrajectory circle(0.2, 10.0, kL2);
  const Vector q = circle.sample(t).q;
  return {q(0), q(1), q(2)};
}

inline Eigen::Vector3d rgb(const Image& image, int x, int y) {
  const auto p = image.pixel(x, y);
  return Eigen::Vector3d(p[0], p[1], p[2]) / 255.0;
}

inline Eigen::Vector3d rgb(const Colour& c) { return c.head<3>().cast<double>(); }

// Largest channel difference, in 8-bit steps.
inline double channel_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).cwiseAbs().maxCoeff() * 255.0;
}

}  // namespace pera::render::testing
