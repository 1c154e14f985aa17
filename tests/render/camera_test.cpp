// The camera's matrices follow OpenGL's conventions, which every projected test position relies
// on; checked against geometry worked out by hand.
#include "pera/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pera::render {
namespace {

// Pixel positions from double-precision matrices: 1e-9 px is round-off only.
constexpr double kTol = 1e-9;

TEST(Camera, TargetProjectsToThePictureCentre) {
  Camera c;
  c.eye = {1.0, -2.0, 0.7};
  c.target = {0.1, 0.2, -0.3};
  const Eigen::Vector2d p = *c.project(c.target);
  EXPECT_NEAR(p.x(), 640.0, kTol);
  EXPECT_NEAR(p.y(), 360.0, kTol);
}

TEST(Camera, PerspectiveFieldOfViewSpansTheHeight) {
  Camera c;
  c.eye = {0.0, -2.0, 0.0};
  c.target = Eigen::Vector3d::Zero();
  c.fov_y_rad = 0.8;
  // A point at the top edge of the view cone, at the target's depth, lands on row 0; up is +z.
  const double top = 2.0 * std::tan(0.4);
  EXPECT_NEAR(c.project({0.0, 0.0, top})->y(), 0.0, kTol);
  EXPECT_NEAR(c.project({0.0, 0.0, -top})->y(), 720.0, kTol);
  // Right is +x seen from -y looking at +y; the horizontal extent is the aspect ratio wider.
  EXPECT_NEAR(c.project({top * c.aspect(), 0.0, 0.0})->x(), 1280.0, kTol);
  EXPECT_FALSE(c.project({0.0, -3.0, 0.0}).has_value());  // behind the eye
}

TEST(Camera, OrthographicScaleIsIndependentOfDepth) {
  Camera c;
  c.projection = Camera::Projection::kOrthographic;
  c.eye = {-3.0, 0.0, -0.3};
  c.target = {-0.5, 0.0, -0.3};
  c.ortho_height = 0.9;
  // Looking along +x with z up, the picture's right is forward x up = x cross z = -y.
  for (double depth : {-1.0, -0.5, 0.4}) {
    const Eigen::Vector2d top = *c.project({depth, 0.0, -0.3 + 0.45});
    const Eigen::Vector2d right = *c.project({depth, -0.45 * c.aspect(), -0.3});
    EXPECT_NEAR(top.y(), 0.0, kTol);
    EXPECT_NEAR(top.x(), 640.0, kTol);
    EXPECT_NEAR(right.x(), 1280.0, kTol);
  }
}

}  // namespace
}  // namespace pera::render
