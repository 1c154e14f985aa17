# studies/: many runs of one scenario. Sweeps over a grid or random draws of its parameters
# (sweep_spec.hpp, sweep.hpp: runs in parallel threads, runs.csv, merging shards) and the gain
# tuning (tune.hpp: NLopt's COBYLA under the limits, the torque certificate holding); two runs'
# folders compared joint by joint (run_comparison.hpp, compare_report.hpp: pera compare). On the
# scenario and its files (io/); their command lines are the command's (app/).
add_library(pera_studies
  src/compare_report.cpp
  src/run_comparison.cpp
  src/sweep.cpp
  src/sweep_outputs.cpp
  src/sweep_records.cpp
  src/study_file.cpp
  src/sweep_spec.cpp
  src/tune.cpp
  src/tune_spec.cpp
)
target_include_directories(pera_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# NLopt: the derivative-free constrained optimiser (COBYLA) of pera tune.
find_package(NLopt REQUIRED)
target_link_libraries(pera_studies PUBLIC pera_io pera_scenario yaml-cpp
  PRIVATE NLopt::nlopt pera_warnings)
