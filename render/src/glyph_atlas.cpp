#include "pera/render/glyph_atlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

#include "pera/render/render_error.hpp"

namespace pera::render {

namespace {

constexpr char kFirst = ' ';
constexpr char kLast = '~';

FT_Library as_library(void* p) { return static_cast<FT_Library>(p); }
FT_Face as_face(void* p) { return static_cast<FT_Face>(p); }

}  // namespace

GlyphAtlas::GlyphAtlas(const std::string& font_path)
    : font_path_(font_path), texels_(static_cast<std::size_t>(kWidth) * kInitialHeight, 0) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw RenderError("FreeType could not initialise");
  FT_Face face = nullptr;
  if (FT_New_Face(library, font_path.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw RenderError("FreeType cannot open the font " + font_path);
  }
  library_ = library;
  face_ = face;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) texels_[static_cast<std::size_t>(y) * kWidth + x] = 255;
  }
  pen_y_ = 0;
  row_height_ = 4;
}

GlyphAtlas::~GlyphAtlas() {
  FT_Done_Face(as_face(face_));
  FT_Done_FreeType(as_library(library_));
}

void GlyphAtlas::rasterise_size(int size_px) {
  FT_Face face = as_face(face_);
  if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size_px)) != 0) {
    throw RenderError("font " + font_path_ + " has no size " + std::to_string(size_px) + " px");
  }
  std::vector<Glyph> glyphs;
  for (char c = kFirst; c <= kLast; ++c) {
    // Hinted, anti-aliased coverage: crisp stems at small sizes.
    if (FT_Load_Char(face, static_cast<FT_ULong>(c), FT_LOAD_RENDER) != 0) {
      throw RenderError("font " + font_path_ + " cannot render '" + std::string(1, c) + "'");
    }
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    Glyph g;
    g.width = static_cast<int>(bm.width);
    g.height = static_cast<int>(bm.rows);
    g.bearing_x = slot->bitmap_left;
    g.bearing_y = slot->bitmap_top;
    g.advance = static_cast<int>(slot->advance.x >> 6);  // 26.6 fixed point
    // One texel of space around every box, so that linear filtering never reads a neighbour.
    if (pen_x_ + g.width + 1 > kWidth) {
      pen_x_ = 0;
      pen_y_ += row_height_ + 1;
      row_height_ = 0;
    }
    while (pen_y_ + g.height + 1 > height_) {
      if (height_ >= kMaxHeight) {
        throw RenderError("text atlas full: too many font sizes in one picture");
      }
      height_ *= 2;
      texels_.resize(static_cast<std::size_t>(kWidth) * static_cast<std::size_t>(height_), 0);
    }
    g.x = pen_x_;
    g.y = pen_y_;
    for (int row = 0; row < g.height; ++row) {
      const unsigned char* src = bm.buffer + static_cast<std::ptrdiff_t>(row) * bm.pitch;
      std::copy(src, src + g.width,
                texels_.begin() + static_cast<std::ptrdiff_t>(g.y + row) * kWidth + g.x);
    }
    pen_x_ += g.width + 1;
    row_height_ = std::max(row_height_, g.height);
    glyphs.push_back(g);
  }
  sizes_[size_px] = std::move(glyphs);
  ++version_;
}

const Glyph& GlyphAtlas::glyph(int size_px, char c) {
  auto it = sizes_.find(size_px);
  if (it == sizes_.end()) {
    rasterise_size(size_px);
    it = sizes_.find(size_px);
  }
  if (c < kFirst || c > kLast) c = '?';
  return it->second[static_cast<std::size_t>(c - kFirst)];
}

int GlyphAtlas::text_width(int size_px, const std::string& text) {
  int w = 0;
  for (char c : text) w += glyph(size_px, c).advance;
  return w;
}

}  // namespace pera::render
