# Test suites, one executable per module, run by ctest. Scenario files used by the tests are
# read from the source tree (PERA_SOURCE_DIR), outputs go below the build tree.
include(GoogleTest)

# The pera command renders snapshots through OSMesa, so every suite that runs it (and the render
# tests) needs the LeakSanitizer suppressions for Mesa's process-lifetime allocations.
set(PERA_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")

function(pera_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pera_cli pera_urdf_meshes GTest::gtest GTest::gtest_main
                        pera_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PERA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    PERA_BINARY="$<TARGET_FILE:pera>"
    PERA_BUILD_TYPE="${CMAKE_BUILD_TYPE}$<$<BOOL:${PERA_SANITIZE}>:+sanitize>")
  # Long regression runs get a generous timeout: under the sanitizers they take several times
  # longer than in Release.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES TIMEOUT 900 ENVIRONMENT "${PERA_TEST_ENVIRONMENT}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

# One executable per layer (planning, control, analysis: tests/<layer>/); the fixtures shared by
# the control and analysis suites (the paper's gains, a coupled test arm) are in tests/control/.
pera_test(planning_tests
  planning/cartesian_circle_test.cpp
  planning/cartesian_waypoint_test.cpp
  planning/trajectory_test.cpp
  planning/waypoint_trajectory_test.cpp
)
pera_test(control_tests
  control/baseline_controllers_test.cpp
  control/passivity_controller_test.cpp
  control/port_hamiltonian_test.cpp
)
# Its own executable: it replaces the global operator new/delete to count allocations.
pera_test(control_fault_tests
  control/controller_faults_test.cpp
)
# The same for the closed loop with its rows streamed through the writer thread.
pera_test(loop_allocation_tests
  sim/loop_allocation_test.cpp
)
pera_test(analysis_tests
  analysis/joint_loop_stability_test.cpp
  analysis/torque_certificate_test.cpp
)
pera_test(model_tests
  model/potential_derivative_bound_test.cpp
  model/potential_gradient_enclosure_test.cpp
  model/fast_mass_matrix_and_bias_test.cpp
  model/mass_changes_test.cpp
  model/paper_model_dynamics_test.cpp
  model/rigid_chain_inverse_dynamics_test.cpp
  model/robot_description_test.cpp
  model/tool_kinematics_test.cpp
  model/urdf_robot_model_test.cpp
)
# The dependency rule of the layers: reads the source tree, links no layer.
add_executable(architecture_tests architecture/dependency_rule_test.cpp)
target_link_libraries(architecture_tests PRIVATE GTest::gtest GTest::gtest_main pera_warnings)
target_compile_definitions(architecture_tests PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(architecture_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60)
pera_test(plant_tests
  plant/model_plant_test.cpp
  plant/bullet_plant_test.cpp
  plant/joint_stops_test.cpp
  plant/mujoco_plant_test.cpp
  plant/sensed_plant_test.cpp
)
# The layers above plant (tests/<layer>/: sim, scenario with the regression runs, io with the
# golden outputs, studies, cli with the command's own tests); tests/support/test_files.hpp is
# their shared helper.
pera_test(sim_tests
  sim/determinism_test.cpp
  sim/error_spectrum_test.cpp
  sim/runner_test.cpp
  sim/threaded_row_sink_test.cpp
)
pera_test(scenario_tests
  scenario/bullet_regression_test.cpp
  scenario/bullet_scenario_test.cpp
  scenario/compile_once_test.cpp
  scenario/coupled_loop_test.cpp
  scenario/engine_agreement_test.cpp
  scenario/loop_analysis_test.cpp
  scenario/lyapunov_switch_test.cpp
  scenario/oscillation_test.cpp
  scenario/other_arms_test.cpp
  scenario/output_columns_test.cpp
  scenario/paper_regression_test.cpp
  scenario/picture_rows_test.cpp
  scenario/readme_keys_test.cpp
  scenario/scenario_cost_test.cpp
  scenario/scenario_loader_test.cpp
  scenario/scenario_variation_test.cpp
  scenario/task_axes_test.cpp
  scenario/starting_gains_scenario_test.cpp
  scenario/trajectory_types_test.cpp
)
pera_test(io_tests
  io/certificate_budget_test.cpp
  io/certificate_report_test.cpp
  io/golden_outputs_test.cpp
  io/run_folder_reader_test.cpp
  io/run_folder_test.cpp
  io/study_folder_test.cpp
  io/trajectory_csv_test.cpp
  io/trajectory_fit_test.cpp
  io/trajectory_npy_test.cpp
)
pera_test(studies_tests
  studies/run_comparison_test.cpp
  studies/study_folders_test.cpp
  studies/sweep_columns_test.cpp
  studies/sweep_test.cpp
  studies/tune_test.cpp
)
pera_test(cli_tests
  cli/cli_certificate_stop_test.cpp
  cli/cli_compare_test.cpp
  cli/cli_outputs_test.cpp
  cli/cli_render_test.cpp
  cli/cli_test.cpp
)

if(PERA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(pera_bench benchmarks/pera_bench.cpp)
  target_link_libraries(pera_bench PRIVATE pera_cli benchmark::benchmark pera_warnings)
  target_compile_definitions(pera_bench PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # MuJoCo as a speed yardstick (docs/benchmarks.md). MuJoCo is a required dependency of the
  # plant library (MuJoCo::MuJoCo, plant/CMakeLists.txt), so the yardstick is always built.
  add_executable(mujoco_yardstick benchmarks/mujoco_yardstick.cpp)
  target_link_libraries(mujoco_yardstick PRIVATE pera_plant MuJoCo::MuJoCo pera_warnings)
  target_compile_definitions(mujoco_yardstick PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The Bullet and MuJoCo plants' ticks against a bare MuJoCo RK4 step (docs/engines.md).
  add_executable(engine_bench benchmarks/engine_bench.cpp)
  target_link_libraries(engine_bench PRIVATE pera_plant MuJoCo::MuJoCo benchmark::benchmark
                        pera_warnings)
  target_compile_definitions(engine_bench PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Worst-case and tail latency of one controller update: a plain program (percentiles of
  # individually timed calls, which Google Benchmark's averages do not give).
  add_executable(controller_latency benchmarks/controller_latency.cpp)
  target_link_libraries(controller_latency PRIVATE pera_cli pera_warnings)
  target_compile_definitions(controller_latency PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # How soon the torque certificate stops once its stop flag is set (a signal): a plain program.
  add_executable(certificate_stop_latency benchmarks/certificate_stop_latency.cpp)
  target_link_libraries(certificate_stop_latency PRIVATE pera_cli pera_warnings)
  target_compile_definitions(certificate_stop_latency PRIVATE
    PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The renderer (its own folder: headless GL tests with their LeakSanitizer suppressions).
add_subdirectory(render)

# The installed package (tests/consumer/install_test.sh): a fresh install into the build tree,
# then an outside project built against it and the installed pera command run from elsewhere.
set(PERA_TEST_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/install_test/prefix)
set(PERA_INSTALL_TEST ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install_test.sh)
add_test(NAME install_tree
         COMMAND ${PERA_INSTALL_TEST} install ${PROJECT_BINARY_DIR} ${PERA_TEST_PREFIX})
set_tests_properties(install_tree PROPERTIES FIXTURES_SETUP pera_installed)
add_test(NAME install_consumer
         COMMAND ${PERA_INSTALL_TEST} consumer ${PERA_TEST_PREFIX}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CXX_COMPILER} ${PERA_SANITIZE})
add_test(NAME install_plant_consumer
         COMMAND ${PERA_INSTALL_TEST} plant_consumer ${PERA_TEST_PREFIX}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer/plant ${CMAKE_CXX_COMPILER} ${PERA_SANITIZE})
add_test(NAME install_command COMMAND ${PERA_INSTALL_TEST} command ${PERA_TEST_PREFIX})
# docs/cpp_api.md's examples (examples/own_simulator): a scenario's controller in loops of
# their own (RK4 of the model, MuJoCo's mj_step) and a run folder read back.
add_test(NAME install_examples
         COMMAND ${PERA_INSTALL_TEST} examples ${PERA_TEST_PREFIX}
                 ${PROJECT_SOURCE_DIR}/examples/own_simulator ${CMAKE_CXX_COMPILER} ${PERA_SANITIZE})
# A consumer compiles Eigen code at -O2 (about 20 s here on a free core).
set_tests_properties(install_consumer install_plant_consumer install_command install_examples
  PROPERTIES
  FIXTURES_REQUIRED pera_installed TIMEOUT 600 SKIP_RETURN_CODE 77
  ENVIRONMENT "${PERA_TEST_ENVIRONMENT}")
if(PERA_BUILD_PYTHON)
  # The installed Python module, imported by the system python3 from a folder outside the trees.
  add_test(NAME install_python
           COMMAND ${PERA_INSTALL_TEST} python ${PERA_TEST_PREFIX} ${Python3_EXECUTABLE}
                   ${PERA_PYTHON_INSTALL_DIR})
  set_tests_properties(install_python PROPERTIES FIXTURES_REQUIRED pera_installed TIMEOUT 600
    ENVIRONMENT "${PERA_TEST_ENVIRONMENT}")
endif()
if(CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache for the consumer too (CMake reads the variable from the environment).
  set_property(TEST install_consumer install_plant_consumer install_examples APPEND PROPERTY
    ENVIRONMENT "CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()

# Every example of the README and docs/ (sh, yaml and python blocks, the command synopsis) run
# as a reader would (tests/docs/doc_examples.py; the exempt blocks are listed there with why).
set(PERA_DOC_EXAMPLES_ARGS --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR}
    --pera $<TARGET_FILE:pera>)
if(PERA_BUILD_PYTHON)
  list(APPEND PERA_DOC_EXAMPLES_ARGS --python-module ${PROJECT_BINARY_DIR}/python)
endif()
add_test(NAME doc_examples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_examples.py
                 ${PERA_DOC_EXAMPLES_ARGS})
set_tests_properties(doc_examples PROPERTIES TIMEOUT 900 ENVIRONMENT "${PERA_TEST_ENVIRONMENT}")

# The figures show their data (tests/figures/figure_axes_test.py): a run's error panels scaled to
# each joint's errors with the threshold band where it is in range; a sweep's figures one per
# parameter and headline, coloured by the other parameter. Needs /usr/bin/python3 with matplotlib.
add_test(NAME figure_axes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/figures/figure_axes_test.py
                 --pera $<TARGET_FILE:pera> --source ${PROJECT_SOURCE_DIR})
set_tests_properties(figure_axes PROPERTIES TIMEOUT 900 ENVIRONMENT "${PERA_TEST_ENVIRONMENT}")

# The scale-out scripts (tests/scale_out/scale_out_test.sh): a sweep as a 4-task Slurm job array
# on a one-node loopback cluster, and as 4 GNU parallel shards, each merged and compared with one
# process's bytes. Slurm, munge and parallel are test-only extras (.ci/run installs them): without
# them the tests are skipped (exit 77) naming the package. They run under the sanitizers too: they
# only spawn the pera binary, which inherits the sanitizer options.
set(PERA_SCALE_OUT_TEST ${CMAKE_CURRENT_SOURCE_DIR}/scale_out/scale_out_test.sh)
add_test(NAME sweep_slurm_array
         COMMAND ${PERA_SCALE_OUT_TEST} slurm $<TARGET_FILE:pera> ${PROJECT_SOURCE_DIR})
add_test(NAME sweep_gnu_parallel
         COMMAND ${PERA_SCALE_OUT_TEST} parallel $<TARGET_FILE:pera> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_slurm_array sweep_gnu_parallel PROPERTIES
  TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT "${PERA_TEST_ENVIRONMENT}")
