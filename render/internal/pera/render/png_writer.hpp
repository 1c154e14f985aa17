// PNG encoding with libpng (never by hand): RGBA8 in, the bytes of a PNG file out.
#pragma once

#include <string>

#include "pera/render/image.hpp"

namespace pera::render {

/// zlib level 3: on a 1280x720 snapshot of the paper run half the time of level 6 (7.9 vs
/// 16.8 ms, measured by render_bench) for a file 40% larger (98 vs 68 kB).
inline constexpr int kDefaultPngCompression = 3;

/// The PNG file for `image` (8-bit RGBA, no interlacing). Throws std::runtime_error when libpng
/// reports an error.
std::string encode_png(const Image& image, int compression_level = kDefaultPngCompression);

/// Encodes and writes `path` through a temporary name and a rename (like every run file).
void write_png(const std::string& path, const Image& image,
               int compression_level = kDefaultPngCompression);

}  // namespace pera::render
