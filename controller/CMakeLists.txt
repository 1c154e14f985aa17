# pera_controller: the paper's control laws and their machinery. Eigen only, so that it can be
# built for and run on the real robot's control computer.
add_library(pera_controller
  src/approach_trajectory.cpp
  src/circle_trajectory.cpp
  src/lyapunov.cpp
  src/paper_model.cpp
  src/passivity_controller.cpp
  src/port_hamiltonian.cpp
  src/rigid_chain_model.cpp
  src/robot_dynamics.cpp
  src/types.cpp
)
target_include_directories(pera_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_controller PUBLIC Eigen3::Eigen PRIVATE pera_warnings)
