# The renderer: off-screen pictures of runs (OSMesa/llvmpipe, no display, no GPU), text with
# FreeType, videos with FFmpeg's libraries. Only osmesa is linked for OpenGL: libGL or libOpenGL
# in the link line would take the GL symbols and make every call a silent no-op
# (docs/osmesa.md).
#   (pera_picture_settings, scenario/: which pictures a scenario asks for, plain data that the
#                          renderer reads.)
#   pera_render            the renderer (static, position-independent): on the URDF meshes
#                          and a recorded table only, no scenario, no Bullet. Tests link it.
#   pera_pictures          the pictures side of the command: what a scenario's pictures show
#                          (picture_choices), the pictures of a run (run_pictures) and loading
#                          the renderer module (dlopen) when pictures are asked for. It does
#                          not link the renderer.
#   pera_render_plugin     pera_render as a module (pera_render.so) that the pera command
#                          dlopens when a run asks for pictures: a run that draws nothing does
#                          not pay for linking OSMesa and LLVM. Built next to the pera
#                          executable (PERA_EXE_DIR), where the command looks first.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Videos: H.264 in MP4 through FFmpeg's libraries (Debian libavcodec-dev, libavformat-dev,
# libswscale-dev); the encoder is libx264 inside libavcodec.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

# The renderer's headers without the renderer: what the pera command's picture side
# (picture_choices, renderer_loader) includes; it links nothing of OpenGL.
add_library(pera_render_headers INTERFACE)
target_include_directories(pera_render_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_render_headers INTERFACE pera_picture_settings pera_recorded_table
  pera_urdf)

add_library(pera_render STATIC
  src/camera.cpp
  src/end_effector_paths.cpp
  src/font_locator.cpp
  src/glyph_atlas.cpp
  src/line_geometry.cpp
  src/offscreen_context.cpp
  src/png_writer.cpp
  src/run_picture.cpp
  src/run_rendering.cpp
  src/scene_renderer.cpp
  src/shader_program.cpp
  src/video_encoder.cpp
  src/view_framing.cpp
)
target_include_directories(pera_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The renderer's own headers (GL, shaders, the glyph atlas, the scene renderer, the encoder):
# render/internal, for its sources, its module and its white-box tests only
# (pera_render_internal); what the command includes is render/include.
add_library(pera_render_internal INTERFACE)
target_include_directories(pera_render_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(pera_render PRIVATE pera_render_internal)
# osmesa is PUBLIC: its header is part of offscreen_context.hpp.
target_link_libraries(pera_render
  PUBLIC pera_picture_settings pera_recorded_table pera_urdf_meshes PkgConfig::OSMESA Threads::Threads
    pera_common_files
  PRIVATE PNG::PNG Freetype::Freetype PkgConfig::FFMPEG pera_warnings)

# Everything linked into the module must be position-independent. For the model libraries the
# pera command also links, -fno-semantic-interposition keeps GCC inlining and calling them
# directly as it does without -fPIC (nothing interposes symbols of a static library).
set_target_properties(pera_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(lib pera_model pera_urdf pera_urdf_meshes)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()

add_library(pera_render_plugin MODULE src/renderer_plugin.cpp)
target_link_libraries(pera_render_plugin PRIVATE pera_render pera_render_internal pera_warnings)
# One exported symbol (the entry point): the static libraries' symbols stay inside, which keeps
# the module's dynamic symbol table, and its load time, small.
target_link_options(pera_render_plugin PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(pera_render_plugin PROPERTIES
  PREFIX "" OUTPUT_NAME pera_render
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PERA_EXE_DIR})

add_library(pera_pictures
  src/picture_choices.cpp
  src/renderer_loader.cpp
  src/run_pictures.cpp
)
target_link_libraries(pera_pictures PUBLIC pera_io pera_scenario pera_render_headers
  PRIVATE ${CMAKE_DL_LIBS} pera_warnings)
