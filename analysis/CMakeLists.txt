# pera_analysis: what is proved or designed about a control law before it runs, off the robot.
# The torque certificate (branch and bound of the gravity torque over joint regions and the tube
# around a trajectory), the sampled joint loop's stability and the starting gains designed from
# it. Builds on pera_control, pera_planning and pera_model; nothing on the robot links it.
add_library(pera_analysis
  src/box_budget.cpp
  src/coupled_loop.cpp
  src/gravity_torque_bound.cpp
  src/joint_loop_stability.cpp
  src/joint_region.cpp
  src/loop_analysis.cpp
  src/starting_gains.cpp
  src/torque_certificate.cpp
  src/trajectory_tube.cpp
)
add_library(pera::analysis ALIAS pera_analysis)
target_compile_features(pera_analysis PUBLIC cxx_std_20)
target_include_directories(pera_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_analysis PUBLIC pera_control pera_planning pera_model
  PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
