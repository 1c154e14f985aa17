#include "pera/render/scene_renderer.hpp"

#include <cmath>
#include <cstddef>

#include "pera/render/line_geometry.hpp"
#include "pera/render/render_error.hpp"

namespace pera::render {

namespace {

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
uniform mat4 model;
out vec3 world_normal;
void main() {
  // Poses are rigid (no scale), so the model matrix itself rotates the normals.
  world_normal = mat3(model) * normal;
  gl_Position = view_projection * model * vec4(position, 1.0);
}
)";

// Lambert key light plus ambient, and a weak Blinn highlight so that curved parts read as
// curved; lit from both faces so that a mesh with flipped triangles is not black.
const char* const kMeshFragment = R"(#version 330 core
in vec3 world_normal;
uniform vec4 colour;
uniform vec3 key_light;
uniform vec3 to_eye;
uniform float ambient;
out vec4 fragment;
void main() {
  vec3 n = normalize(world_normal);
  if (dot(n, to_eye) < 0.0) n = -n;
  float diffuse = max(dot(n, key_light), 0.0);
  vec3 h = normalize(key_light + to_eye);
  float specular = 0.25 * pow(max(dot(n, h), 0.0), 40.0);
  vec3 lit = colour.rgb * (ambient + (1.0 - ambient) * diffuse) + vec3(specular);
  fragment = vec4(min(lit, vec3(1.0)), colour.a);
}
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec4 clip;
layout(location = 1) in vec4 rgba;
out vec4 v_rgba;
void main() {
  v_rgba = rgba;
  gl_Position = clip;
}
)";

const char* const kLineFragment = R"(#version 330 core
in vec4 v_rgba;
out vec4 fragment;
void main() { fragment = v_rgba; }
)";

const char* const kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec2 texel;
layout(location = 2) in vec4 rgba;
uniform vec2 viewport;
uniform vec2 atlas_size;
out vec2 v_uv;
out vec4 v_rgba;
void main() {
  v_uv = texel / atlas_size;
  v_rgba = rgba;
  gl_Position = vec4(2.0 * pixel.x / viewport.x - 1.0, 1.0 - 2.0 * pixel.y / viewport.y, 0.0, 1.0);
}
)";

const char* const kOverlayFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_rgba;
uniform sampler2D atlas;
out vec4 fragment;
void main() { fragment = vec4(v_rgba.rgb, v_rgba.a * texture(atlas, v_uv).r); }
)";

struct OverlayVertex {
  float pixel[2];
  float texel[2];
  float rgba[4];
};

void set_matrix(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());  // Eigen is column-major, like GL
}

}  // namespace

SceneRenderer::SceneRenderer(int width, int height, const std::string& font_path, int samples)
    : context_(width, height, samples), atlas_(font_path) {
  context_.begin_frame();
  mesh_shader_ = std::make_unique<ShaderProgram>(kMeshVertex, kMeshFragment);
  line_shader_ = std::make_unique<ShaderProgram>(kLineVertex, kLineFragment);
  overlay_shader_ = std::make_unique<ShaderProgram>(kOverlayVertex, kOverlayFragment);

  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_buffer_);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<void*>(offsetof(LineVertex, clip)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<void*>(offsetof(LineVertex, rgba)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);

  glGenVertexArrays(1, &overlay_vao_);
  glGenBuffers(1, &overlay_buffer_);
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_buffer_);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, pixel)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, texel)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, rgba)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  glBindVertexArray(0);

  glGenTextures(1, &atlas_texture_);
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  // Nearest: glyphs are placed on whole pixels, so each texel maps to exactly one pixel.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check_gl("setting up the renderer");
}

SceneRenderer::~SceneRenderer() {
  context_.begin_frame();
  for (const GpuMesh& m : meshes_) {
    glDeleteBuffers(1, &m.vertices);
    glDeleteBuffers(1, &m.indices);
    glDeleteVertexArrays(1, &m.vao);
  }
  glDeleteTextures(1, &atlas_texture_);
  glDeleteBuffers(1, &overlay_buffer_);
  glDeleteVertexArrays(1, &overlay_vao_);
  glDeleteBuffers(1, &line_buffer_);
  glDeleteVertexArrays(1, &line_vao_);
  mesh_shader_.reset();
  line_shader_.reset();
  overlay_shader_.reset();
}

int SceneRenderer::add_mesh(const urdf::TriangleMesh& mesh) {
  if (mesh.normals.size() != mesh.vertices.size() || mesh.indices.size() % 3 != 0) {
    throw RenderError("mesh needs one normal a vertex and three indices a triangle");
  }
  for (std::uint32_t i : mesh.indices) {
    if (i >= mesh.vertices.size()) throw RenderError("mesh index out of range");
  }
  context_.begin_frame();
  std::vector<float> interleaved;
  interleaved.reserve(mesh.vertices.size() * 6);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) interleaved.push_back(mesh.vertices[i][k]);
    for (int k = 0; k < 3; ++k) interleaved.push_back(mesh.normals[i][k]);
  }
  GpuMesh g;
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vertices);
  glGenBuffers(1, &g.indices);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
               interleaved.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  g.index_count = static_cast<GLsizei>(mesh.indices.size());
  check_gl("uploading a mesh");
  meshes_.push_back(g);
  return static_cast<int>(meshes_.size()) - 1;
}

