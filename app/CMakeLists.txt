# pera_app: the scenario (scenario/) and its files (io/) with pera check's report, the sweeps and
# tuning. The pera command is a thin CLI over it, so that tests and benchmarks call the same
# library.
add_library(pera_app
  src/certificate_command.cpp
  src/check_report.cpp
  src/gain_check.cpp
  src/sweep_command.cpp
  src/tune_command.cpp
)
target_include_directories(pera_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_app PUBLIC pera_studies pera_io pera_scenario PRIVATE pera_warnings)

# `pera render` is part of the command only.
add_executable(pera src/main.cpp src/render_command.cpp)
target_link_libraries(pera PRIVATE pera_app pera_pictures pera_warnings)
set_target_properties(pera PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PERA_EXE_DIR})
# Built with pera, so that `pera run` with snapshots works out of the build tree.
add_dependencies(pera pera_render_plugin)
