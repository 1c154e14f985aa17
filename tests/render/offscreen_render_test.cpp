// The renderer works headless (no DISPLAY, no GPU: OSMesa's llvmpipe), draws what the camera
// sees where the camera matrices say, and anti-aliases edges.
#include <gtest/gtest.h>

#include "pera/render/camera.hpp"
#include "pera/render/font_locator.hpp"
#include "pera/render/scene_renderer.hpp"
#include "render_test_support.hpp"

namespace pera::render {
namespace {

using testing::channel_distance;
using testing::rgb;

Camera front_camera(int w, int h) {
  Camera c;
  c.width = w;
  c.height = h;
  c.eye = {0.0, -2.0, 0.0};
  c.target = Eigen::Vector3d::Zero();
  return c;
}

TEST(OffscreenRender, DrawsALitBoxWithNoDisplay) {
  testing::forget_display();
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  SceneRenderer renderer(320, 240, find_font());
  Scene scene;
  scene.background = {1.0f, 1.0f, 1.0f, 1.0f};
  const int box = renderer.add_mesh(testing::box_mesh({0.1f, 0.1f, 0.1f}));
  const Colour orange{0.85f, 0.55f, 0.15f, 1.0f};
  scene.meshes.push_back({box, Eigen::Isometry3d::Identity(), orange});
  const Camera camera = front_camera(320, 240);
  Image image;
  renderer.render(scene, camera, image);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);

  // The box's front face (normal -y) faces the eye; the key light comes from -y and +z, so the
  // face is lit by ambient plus a share of the key light: some positive multiple of orange.
  const Eigen::Vector2d centre = *camera.project(Eigen::Vector3d::Zero());
  const Eigen::Vector3d face =
      rgb(image, static_cast<int>(centre.x()), static_cast<int>(centre.y()));
  const Eigen::Vector3d expected = rgb(orange) * (face.x() / rgb(orange).x());
  // 4 steps of 255: the face is flat-lit (one colour), the remainder is 8-bit rounding plus the
  // weak specular term, which adds the same small amount to all channels.
  EXPECT_LE(channel_distance(face, expected), 4.0) << face.transpose();
  EXPECT_LT(face.x(), 0.99);  // lit, not background
  // A point just outside the box's projected edge is background.
  const Eigen::Vector2d outside = *camera.project(Eigen::Vector3d(0.13, 0.0, 0.0));
  EXPECT_LE(
      channel_distance(rgb(image, static_cast<int>(outside.x()), static_cast<int>(outside.y())),
                       Eigen::Vector3d::Ones()),
      0.0);
  // Opaque picture: alpha is 255 everywhere.
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
}

TEST(OffscreenRender, WideLineIsAntiAliased) {
  testing::forget_display();
  SceneRenderer renderer(200, 200, find_font());
  Scene scene;
  scene.background = {1.0f, 1.0f, 1.0f, 1.0f};
  // A slanted line: without anti-aliasing every pixel would be either white or black.
  scene.lines.push_back({{{-0.5, 0.0, -0.3}, {0.5, 0.0, 0.2}}, {0.0f, 0.0f, 0.0f, 1.0f}, 3.0f});
  Camera camera = front_camera(200, 200);
  Image image;
  renderer.render(scene, camera, image);
  int full = 0, partial = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int v = image.rgba[i];
    if (v == 0) ++full;
    if (v > 0 && v < 255) ++partial;
  }
  EXPECT_GT(full, 100);
  // 4x multisampling gives edge pixels 1/4, 2/4 or 3/4 coverage. The line spans ~160 columns,
  // each crossed by two edges; an edge leaves a pixel partly covered unless it passes exactly
  // between sample rows, so well over half the columns have one (none without anti-aliasing).
  EXPECT_GT(partial, 80);
}