void SceneRenderer::render(const Scene& scene, const Camera& camera, Image& out) {
  if (camera.width != width() || camera.height != height()) {
    throw RenderError("camera is " + std::to_string(camera.width) + "x" +
                      std::to_string(camera.height) + " but the renderer " +
                      std::to_string(width()) + "x" + std::to_string(height()));
  }
  context_.begin_frame();
  glClearColor(scene.background[0], scene.background[1], scene.background[2], 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_MULTISAMPLE);

  const Eigen::Matrix4d view_projection = camera.view_projection();
  if (!scene.meshes.empty()) {
    mesh_shader_->use();
    set_matrix(mesh_shader_->uniform("view_projection"), view_projection);
    const Eigen::Vector3f light = scene.key_light.normalized().cast<float>();
    const Eigen::Vector3f to_eye = (-camera.forward()).cast<float>();
    glUniform3f(mesh_shader_->uniform("key_light"), light.x(), light.y(), light.z());
    glUniform3f(mesh_shader_->uniform("to_eye"), to_eye.x(), to_eye.y(), to_eye.z());
    glUniform1f(mesh_shader_->uniform("ambient"), scene.ambient);
    const GLint model = mesh_shader_->uniform("model");
    const GLint colour = mesh_shader_->uniform("colour");
    for (const MeshDraw& d : scene.meshes) {
      if (d.mesh < 0 || d.mesh >= static_cast<int>(meshes_.size())) {
        throw RenderError("scene refers to mesh " + std::to_string(d.mesh) + ", not uploaded");
      }
      const GpuMesh& g = meshes_[static_cast<std::size_t>(d.mesh)];
      set_matrix(model, d.pose.matrix());
      glUniform4f(colour, d.colour[0], d.colour[1], d.colour[2], d.colour[3]);
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }

  if (!scene.lines.empty()) {
    std::vector<LineVertex> vertices;
    // A depth bias of 2e-5 NDC, under a millimetre at 2 m with the default near plane (and
    // 0.2 mm orthographic): lines lying on a surface stay visible, lines behind it stay hidden.
    for (const Polyline& l : scene.lines) {
      append_line_quads(l, view_projection, width(), height(), 2e-5, vertices);
    }
    // Lines test depth against the meshes but write none: among themselves they are painted in
    // list order, so a path listed later (the desired dashes) stays visible on one listed
    // earlier (the trace) when the two coincide to within the tracking error.
    glDepthMask(GL_FALSE);
    line_shader_->use();
    glBindVertexArray(line_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(LineVertex)),
                 vertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
    glDepthMask(GL_TRUE);
  }

  draw_overlay(scene);
  glBindVertexArray(0);
  check_gl("rendering a frame");
  context_.finish_frame(out);
}

void SceneRenderer::draw_overlay(const Scene& scene) {
  if (scene.rects.empty() && scene.texts.empty()) return;
  std::vector<OverlayVertex> v;
  auto quad = [&v](float x0, float y0, float x1, float y1, float u0, float t0, float u1, float t1,
                   const Colour& c) {
    const OverlayVertex a{{x0, y0}, {u0, t0}, {c[0], c[1], c[2], c[3]}};
    const OverlayVertex b{{x1, y0}, {u1, t0}, {c[0], c[1], c[2], c[3]}};
    const OverlayVertex d{{x0, y1}, {u0, t1}, {c[0], c[1], c[2], c[3]}};
    const OverlayVertex e{{x1, y1}, {u1, t1}, {c[0], c[1], c[2], c[3]}};
    v.insert(v.end(), {a, b, d, d, b, e});
  };
  // Texel (1, 1) to (3, 3) is inside the atlas's opaque block.
  for (const OverlayRect& r : scene.rects) {
    quad(r.x, r.y, r.x + r.width, r.y + r.height, 1, 1, 3, 3, r.colour);
  }
  for (const OverlayText& t : scene.texts) {
    // Whole-pixel pen positions: each glyph texel lands on one pixel, no resampling blur.
    float pen = std::round(t.x);
    const float baseline = std::round(t.y);
    for (char c : t.text) {
      const Glyph& g = atlas_.glyph(t.size_px, c);
      if (g.width > 0 && g.height > 0) {
        const float x0 = pen + static_cast<float>(g.bearing_x);
        const float y0 = baseline - static_cast<float>(g.bearing_y);
        quad(x0, y0, x0 + static_cast<float>(g.width), y0 + static_cast<float>(g.height),
             static_cast<float>(g.x), static_cast<float>(g.y), static_cast<float>(g.x + g.width),
             static_cast<float>(g.y + g.height), t.colour);
      }
      pen += static_cast<float>(g.advance);
    }
  }
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  if (atlas_version_ != atlas_.version()) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, GlyphAtlas::kWidth, atlas_.height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, atlas_.texels().data());
    // A GL whose largest texture is below the grown atlas's height says so here, rather than
    // drawing every glyph from the wrong texels.
    check_gl("uploading the text atlas");
    atlas_version_ = atlas_.version();
  }
  overlay_shader_->use();
  glUniform2f(overlay_shader_->uniform("viewport"), static_cast<float>(width()),
              static_cast<float>(height()));
  glUniform2f(overlay_shader_->uniform("atlas_size"), static_cast<float>(GlyphAtlas::kWidth),
              static_cast<float>(atlas_.height()));
  glUniform1i(overlay_shader_->uniform("atlas"), 0);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  // Destination alpha stays 1: the picture is opaque whatever the overlay's alpha.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(OverlayVertex)), v.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  glDisable(GL_BLEND);
}

}  // namespace pera::render
