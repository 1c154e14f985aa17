# sim/: the closed loop, with no scenario and no YAML: a plant, a controller and a trajectory
# run at a fixed control period (runner.hpp), the run's metrics, the recorded rows and where
# they go (row_sink.hpp), and the one adapter that hands a law the plant's true velocity
# (true_velocity_controller.hpp): sim is the only place where a plant meets a controller.
#   pera_recorded_table  the recorded table and its columns alone (plain data, position-independent): the
#                        renderer module reads a run through it without the plant (Bullet).
#   pera_sim             the loop and its metrics, the ring and the writer thread the rows go
#                        through (row_ring.hpp, threaded_row_sink.hpp).
add_library(pera_recorded_table src/recorded_table.cpp src/trajectory_columns.cpp)
target_include_directories(pera_recorded_table PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_recorded_table PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
set_target_properties(pera_recorded_table PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(pera_sim
  src/error_spectrum.cpp
  src/row_ring.cpp
  src/run_metrics.cpp
  src/runner.cpp
  src/threaded_row_sink.cpp
)
find_package(Threads REQUIRED)
target_include_directories(pera_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_sim PUBLIC pera_recorded_table pera_control pera_planning pera_plant
  pera_model pera_common Threads::Threads PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
