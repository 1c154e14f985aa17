# pera_controller: the paper's control laws and their machinery. Eigen and pera_model only, so
# that it can be built for and run on the real robot's control computer.
add_library(pera_controller
  src/approach_trajectory.cpp
  src/cartesian_circle_trajectory.cpp
  src/cartesian_path_ik.cpp
  src/cartesian_waypoint_trajectory.cpp
  src/circle_trajectory.cpp
  src/gravity_torque_bound.cpp
  src/joint_loop_stability.cpp
  src/inverse_kinematics.cpp
  src/joint_region.cpp
  src/lyapunov.cpp
  src/baseline_controllers.cpp
  src/passivity_controller.cpp
  src/quintic_spline_trajectory.cpp
  src/waypoint_trajectory.cpp
  src/port_hamiltonian.cpp
  src/starting_gains.cpp
  src/torque_certificate.cpp
  src/trajectory_tube.cpp
)
add_library(pera::controller ALIAS pera_controller)
target_compile_features(pera_controller PUBLIC cxx_std_20)
target_include_directories(pera_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_controller PUBLIC pera_model
  PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
