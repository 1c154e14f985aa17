# pera_render: off-screen pictures of runs (OSMesa/llvmpipe, no display, no GPU), text with
# FreeType. Only osmesa is linked for OpenGL: libGL or libOpenGL in the link line would take the
# GL symbols and make every call a silent no-op (DESIGN.md, "OSMesa facts").
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

add_library(pera_render
  src/camera.cpp
  src/end_effector_paths.cpp
  src/font_locator.cpp
  src/glyph_atlas.cpp
  src/line_geometry.cpp
  src/offscreen_context.cpp
  src/png_writer.cpp
  src/render_command.cpp
  src/run_picture.cpp
  src/run_pictures.cpp
  src/run_rendering.cpp
  src/scene_renderer.cpp
  src/shader_program.cpp
  src/view_framing.cpp
)
target_include_directories(pera_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# osmesa is PUBLIC: its header is part of offscreen_context.hpp.
target_link_libraries(pera_render
  PUBLIC pera_app pera_urdf_meshes PkgConfig::OSMESA Threads::Threads
  PRIVATE PNG::PNG Freetype::Freetype pera_warnings)
