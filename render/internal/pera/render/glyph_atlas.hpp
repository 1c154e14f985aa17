// Text glyphs rasterised by FreeType into one 8-bit coverage texture: every printable ASCII
// character of a pixel size is rendered the first time that size is asked for. The top-left
// texels are opaque, so plain rectangles can be drawn with the same shader and texture. The
// texture is kWidth wide and grows in height (doubling, rows appended: glyphs keep their
// places) as sizes are added, up to kMaxHeight: the overlay of an 8192-pixel-high picture sets
// two sizes of about 200 px, 4600 rows, which the first 1024 could not hold.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pera::render {

struct Glyph {
  int x = 0, y = 0;           ///< top-left of its box in the atlas [texels]
  int width = 0, height = 0;  ///< box size [px]
  int bearing_x = 0;          ///< pen position to the box's left edge [px]
  int bearing_y = 0;          ///< baseline up to the box's top edge [px]
  int advance = 0;            ///< pen advance [px]
};

class GlyphAtlas {
 public:
  static constexpr int kWidth = 1024;
  static constexpr int kInitialHeight = 1024;
  /// GL_MAX_TEXTURE_SIZE of llvmpipe (and of OpenGL 3.3 hardware in general) is 16384.
  static constexpr int kMaxHeight = 16384;

  /// Opens the font; throws RenderError if FreeType cannot.
  explicit GlyphAtlas(const std::string& font_path);
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  /// The glyph of `c` at `size_px` (a character outside printable ASCII shows as '?').
  const Glyph& glyph(int size_px, char c);
  /// Width of `text` at `size_px`, from the pen start to the last advance [px].
  int text_width(int size_px, const std::string& text);

  const std::vector<std::uint8_t>& texels() const { return texels_; }  ///< kWidth x height()
  int height() const { return height_; }
  /// Changes whenever texels() does, so that a texture copy can be refreshed only then.
  int version() const { return version_; }

 private:
  void rasterise_size(int size_px);

  void* library_ = nullptr;  // FT_Library, kept opaque so FreeType's headers stay private
  void* face_ = nullptr;     // FT_Face
  std::string font_path_;
  int height_ = kInitialHeight;
  std::vector<std::uint8_t> texels_;
  std::map<int, std::vector<Glyph>> sizes_;     // size -> glyphs of ' '..'~'
  int pen_x_ = 4, pen_y_ = 0, row_height_ = 4;  // packing cursor (row 0..3 hold the white block)
  int version_ = 0;
};

}  // namespace pera::render
