// What drawing a run's pictures cost, for the line `pera run` and `pera render` print.
#pragma once

namespace pera::render {

struct RenderTiming {
  int pictures = 0;
  double render_s = 0.0;  ///< building scenes and rendering, summed
  double encode_s = 0.0;  ///< PNG encoding and writing, summed (on the encoder thread for frames)
  double wall_s = 0.0;    ///< the whole call
};

}  // namespace pera::render
