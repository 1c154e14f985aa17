# The scenario loader's libFuzzer target (docs/fuzzing.md), in a PERA_FUZZ build only: the
# top-level CMakeLists.txt instruments every target for coverage (fuzzer-no-link); linking with
# -fsanitize=fuzzer adds libFuzzer's main. Run it with tools/fuzz_loader.sh.
add_executable(scenario_loader_fuzz scenario_loader_fuzz.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE pera_scenario pera_warnings)
target_link_options(scenario_loader_fuzz PRIVATE -fsanitize=fuzzer)
# The PERA's URDF, read once at start-up: the only robot file the fuzzed scenarios may name.
target_compile_definitions(scenario_loader_fuzz PRIVATE PERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
