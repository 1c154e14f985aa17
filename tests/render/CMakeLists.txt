# Renderer tests. They run headless (each test unsets DISPLAY) on OSMesa's llvmpipe. Mesa and
# LLVM keep a few allocations for the life of the process; LeakSanitizer is told about those
# (and only those) by tests/lsan.supp.
find_package(PNG REQUIRED)
# The video tests read the MP4 back with FFmpeg's demuxer and decoder.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

add_executable(render_tests
  camera_test.cpp
  figures_test.cpp
  lazy_renderer_test.cpp
  offscreen_render_test.cpp
  png_writer_test.cpp
  run_picture_test.cpp
  run_rendering_test.cpp
  snapshot_options_test.cpp
  video_cli_test.cpp
  video_test.cpp
)
target_link_libraries(render_tests PRIVATE pera_render pera_render_internal pera_cli PNG::PNG PkgConfig::FFMPEG GTest::gtest
                      GTest::gtest_main pera_warnings)
# tests/support: the child-process helper the command tests share (child_process.hpp).
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(render_tests PRIVATE
  PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PERA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  PERA_BINARY="$<TARGET_FILE:pera>")
# Some tests run the pera command, which loads the renderer module it is built with.
add_dependencies(render_tests pera)
gtest_discover_tests(render_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES TIMEOUT 900
                     ENVIRONMENT "${PERA_TEST_ENVIRONMENT}"
                     DISCOVERY_TIMEOUT 60)

if(PERA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE pera_render pera_render_internal pera_pictures PkgConfig::FFMPEG
                        benchmark::benchmark pera_warnings)
  target_compile_definitions(render_bench PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
