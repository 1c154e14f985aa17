# common/: what every layer may use and that is no layer's own (header-only, the standard library
# only): reading an input file with a size limit (bounded_file.hpp) and numbers as text
# (number_text.hpp). It includes nothing of pera's (tests/architecture/dependency_rule_test.cpp).
add_library(pera_common INTERFACE)
add_library(pera::common ALIAS pera_common)
target_compile_features(pera_common INTERFACE cxx_std_20)
target_include_directories(pera_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)

# pera_common_files: the compiled part of common/, for the programs (not installed with the
# headers-only pera::common): a file written atomically (atomic_file.hpp), a progress bar on
# the terminal (progress_bar.hpp), real subfolders to write into (real_folder.hpp) and where the
# data folder is (resource_paths.hpp).
# Position-independent: the renderer module links it (its PNG and video files).
add_library(pera_common_files
  src/atomic_file.cpp
  src/progress_bar.cpp
  src/real_folder.cpp
  src/resource_paths.cpp
)
target_include_directories(pera_common_files PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_common_files PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
set_target_properties(pera_common_files PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The data (assets/, tools/plot_run.py) is found next to the installed binary; a binary of the
# build tree falls back to this source tree (resource_paths.cpp only).
set_source_files_properties(src/resource_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS PERA_SOURCE_TREE_FALLBACK="${PROJECT_SOURCE_DIR}")
