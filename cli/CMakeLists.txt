# cli/: the pera command. pera_cli holds its commands over the libraries below it (pera check's
# reports: check_report, gain_check, certificate_command, key_listing; pera sweep, pera tune and
# pera compare), the one table of exit codes (src/exit_codes.hpp) and the one handler of SIGINT and SIGTERM
# (src/stop_signal.hpp), so that tests call the same code; the executable adds main and
# pera render. It is built into PERA_EXE_DIR (build/app/pera, where the scripts and the docs
# look), next to the renderer module it loads.
add_library(pera_cli
  src/certificate_command.cpp
  src/certificate_progress.cpp
  src/check_report.cpp
  src/compare_command.cpp
  src/gain_check.cpp
  src/key_listing.cpp
  src/stop_signal.cpp
  src/sweep_command.cpp
  src/tune_command.cpp
)
target_include_directories(pera_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_cli PUBLIC pera_studies pera_io pera_scenario PRIVATE pera_warnings)

# `pera render` is part of the command only.
add_executable(pera src/main.cpp src/render_command.cpp)
target_link_libraries(pera PRIVATE pera_cli pera_pictures pera_warnings)
set_target_properties(pera PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PERA_EXE_DIR})
# Built with pera, so that `pera run` with snapshots works out of the build tree.
add_dependencies(pera pera_render_plugin)
