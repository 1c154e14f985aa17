# io/: a run's files. The run folder and its manifest (run_folder.hpp), the trajectory streamed
# to trajectory.csv (trajectory_csv_writer.hpp) or trajectory.npy (trajectory_npy_writer.hpp) and
# read back (trajectory_csv.hpp, trajectory_npy.hpp), the summary
# and timing YAML (run_output.hpp, run_summary.hpp), a recorded trajectory held to what a test
# expects (trajectory_fit.hpp), the figures the plot script makes (run_figures.hpp) and the
# torque certificate as a table and as YAML (certificate_report.hpp). On the scenario and the
# closed loop; nothing of the pictures, the sweeps or the command line.
add_library(pera_io
  src/certificate_report.cpp
  src/run_figures.cpp
  src/run_folder.cpp
  src/run_folder_reader.cpp
  src/run_output.cpp
  src/run_purpose.cpp
  src/run_summary.cpp
  src/study_folder.cpp
  src/trajectory_csv.cpp
  src/trajectory_csv_writer.cpp
  src/trajectory_fit.cpp
  src/trajectory_npy.cpp
  src/trajectory_npy_writer.cpp
  src/trajectory_stream.cpp
)
target_include_directories(pera_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_io PUBLIC pera_scenario pera_sim pera_common_files
  PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
