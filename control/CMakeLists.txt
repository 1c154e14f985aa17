# pera_control: the paper's control laws (the passivity-based controller, the baselines), the
# port-Hamiltonian tools they are computed with (Psi, P, J, u_ff) and the Lyapunov diagnostics.
# This is what a robot's control computer links, with pera_planning for its q_d(t) and
# pera_model: Eigen only, no branch and bound, no gain search (those are pera_analysis).
add_library(pera_control
  src/baseline_controllers.cpp
  src/lyapunov.cpp
  src/passivity_controller.cpp
  src/port_hamiltonian.cpp
)
add_library(pera::control ALIAS pera_control)
target_compile_features(pera_control PUBLIC cxx_std_20)
target_include_directories(pera_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_control PUBLIC pera_planning pera_model
  PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
