#include "pera/render/png_writer.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "pera/common/atomic_file.hpp"

namespace pera::render {

namespace {

struct Sink {
  std::string* bytes;
  char error[256];
};

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<Sink*>(png_get_io_ptr(png))
      ->bytes->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

// libpng's error callback must not return: keep the message and jump back to the setjmp in
// write_rows (libpng's documented error path).
[[noreturn]] void record_error(png_structp png, png_const_charp message) {
  Sink* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::strncpy(sink->error, message, sizeof sink->error - 1);
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

// Only trivially destructible locals live between setjmp and a longjmp, as C++ requires.
bool write_rows(png_structp png, png_infop info, const Image& image, png_bytep* rows,
                int compression_level) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_compression_level(png, compression_level);
  // No row filter: rendered frames are flat colour with thin anti-aliased edges, which deflate
  // packs best unfiltered. Measured at level 3 on 1280x720 snapshots of the paper run: 6-8 ms
  // and 48-99 kB unfiltered, 10 ms and 50-107 kB with "sub", 23-25 ms and 47-106 kB with
  // libpng's adaptive choice among all five filters.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image, int compression_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument("encode_png: image size does not match its pixel buffer");
  }
  std::string out;
  out.reserve(image.rgba.size() / 4);
  Sink sink{&out, {}};
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, record_error, ignore_warning);
  if (!png) throw std::runtime_error("libpng: cannot create a write struct");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot create an info struct");
  }
  png_set_write_fn(png, &sink, append_bytes, flush_nothing);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    // libpng's row type is non-const although writing only reads the rows.
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4);
  }
  const bool ok = write_rows(png, info, image, rows.data(), compression_level);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error(std::string("libpng: ") + sink.error);
  return out;
}

void write_png(const std::string& path, const Image& image, int compression_level) {
  common::write_file_atomically(path, encode_png(image, compression_level));
}

}  // namespace pera::render
