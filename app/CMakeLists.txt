# pera_app: scenarios, the runner, recording. The pera command is a thin CLI over it, so that
# tests and benchmarks call the same library.
add_library(pera_app
  src/recorded_table.cpp
  src/resource_paths.cpp
  src/run_metrics.cpp
  src/run_figures.cpp
  src/run_output.cpp
  src/runner.cpp
  src/scenario_loader.cpp
  src/scenario_setup.cpp
  src/trajectory_csv.cpp
)
target_include_directories(pera_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_app PUBLIC pera_controller pera_plant pera_urdf yaml-cpp
  PRIVATE pera_warnings)
# The data (assets/, tools/plot_run.py) is found next to the installed binary; a binary of the
# build tree falls back to this source tree (resource_paths.cpp only).
set_source_files_properties(src/resource_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS PERA_SOURCE_TREE_FALLBACK="${PROJECT_SOURCE_DIR}")

add_subdirectory(render)

add_executable(pera src/main.cpp)
target_link_libraries(pera PRIVATE pera_app pera_render pera_warnings)
