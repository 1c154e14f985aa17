// A linked GLSL program (vertex + fragment shader) of the current context.
#pragma once

#include <string>

#include "pera/render/gl.hpp"

namespace pera::render {

class ShaderProgram {
 public:
  /// Compiles and links; throws RenderError with the driver's log on failure.
  ShaderProgram(const char* vertex_source, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  /// Location of a uniform the shader declares; throws RenderError if it has none (a typo
  /// would otherwise make glUniform a silent no-op).
  GLint uniform(const char* name) const;

 private:
  GLuint program_ = 0;
};

}  // namespace pera::render
