// Loading the renderer module (pera/render/renderer_plugin.hpp) on first use: a run that draws
// nothing never maps OSMesa and LLVM. The module is looked for next to the executable (the
// build tree), then in <exe_dir>/../lib/pera/ (the installed layout).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pera/render/renderer_plugin.hpp"

namespace pera::render {

/// Why the renderer could not be loaded: one line, with dlerror()'s reason.
class RendererLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where the module is looked for, in order, for an executable at `exe_path`.
std::vector<std::string> renderer_plugin_candidates(const std::string& exe_path);

/// Loads the module from the first candidate that exists (or the last one, to report its
/// error) and checks its version. The module stays loaded for the life of the process. Throws
/// RendererLoadError.
const RendererPlugin& load_renderer_plugin(const std::vector<std::string>& candidates);

/// The renderer for this process: loaded once from renderer_plugin_candidates of
/// /proc/self/exe, then the same table. Throws RendererLoadError (again on every call).
const RendererPlugin& renderer();

}  // namespace pera::render
