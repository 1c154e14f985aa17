// Pictures of a run show things where the kinematics and the camera put them. Every expected
// position is computed here from the camera matrices and the PERA's kinematics as
// docs/pera_models.md states them, never read back from the renderer.
#include "pera/render/run_picture.hpp"
#include "pera/urdf/robot_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pera/render/png_writer.hpp"
#include "pera/render/view_framing.hpp"
#include "render_test_support.hpp"

namespace pera::render {
namespace {

using testing::channel_distance;
using testing::rgb;

constexpr int kW = 1280, kH = 720;

class RunPictureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    testing::forget_display();
    robot_ = new urdf::RobotDescription(
        urdf::load_meshes(urdf::RobotDescription::load(testing::pera_urdf())));
  }
  static void TearDownTestSuite() {
    delete robot_;
    robot_ = nullptr;
  }
  static urdf::RobotDescription* robot_;
};
urdf::RobotDescription* RunPictureTest::robot_ = nullptr;

// An oblique perspective view and a side view along -x, set by hand (not the automatic framing).
Camera oblique_camera() {
  Camera c;
  c.width = kW;
  c.height = kH;
  c.eye = {-1.6, -1.5, 0.3};
  c.target = {-0.3, 0.0, -0.35};
  c.fov_y_rad = 0.7;
  return c;
}

Camera side_camera() {
  Camera c;
  c.projection = Camera::Projection::kOrthographic;
  c.width = kW;
  c.height = kH;
  c.eye = {-3.0, 0.0, -0.35};
  c.target = {-0.45, 0.0, -0.35};
  c.ortho_height = 1.0;
  c.near_plane = 0.01;
  c.far_plane = 10.0;
  return c;
}

Eigen::Vector2i pixel_of(const Camera& c, const Eigen::Vector3d& p) {
  const Eigen::Vector2d uv = *c.project(p);
  return {static_cast<int>(std::floor(uv.x())), static_cast<int>(std::floor(uv.y()))};
}

// pixel = s * material + w * white, the shading model's form (diffuse and ambient scale the
// material colour, the highlight adds white). Least squares over the channels not clamped at
// 255; returns the largest residual in 8-bit steps.
double lit_material_residual(const Eigen::Vector3d& pixel, const Eigen::Vector3d& material) {
  Eigen::MatrixXd a(0, 2);
  Eigen::VectorXd b(0);
  for (int c = 0; c < 3; ++c) {
    if (pixel(c) >= 254.5 / 255.0) continue;
    a.conservativeResize(a.rows() + 1, 2);
    b.conservativeResize(b.size() + 1);
    a.row(a.rows() - 1) << material(c), 1.0;
    b(b.size() - 1) = pixel(c);
  }
  if (a.rows() < 2) return 255.0;
  const Eigen::Vector2d sw = a.colPivHouseholderQr().solve(b);
  if (sw(0) <= 0.0) return 255.0;
  return (a * sw - b).cwiseAbs().maxCoeff() * 255.0;
}

TEST_F(RunPictureTest, PointsInsideTheArmProjectOntoArmColouredPixels) {
  const sim::RecordedTable table = testing::circle_recording(2.0, Eigen::Vector3d::Zero());
  RunPicture picture(*robot_, table, kW, kH);
  const Camera camera = oblique_camera();
  PictureLayers arm_only;
  arm_only.actual = arm_only.desired = arm_only.overlay = false;
  PictureLayers no_arm = arm_only;
  no_arm.arm = false;
  const double t = 1.3;
  Image with, without;
  picture.render(t, camera, arm_only, "", with);
  picture.render(t, camera, no_arm, "", without);

  const Eigen::Vector3d q = testing::circle_q_d(t);
  const Eigen::Vector3d silver(0.80, 0.80, 0.82), orange(0.85, 0.55, 0.15);
  struct Probe {
    const char* name;
    Eigen::Vector3d point;
    Eigen::Vector3d material;
  };
  // Centres of solid parts (tools/make_pera_assets.py): the wrist block 0.4325 m down the
  // forearm (the hand), the forearm tube at 0.2475 m; the upper arm's tube at 0.1925 m below the
  // shoulder (upper arm along R2 (0,0,-1)).
  const Eigen::Matrix3d r2 = (Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitZ()))
                                 .toRotationMatrix();
  const Probe probes[] = {
      {"hand (wrist block)", testing::forearm_point(q, 0.4325), silver},
      {"forearm tube", testing::forearm_point(q, 0.2475), silver},
      {"upper arm tube", r2 * Eigen::Vector3d(0, 0, -0.1925), orange},
  };
  for (const Probe& p : probes) {
    const Eigen::Vector2i px = pixel_of(camera, p.point);
    ASSERT_TRUE(px.x() >= 0 && px.x() < kW && px.y() >= 0 && px.y() < kH) << p.name;
    const Eigen::Vector3d c = rgb(with, px.x(), px.y());
    // The arm covers the pixel: it differs clearly from the same picture without the arm.
    EXPECT_GT(channel_distance(c, rgb(without, px.x(), px.y())), 20.0) << p.name;
    // And it is the link's material under the lights: 6 steps allow 8-bit rounding of three
    // channels and the float shading.
    EXPECT_LE(lit_material_residual(c, p.material), 6.0) << p.name << ": " << 255.0 * c.transpose();
  }
}

