# scenario/: a scenario from its file to a validated spec (scenario_loader.hpp), compiled once
# into an immutable Setup (setup.hpp: the robot model, the plant, the controller and the
# trajectory from their builders, scenario_setup.hpp), what it costs (scenario_cost.hpp: the
# budget counts the loop's columns and the rows kept for the pictures, picture_rows.hpp), and
# run (run_setup.hpp: the closed loop of sim/ on a Setup's parts).
#   pera_picture_settings  header-only plain data: which pictures a scenario asks for
#                          (picture_settings, snapshot_requests, frame_sequence,
#                          video_request), what the renderer reads without linking the
#                          scenario.
#   pera_scenario          the spec, its loader and its Setup. Its own library so that the
#                          loader's fuzz target (tests/fuzz) builds without the run folders, the
#                          outputs, the sweeps, tuning and the pictures.
add_library(pera_picture_settings INTERFACE)
target_include_directories(pera_picture_settings INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_picture_settings INTERFACE Eigen3::Eigen)

add_library(pera_scenario
  src/picture_rows.cpp
  src/certificate_task.cpp
  src/loop_check.cpp
  src/run_setup.cpp
  src/scenario_cost.cpp
  src/scenario_loader.cpp
  src/scenario_schema.cpp
  src/yaml_reading.cpp
  src/plant_controller_readers.cpp
  src/trajectory_reader.cpp
  src/output_reader.cpp
  src/spec_validation.cpp
  src/scenario_setup.cpp
  src/setup.cpp
  src/waypoint_csv.cpp
)
target_include_directories(pera_scenario PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_scenario PUBLIC pera_sim pera_analysis pera_plant pera_urdf
  pera_common_files pera_picture_settings yaml-cpp PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
