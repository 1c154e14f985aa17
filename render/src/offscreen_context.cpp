#include "pera/render/offscreen_context.hpp"

#include <cstdio>
#include <cstring>
#include <string>

#include "pera/render/render_error.hpp"

namespace pera::render {

namespace {

std::string hex(unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", value);
  return buf;
}

}  // namespace

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw RenderError("OpenGL error " + hex(e) + " in " + where);
}

OffscreenContext::OffscreenContext(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside 16..8192 pixels a side");
  }
  if (samples < 1 || samples > 4) {
    throw RenderError("OSMesa supports 1 to 4 samples a pixel, not " + std::to_string(samples));
  }
  // A 3.3 core profile: everything here (VAOs, multisampled renderbuffers, blits) is core 3.3,
  // and a core context cannot fall back to fixed-function state by accident.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) {
    throw RenderError(
        "OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 from "
        "Mesa >= 20 installed?)");
  }
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  make_current();
  // Row 0 of the buffer is the top of the picture, as PNG stores it.
  OSMesaPixelStore(OSMESA_Y_UP, 0);

  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteRenderbuffers(1, &depth_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteFramebuffers(1, &framebuffer_);
    OSMesaDestroyContext(context_);
    throw RenderError("the multisampled framebuffer is incomplete (status " + hex(status) + ")");
  }
  check_gl("creating the off-screen framebuffer");
}

OffscreenContext::~OffscreenContext() {
  make_current();
  glDeleteRenderbuffers(1, &depth_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteFramebuffers(1, &framebuffer_);
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context_);
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

void OffscreenContext::begin_frame() {
  if (OSMesaGetCurrentContext() != context_) make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

void OffscreenContext::finish_frame(Image& out) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glFinish();
  check_gl("resolving the frame");
  out.width = width_;
  out.height = height_;
  out.rgba.resize(buffer_.size());
  std::memcpy(out.rgba.data(), buffer_.data(), buffer_.size());
}

}  // namespace pera::render
