# The pera executable and the renderer module it loads live in one folder.
set(PERA_EXE_DIR ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(render)

# pera_app: the scenario (scenario/) and its files (io/) with pera check's report, the sweeps and
# tuning. The pera command is a thin CLI over it, so that tests and benchmarks call the same
# library.
add_library(pera_app
  src/certificate_command.cpp
  src/check_report.cpp
  src/gain_check.cpp
  src/sweep.cpp
  src/sweep_command.cpp
  src/sweep_spec.cpp
  src/tune.cpp
)
target_include_directories(pera_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# NLopt: the derivative-free constrained optimiser (COBYLA) of pera tune.
find_package(NLopt REQUIRED)
target_link_libraries(pera_app PUBLIC pera_io pera_scenario pera_render_headers
  PRIVATE NLopt::nlopt pera_warnings)

# The pictures side of the command: what a scenario's pictures show, `pera render`, and loading
# the renderer module (dlopen) when pictures are asked for. It does not link the renderer.
add_library(pera_pictures
  src/picture_choices.cpp
  src/render_command.cpp
  src/renderer_loader.cpp
  src/run_pictures.cpp
)
target_link_libraries(pera_pictures PUBLIC pera_app PRIVATE ${CMAKE_DL_LIBS} pera_warnings)

add_executable(pera src/main.cpp)
target_link_libraries(pera PRIVATE pera_pictures pera_warnings)
set_target_properties(pera PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PERA_EXE_DIR})
# Built with pera, so that `pera run` with snapshots works out of the build tree.
add_dependencies(pera pera_render_plugin)
