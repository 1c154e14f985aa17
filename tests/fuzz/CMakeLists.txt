# The libFuzzer targets (docs/fuzzing.md), in a PERA_FUZZ build only: the top-level
# CMakeLists.txt instruments every target for coverage (fuzzer-no-link); linking with
# -fsanitize=fuzzer adds libFuzzer's main. Run them with tools/fuzz_loader.sh.
# The scenario loader's target.
add_executable(scenario_loader_fuzz scenario_loader_fuzz.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE pera_scenario pera_warnings)
target_link_options(scenario_loader_fuzz PRIVATE -fsanitize=fuzzer)
# The PERA's URDF, read once at start-up: the only robot file the fuzzed scenarios may name.
target_compile_definitions(scenario_loader_fuzz PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The sweep and tune file readers' targets: each writes its input as a study file into a
# scratch folder of its own beside a fixed base scenario (study_file_fuzz.hpp), then reads it.
foreach(target sweep_file_fuzz tune_file_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE pera_studies pera_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # The PERA's URDF for the base scenario, and a CSV a `csv` trajectory can name.
  target_compile_definitions(${target} PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