// Fraction of the desired path's dash centres that have the desired colour within 2 px.
double dash_hit_fraction(RunPicture& picture, const Camera& camera, const PictureStyle& style,
                         double duration, int* dashes) {
  PictureLayers desired_only;
  desired_only.arm = desired_only.actual = false;
  Image image;
  picture.render(duration, camera, desired_only, "", image);
  int hits = 0, count = 0;
  for (long k = 0;; ++k) {
    const double t = (static_cast<double>(k) + 0.5 * style.dash_on_fraction) * style.dash_period_s;
    if (t > duration) break;
    ++count;
    const Eigen::Vector2d uv = *camera.project(testing::tip(testing::circle_q_d(t)));
    bool hit = false;
    for (int dy = -2; dy <= 2 && !hit; ++dy) {
      for (int dx = -2; dx <= 2 && !hit; ++dx) {
        const int x = static_cast<int>(std::floor(uv.x())) + dx;
        const int y = static_cast<int>(std::floor(uv.y())) + dy;
        if (x < 0 || y < 0 || x >= kW || y >= kH) continue;
        // A pixel the 2.5 px wide dash covers fully has the line's colour up to 8-bit rounding
        // (1 step); 3 steps leave room for the resolve's averaging of four equal samples.
        hit = channel_distance(rgb(image, x, y), rgb(style.desired)) <= 3.0;
      }
    }
    hits += hit ? 1 : 0;
  }
  *dashes = count;
  return static_cast<double>(hits) / count;
}

TEST_F(RunPictureTest, DesiredCircleIsDrawnWhereItProjects) {
  PictureStyle style;
  style.dash_period_s = 10.0 / 40.0;  // what picture_style_for gives the 10 s circle
  const sim::RecordedTable table = testing::circle_recording(10.0, Eigen::Vector3d::Zero());
  RunPicture picture(*robot_, table, kW, kH, style);
  for (const Camera& camera : {side_camera(), oblique_camera()}) {
    int dashes = 0;
    const double fraction = dash_hit_fraction(picture, camera, style, 10.0, &dashes);
    EXPECT_EQ(dashes, 40);
    // The grid and the base axes may cross a few dashes in the oblique view.
    EXPECT_GE(fraction, 0.9) << (camera.projection == Camera::Projection::kPerspective ? "3d"
                                                                                       : "side");
  }
}

// Coverage-weighted centroid of the trace colour: an anti-aliased pixel is background and
// line colour mixed in proportion to coverage, so the weight is the mixing fraction.
Eigen::Vector2d trace_centroid(const Image& image, const PictureStyle& style) {
  // Colours as stored in 8 bits: an unquantised background would give every pixel a tiny
  // weight and pull the centroid towards the picture's centre.
  auto stored = [](const Colour& c) -> Eigen::Vector3d {
    return (rgb(c) * 255.0).array().round().matrix() / 255.0;
  };
  const Eigen::Vector3d bg = stored(style.background), line = stored(style.actual);
  const Eigen::Vector3d d = line - bg;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double w = std::clamp((rgb(image, x, y) - bg).dot(d) / d.squaredNorm(), 0.0, 1.0);
      sum += w * Eigen::Vector2d(x + 0.5, y + 0.5);
      weight += w;
    }
  }
  return sum / weight;
}

