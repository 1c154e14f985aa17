#include "pera/render/font_locator.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "pera/render/render_error.hpp"

namespace pera::render {

std::string find_font() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("PERA_FONT"); env && *env) {
    if (fs::is_regular_file(env, ec)) return env;
    throw RenderError(std::string("PERA_FONT=") + env + " is not a font file");
  }
  // Debian/Ubuntu, Arch, Fedora layouts.
  const char* const known[] = {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
      "/usr/share/fonts/TTF/DejaVuSans.ttf",
      "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
      "/usr/share/fonts/dejavu/DejaVuSans.ttf",
  };
  for (const char* path : known) {
    if (fs::is_regular_file(path, ec)) return path;
  }
  // Elsewhere under the font folders (a local install, another distribution's layout).
  for (const char* root : {"/usr/share/fonts", "/usr/local/share/fonts"}) {
    if (!fs::is_directory(root, ec)) continue;
    for (auto it = fs::recursive_directory_iterator(
             root, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->path().filename() == "DejaVuSans.ttf") return it->path().string();
    }
  }
  throw RenderError(
      "no font for the snapshot text: DejaVuSans.ttf is not under /usr/share/fonts or "
      "/usr/local/share/fonts; install fonts-dejavu-core (tools/bootstrap.sh does) or set "
      "PERA_FONT to a .ttf file");
}

}  // namespace pera::render
