// An RGBA8 picture in memory, rows top-down (row 0 is the top of the image), 4 bytes a pixel:
// the layout PNG wants, so encoding needs no flip or conversion.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pera::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

}  // namespace pera::render