// Length-weighted centroid of the projected trace (what the rendered line covers).
Eigen::Vector2d projected_centroid(const Camera& camera, const Eigen::Vector3d& offset,
                                   double duration) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double length = 0.0;
  Eigen::Vector2d prev = *camera.project(testing::tip(testing::circle_q_d(0.0) + offset));
  for (int k = 1; k <= 2000; ++k) {
    const double t = duration * k / 2000.0;
    const Eigen::Vector2d p = *camera.project(testing::tip(testing::circle_q_d(t) + offset));
    const double l = (p - prev).norm();
    sum += l * 0.5 * (p + prev);
    length += l;
    prev = p;
  }
  return sum / length;
}

TEST_F(RunPictureTest, TraceMovesByTheProjectedEndEffectorOffset) {
  PictureStyle style;
  PictureLayers trace_only;
  trace_only.arm = trace_only.desired = trace_only.floor = trace_only.axes = trace_only.overlay =
      false;
  // The shoulder pitch off by 0.05 rad: the tip moves ~23 mm (0.46 m lever), ~17 px in the
  // side view (720 px over 1 m).
  const Eigen::Vector3d offset(0.05, 0.0, 0.0);
  const Camera camera = side_camera();
  Image on_path, off_path;
  {
    RunPicture picture(*robot_, testing::circle_recording(10.0, Eigen::Vector3d::Zero()), kW, kH,
                       style);
    picture.render(10.0, camera, trace_only, "", on_path);
  }
  {
    RunPicture picture(*robot_, testing::circle_recording(10.0, offset), kW, kH, style);
    picture.render(10.0, camera, trace_only, "", off_path);
  }
  const Eigen::Vector2d measured = trace_centroid(off_path, style) - trace_centroid(on_path, style);
  const Eigen::Vector2d expected = projected_centroid(camera, offset, 10.0) -
                                   projected_centroid(camera, Eigen::Vector3d::Zero(), 10.0);
  ASSERT_GT(expected.norm(), 10.0);  // the offset is visible at all
  // 0.25 px: the centroid of ~5000 anti-aliased line pixels is far more precise than a pixel;
  // what remains is the square caps at the two ends and the 5 ms sampling of the drawn path.
  EXPECT_NEAR(measured.x(), expected.x(), 0.25);
  EXPECT_NEAR(measured.y(), expected.y(), 0.25);
}

TEST_F(RunPictureTest, SameInputSamePngBytes) {
  const sim::RecordedTable table =
      testing::circle_recording(3.0, Eigen::Vector3d(0.01, 0.0, -0.02));
  scenario::SnapshotSpec spec;
  std::string first;
  for (int round = 0; round < 2; ++round) {
    RunPicture picture(*robot_, table, kW, kH);
    Image image;
    picture.render(2.0, picture.camera("3d", spec), PictureLayers{}, "determinism", image);
    const std::string bytes = encode_png(image);
    if (round == 0)
      first = bytes;
    else
      EXPECT_TRUE(bytes == first) << "two renders of the same input differ";
  }
}

TEST_F(RunPictureTest, SideViewLooksAlongTheFittedNormalOfTheCircle) {
  const sim::RecordedTable table = testing::circle_recording(10.0, Eigen::Vector3d::Zero());
  RunPicture picture(*robot_, table, kW, kH);
  const Eigen::Vector3d n = fit_plane_normal(picture.paths().desired, Eigen::Vector3d::UnitZ());
  // With q1 = 0 the tip is (-L2 sin q3 cos q2, -L2 sin q3 sin q2, -L1 - L2 cos q3): x varies by
  // L2 (1 - cos A) ~ 4% of r, but symmetrically (y -> -y) and in step with z along a lap, so the
  // least-squares plane of a whole lap is exactly x = const: the normal is x up to round-off.
  EXPECT_GT(std::abs(n.x()), 1.0 - 1e-9);
  const Camera side = picture.camera("side", scenario::SnapshotSpec{});
  EXPECT_EQ(side.projection, Camera::Projection::kOrthographic);
  // The circle lies at x < 0, so the eye looks from further out along -x.
  EXPECT_GT(side.forward().x(), 0.99);
  // Everything the framing keeps is inside both pictures.
  for (const Camera& c : {side, picture.camera("3d", scenario::SnapshotSpec{})}) {
    for (const auto& p : picture.content()) {
      const Eigen::Vector2d uv = *c.project(p);
      ASSERT_TRUE(uv.x() >= 0 && uv.x() <= kW && uv.y() >= 0 && uv.y() <= kH) << p.transpose();
    }
  }
}

