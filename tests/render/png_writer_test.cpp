// PNG files come from libpng and decode to the pixels that went in, byte for byte.
#include "pera/render/png_writer.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace pera::render {
namespace {

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 4;
      image.rgba[i] = static_cast<std::uint8_t>(x * 7);
      image.rgba[i + 1] = static_cast<std::uint8_t>(y * 13);
      image.rgba[i + 2] = static_cast<std::uint8_t>((x + y) * 3);
      image.rgba[i + 3] = 255;
    }
  }
  return image;
}

TEST(PngWriter, DecodesToTheSamePixels) {
  const Image image = pattern(37, 21);
  const std::string bytes = encode_png(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&decoded, bytes.data(), bytes.size()));
  EXPECT_EQ(decoded.width, 37u);
  EXPECT_EQ(decoded.height, 21u);
  decoded.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(decoded));
  ASSERT_TRUE(png_image_finish_read(&decoded, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(pixels, image.rgba);
}

TEST(PngWriter, SameImageSameBytes) {
  EXPECT_EQ(encode_png(pattern(64, 48)), encode_png(pattern(64, 48)));
}

TEST(PngWriter, RejectsAMismatchedBuffer) {
  Image image(10, 10);
  image.rgba.resize(10);
  EXPECT_THROW(encode_png(image), std::invalid_argument);
}

TEST(PngWriter, WritesThroughATemporaryName) {
  const std::filesystem::path dir = std::filesystem::path(PERA_TEST_OUTPUT_DIR) / "png_writer";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "pattern.png").string();
  write_png(path, pattern(16, 16));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), encode_png(pattern(16, 16)));
}

}  // namespace
}  // namespace pera::render
