// An OpenGL context with no display and no GPU: OSMesa (llvmpipe) renders into memory. Drawing
// goes into a multisampled framebuffer object; finish_frame() resolves it by a blit into
// OSMesa's own buffer and returns that buffer as an image. This is the one anti-aliasing path:
// no GL_LINE_SMOOTH into the default framebuffer, which would break later multisampling in the
// same context (docs/osmesa.md).
#pragma once

// gl.hpp first: osmesa.h includes GL/gl.h, which must already see GL_GLEXT_PROTOTYPES.
#include "pera/render/gl.hpp"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "pera/render/image.hpp"

namespace pera::render {

class OffscreenContext {
 public:
  /// OSMesa gives at most 4 samples; 1 turns multisampling off. Throws RenderError.
  OffscreenContext(int width, int height, int samples = 4);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  /// Makes the context current on this thread and binds the multisampled target.
  void begin_frame();
  /// Resolves the samples and copies the picture out (rows top-down).
  void finish_frame(Image& out);

 private:
  void make_current();

  int width_, height_, samples_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;  // OSMesa's colour buffer: the resolve target
  GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace pera::render
