// Finding a TrueType font on a Debian-like system without fontconfig: the PERA_FONT
// environment variable if set, else DejaVu Sans (package fonts-dejavu-core) in the places
// distributions put it.
#pragma once

#include <string>

namespace pera::render {

/// The path of a usable font file. Throws RenderError saying where it looked and what to
/// install when there is none.
std::string find_font();

}  // namespace pera::render