// camera_side.direction replaces the fitted normal: the eye sits along it from the target, so
// the view looks along its opposite (here down the y axis, across the circle's plane).
TEST_F(RunPictureTest, SideViewDirectionIsTheGivenOne) {
  const sim::RecordedTable table = testing::circle_recording(10.0, Eigen::Vector3d::Zero());
  RunPicture picture(*robot_, table, kW, kH);
  scenario::SnapshotSpec spec;
  spec.camera_side.direction = Eigen::Vector3d(0.0, 2.0, 0.0);
  const Camera side = picture.camera("side", spec);
  EXPECT_LT(side.forward().y(), -1.0 + 1e-12);
  EXPECT_GT((side.eye - side.target).y(), 0.0);
}

TEST_F(RunPictureTest, SideViewPlaneIgnoresTheApproachPhase) {
  // Desired path hanging straight down (q_d = 0, the tip at (0, 0, -0.8), off the circle's
  // plane) for the first 3 s, as during an approach, then the circle.
  sim::RecordedTable table = testing::circle_recording(13.0, Eigen::Vector3d::Zero());
  for (std::size_t r = 0; r < table.rows() && table.at(r, 0) < 3.0; ++r) {
    double* row = const_cast<double*>(table.row(r));
    for (const char* c : {"q_d1_rad", "q_d2_rad", "q_d3_rad"}) row[table.column_index(c)] = 0.0;
  }
  PictureStyle style;
  style.plane_fit_from_s = 3.0;
  RunPicture after_approach(*robot_, table, kW, kH, style);
  EXPECT_GT(after_approach.camera("side", scenario::SnapshotSpec{}).forward().x(), 0.99);
  // Fitting the approach as well tilts the view away from the circle's normal.
  RunPicture whole_path(*robot_, table, kW, kH);
  EXPECT_LT(std::abs(whole_path.camera("side", scenario::SnapshotSpec{}).forward().x()), 0.99);
}

// Times a recording may hold (rows 1e-320 s apart, a row at 1e300 s) make counts that no
// integer holds: the trace's row stride (0.005 s / 1e-320 s is infinite) and the dash numbers
// (1e300 s / 0.25 s) stay range-checked doubles. Under .ci/run's UndefinedBehaviorSanitizer
// (float-cast-overflow) the previous conversions failed here; in every build the scene must
// still hold what the two rows give.
TEST_F(RunPictureTest, ExtremeTimesConvertNothingOutOfRange) {
  const PictureLayers trace_only{false, true, false, false, false, false};
  const PictureLayers desired_only{false, false, true, false, false, false};
  for (const double last : {1e-320, 1e300}) {
    sim::RecordedTable table = testing::circle_recording(1.0, Eigen::Vector3d::Zero(), 1.0);
    ASSERT_EQ(table.rows(), 2u);
    const_cast<double*>(table.row(1))[table.column_index("t_s")] = last;
    RunPicture picture(*robot_, table, 64, 48);
    const Scene trace = picture.scene(last, trace_only, "");
    ASSERT_EQ(trace.lines.size(), 1u) << last;
    EXPECT_EQ(trace.lines[0].points.size(), 2u) << last;  // both rows, whatever the stride
    // 1e-320 s: both rows in the first dash (0 to 0.15 s), one dash of two points; 1e300 s: one
    // row in each of two dashes, and a dash of one point is not drawn.
    const Scene desired = picture.scene(last, desired_only, "");
    ASSERT_EQ(desired.lines.size(), last < 1.0 ? 1u : 0u) << last;
    if (last < 1.0) {
      EXPECT_EQ(desired.lines[0].points.size(), 2u);
    }
  }
}

}  // namespace
}  // namespace pera::render
