// Where the pera command finds its data (the PERA's URDF and meshes, the plotting script):
// next to the running executable when it is installed, in the source tree when it runs from
// the build tree.
//
//   installed:  <prefix>/bin/pera, <prefix>/share/pera/{assets,tools,configs},
//               <prefix>/lib/pera/ (plugins)
//   module:     <prefix>/lib/python3/dist-packages/pera.*.so (python/): the first of its
//               parent folders, up to four levels, that holds share/pera/assets
//   build tree: <build>/app/pera; data from the source tree it was configured from
#pragma once

#include <string>

namespace pera::common {

/// The folder of the running executable (/proc/self/exe), empty when it cannot be read.
std::string executable_dir();

/// The data folder: <exe_dir>/../share/pera when it exists, else share/pera above the shared
/// object this code is linked into (the Python module), else the source tree.
std::string data_dir();

/// data_dir()/assets: the PERA's URDF and meshes (assets/pera/pera.urdf).
std::string assets_dir();

/// data_dir()/tools: plot_run.py.
std::string tools_dir();

}  // namespace pera::common
