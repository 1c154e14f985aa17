// The OpenGL API as libOSMesa exports it. libOSMesa carries every GL entry point itself, so the
// prototypes are used directly and nothing else is linked: linking libGL or libOpenGL as well
// would route the calls to a dispatch table with no context, where they silently do nothing.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

namespace pera::render {

/// Throws RenderError naming `where` if OpenGL has recorded an error since the last check.
void check_gl(const char* where);

}  // namespace pera::render
