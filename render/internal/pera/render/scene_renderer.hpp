// Draws a Scene through a Camera into an Image, off-screen: lit meshes (a key light and
// ambient), wide anti-aliased lines, and a text overlay. Meshes are uploaded once and drawn at
// any pose afterwards, so a frame sequence costs one upload per mesh.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pera/render/camera.hpp"
#include "pera/render/glyph_atlas.hpp"
#include "pera/render/image.hpp"
#include "pera/render/offscreen_context.hpp"
#include "pera/render/scene.hpp"
#include "pera/render/shader_program.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

class SceneRenderer {
 public:
  /// Creates the OSMesa context (width x height, `samples` per pixel, at most 4) and loads the
  /// font. Throws RenderError.
  SceneRenderer(int width, int height, const std::string& font_path, int samples = 4);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }

  /// Uploads a mesh; returns the id that MeshDraw::mesh refers to.
  int add_mesh(const urdf::TriangleMesh& mesh);

  /// Renders into `out` (resized to width x height). The camera's size must match.
  void render(const Scene& scene, const Camera& camera, Image& out);

  /// Text width in pixels, for laying out an overlay.
  int text_width(int size_px, const std::string& text) { return atlas_.text_width(size_px, text); }

 private:
  struct GpuMesh {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei index_count = 0;
  };
  void draw_overlay(const Scene& scene);

  OffscreenContext context_;
  GlyphAtlas atlas_;
  std::unique_ptr<ShaderProgram> mesh_shader_, line_shader_, overlay_shader_;
  std::vector<GpuMesh> meshes_;
  GLuint line_vao_ = 0, line_buffer_ = 0;
  GLuint overlay_vao_ = 0, overlay_buffer_ = 0;
  GLuint atlas_texture_ = 0;
  int atlas_version_ = -1;
};

}  // namespace pera::render
