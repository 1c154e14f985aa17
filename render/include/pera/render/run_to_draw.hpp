// A finished run as the renderer sees it, besides its recorded table and its robot: where its
// folder is and how its pictures are set and styled. Plain data, header-only: the pera command
// fills it from the scenario, the renderer only reads it.
#pragma once

#include <string>

#include "pera/render/picture_style.hpp"
#include "pera/scenario/picture_settings.hpp"

namespace pera::render {

struct RunToDraw {
  std::string run_dir;  ///< pictures go to run_dir/snapshots/ and run_dir/frames/
  std::string title;    ///< the run's name; each picture's title adds its view
  scenario::SnapshotSpec
      settings;  ///< size and cameras (the list of snapshots is given separately)
  PictureStyle style;
};

}  // namespace pera::render
