# pera_app: scenarios, the runner, recording. The pera command is a thin CLI over it, so that
# tests and benchmarks call the same library.
add_library(pera_app
  src/recorded_table.cpp
  src/robot_model_dynamics.cpp
  src/run_metrics.cpp
  src/run_figures.cpp
  src/run_folder.cpp
  src/run_output.cpp
  src/runner.cpp
  src/scenario_loader.cpp
  src/scenario_setup.cpp
  src/trajectory_csv.cpp
  src/trajectory_csv_writer.cpp
  src/urdf_robot_model.cpp
)
target_include_directories(pera_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_app PUBLIC pera_controller pera_plant yaml-cpp PRIVATE pera_warnings)
# tools/plot_run.py draws the figures of a run (run_figures.cpp).
target_compile_definitions(pera_app PRIVATE PERA_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_subdirectory(render)

add_executable(pera src/main.cpp)
target_link_libraries(pera PRIVATE pera_app pera_render pera_warnings)