TEST(OffscreenRender, LinesHideBehindMeshes) {
  testing::forget_display();
  SceneRenderer renderer(200, 200, find_font());
  Scene scene;
  scene.background = {1.0f, 1.0f, 1.0f, 1.0f};
  const int box = renderer.add_mesh(testing::box_mesh({0.2f, 0.2f, 0.2f}));
  scene.meshes.push_back({box, Eigen::Isometry3d::Identity(), {0.5f, 0.5f, 0.5f, 1.0f}});
  // One line behind the box (y = +0.5, away from the eye at y = -2), one in front (y = -0.5).
  scene.lines.push_back({{{-0.6, 0.5, 0.0}, {0.6, 0.5, 0.0}}, {1.0f, 0.0f, 0.0f, 1.0f}, 4.0f});
  scene.lines.push_back({{{-0.6, -0.5, 0.1}, {0.6, -0.5, 0.1}}, {0.0f, 0.0f, 1.0f, 1.0f}, 4.0f});
  const Camera camera = front_camera(200, 200);
  Image image;
  renderer.render(scene, camera, image);
  const Eigen::Vector2d behind = *camera.project(Eigen::Vector3d(0.0, 0.5, 0.0));
  const Eigen::Vector2d front = *camera.project(Eigen::Vector3d(0.0, -0.5, 0.1));
  const Eigen::Vector3d at_behind =
      rgb(image, static_cast<int>(behind.x()), static_cast<int>(behind.y()));
  const Eigen::Vector3d at_front =
      rgb(image, static_cast<int>(front.x()), static_cast<int>(front.y()));
  EXPECT_LT(at_behind.x(), 0.9);  // box grey, not red
  EXPECT_LE(channel_distance(at_front, Eigen::Vector3d(0, 0, 1)), 1.0);
}

// The glyph atlas grows as large sizes are added (the overlay of an 8192-pixel-high picture
// asks for two sizes near 200 px, which a 1024-row atlas could not hold: "text atlas full"),
// and growing keeps what it held: small text drawn with the grown atlas is the same pixels as
// with the first one.
TEST(OffscreenRender, LargeTextGrowsTheAtlasAndKeepsSmallText) {
  testing::forget_display();
  const OverlayText small{"PERA e = [+1.00e-03] rad", 10.0f, 30.0f, 18, {0, 0, 0, 1}};
  auto draw = [&](bool with_large) {
    SceneRenderer renderer(480, 640, find_font());
    Scene scene;
    scene.texts.push_back(small);
    if (with_large) {
      scene.texts.push_back({"t = 1.0 s", 10.0f, 300.0f, 228, {0, 0, 0, 1}});
      scene.texts.push_back({"legend", 10.0f, 600.0f, 194, {0, 0, 0, 1}});
    }
    Image image;
    renderer.render(scene, front_camera(480, 640), image);
    return image;
  };
  const Image alone = draw(false);
  const Image together = draw(true);
  // The small line's band (its 18 px above the baseline and a few below), row by row.
  int dark = 0;
  for (int y = 8; y < 36; ++y) {
    for (int x = 0; x < 480; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * 480 + static_cast<std::size_t>(x)) * 4;
      ASSERT_EQ(alone.rgba[i], together.rgba[i]) << "pixel " << x << ", " << y;
      dark += alone.rgba[i] < 128 ? 1 : 0;
    }
  }
  EXPECT_GT(dark, 100) << "the small text was not drawn";
  // The large text is drawn too: dark pixels well below the small line.
  int large_dark = 0;
  for (std::size_t i = static_cast<std::size_t>(200) * 480 * 4; i < together.rgba.size(); i += 4) {
    large_dark += together.rgba[i] < 128 ? 1 : 0;
  }
  EXPECT_GT(large_dark, 5000);
}

TEST(OffscreenRender, RejectsMoreThanFourSamples) {
  testing::forget_display();
  EXPECT_THROW(SceneRenderer(64, 64, find_font(), 8), std::runtime_error);
}

}  // namespace
}  // namespace pera::render
