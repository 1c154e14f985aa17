# common/: what every layer may use and that is no layer's own (header-only, the standard library
# only): reading an input file with a size limit (bounded_file.hpp) and numbers as text
# (number_text.hpp). It includes nothing of pera's (tests/architecture/dependency_rule_test.cpp).
add_library(pera_common INTERFACE)
add_library(pera::common ALIAS pera_common)
target_compile_features(pera_common INTERFACE cxx_std_20)
target_include_directories(pera_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
