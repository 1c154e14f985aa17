# pera_planning: what the arm is asked to do. The desired trajectories q_d(t) (the Trajectory
# interface, constant, circle, approach, quintic splines through waypoints) and the inverse
# kinematics that turns a Cartesian path of the tool into one. Eigen and pera_model only.
add_library(pera_planning
  src/approach_trajectory.cpp
  src/cartesian_circle_trajectory.cpp
  src/cartesian_path_ik.cpp
  src/cartesian_waypoint_trajectory.cpp
  src/circle_trajectory.cpp
  src/inverse_kinematics.cpp
  src/quintic_spline_trajectory.cpp
  src/task_axes.cpp
  src/waypoint_trajectory.cpp
)
add_library(pera::planning ALIAS pera_planning)
target_compile_features(pera_planning PUBLIC cxx_std_20)
target_include_directories(pera_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_planning PUBLIC pera_model
  PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
