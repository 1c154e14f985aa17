# Test suites, one executable per module, run by ctest. Scenario files used by the tests are
# read from the source tree (PERA_SOURCE_DIR), outputs go below the build tree.
include(GoogleTest)

# The pera command renders snapshots through OSMesa, so every suite that runs it (and the render
# tests) needs the LeakSanitizer suppressions for Mesa's process-lifetime allocations.
set(PERA_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")

function(pera_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pera_app GTest::gtest GTest::gtest_main pera_warnings)
  target_compile_definitions(${name} PRIVATE
    PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PERA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    PERA_BINARY="$<TARGET_FILE:pera>")
  # Long regression runs get a generous timeout: under the sanitizers they take several times
  # longer than in Release.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES TIMEOUT 900 ENVIRONMENT "${PERA_TEST_ENVIRONMENT}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

pera_test(controller_tests
  controller/passivity_controller_test.cpp
  controller/port_hamiltonian_test.cpp
  controller/trajectory_test.cpp
)
pera_test(plant_tests
  plant/model_plant_test.cpp
  plant/robot_description_test.cpp
  plant/bullet_plant_test.cpp
  plant/sensed_plant_test.cpp
)
pera_test(app_tests
  app/cli_test.cpp
  app/cli_outputs_test.cpp
  app/determinism_test.cpp
  app/paper_regression_test.cpp
  app/run_folder_test.cpp
  app/runner_test.cpp
  app/scenario_loader_test.cpp
  app/urdf_robot_model_test.cpp
  app/bullet_regression_test.cpp
  app/bullet_scenario_test.cpp
)

if(PERA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(pera_bench benchmarks/pera_bench.cpp)
  target_link_libraries(pera_bench PRIVATE pera_app benchmark::benchmark pera_warnings)
  target_compile_definitions(pera_bench PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The renderer (its own folder: headless GL tests with their LeakSanitizer suppressions).
add_subdirectory(render)
