// How a run's pictures look: colours, line widths, the dashes of the desired path, the floor
// grid. Header-only: the pera command chooses a style from its scenario without the renderer.
#pragma once

#include "pera/render/scene.hpp"
#include "pera/scenario/picture_settings.hpp"

namespace pera::render {

struct PictureStyle {
  Colour background{0.97f, 0.97f, 0.98f, 1.0f};
  Colour desired{0.05f, 0.35f, 0.95f, 1.0f};  ///< blue, dashed
  float desired_width_px = 2.5f;
  Colour actual{0.85f, 0.08f, 0.15f, 1.0f};  ///< red, solid
  float actual_width_px = 4.0f;
  /// Dashes of the desired path are cut by time: dash k covers
  /// [k dash_period_s, (k + dash_on_fraction) dash_period_s). With a period that divides the
  /// circle's, every lap puts its dashes on the same spots.
  double dash_period_s = 0.25;
  double dash_on_fraction = 0.6;
  /// Paths are drawn through one recorded row every trace_step_s (plus the row at t): at 1 ms
  /// recording that is every 5th row, still below a pixel between points at 1280x720.
  double trace_step_s = scenario::kTraceStep;
  /// The side view's plane is fitted to the desired path from this time on: after an approach
  /// phase, which leaves the circle's plane [s].
  double plane_fit_from_s = 0.0;
  Colour grid{0.80f, 0.81f, 0.84f, 1.0f};
  float grid_width_px = 1.0f;
  double grid_spacing = 0.1;      ///< [m]
  double grid_half_extent = 1.0;  ///< [m] around the base
  double axis_length = 0.15;      ///< [m]
  float axis_width_px = 3.0f;
  Colour text{0.08f, 0.08f, 0.10f, 1.0f};
};

}  // namespace pera::render
