cmake_minimum_required(VERSION 3.25)
project(pera_bench VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulations in the tests are long, and Eigen is slow without -O2.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PERA_WERROR "Treat compiler warnings as errors" ON)
option(PERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PERA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PERA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PERA_FUZZ "Build only the scenario loader's libFuzzer target (clang; docs/fuzzing.md)" OFF)
# The Python module (python/, docs/python.md) needs pybind11 and the system Python 3; it is left
# out of a sanitizer build, which a plain python3 cannot load (the ASan runtime must come first).
# The interpreter is the system's: the python3 first on PATH may be another one (a pyenv build)
# with another ABI and without the Debian packages (numpy, pytest) the module and its tests use.
# Python3 is found before pybind11 so that pybind11 uses FindPython3's result.
set(_pera_python_default OFF)
if(NOT PERA_SANITIZE AND NOT PERA_FUZZ)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
    if(pybind11_FOUND)
      set(_pera_python_default ON)
    endif()
  endif()
endif()
option(PERA_BUILD_PYTHON "Build the Python module pera (pybind11; docs/python.md)"
       ${_pera_python_default})

# Warnings for the project's own targets only (third-party headers come in as SYSTEM).
add_library(pera_warnings INTERFACE)
target_compile_options(pera_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Woverloaded-virtual)
if(PERA_WERROR)
  target_compile_options(pera_warnings INTERFACE -Werror)
endif()

if(PERA_SANITIZE)
  # float-cast-overflow is not part of GCC's "undefined": a double-to-int cast out of range is
  # undefined behaviour that would otherwise go unseen.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# The fuzz build (tools/fuzz_loader.sh): every target instrumented for libFuzzer's coverage and
# built with ASan and UBSan, only the fuzz target and what it links built by default, no tests,
# no install rules. System libraries (yaml-cpp, urdfdom, Bullet) stay uninstrumented.
set(PERA_EXCLUDE_FROM_ALL)
if(PERA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PERA_FUZZ needs clang (libFuzzer is clang's), not "
      "${CMAKE_CXX_COMPILER_ID}: configure a fresh build folder with -DCMAKE_CXX_COMPILER=clang++ "
      "(tools/fuzz_loader.sh does)")
  endif()
  if(PERA_SANITIZE)
    message(FATAL_ERROR "PERA_FUZZ builds with ASan and UBSan already: leave PERA_SANITIZE off")
  endif()
  # float-cast-overflow is in clang's "undefined"; named for symmetry with PERA_SANITIZE. The
  # libstdc++ assertions catch what ASan cannot (front() of an empty vector, an index within the
  # capacity); -O1 as libFuzzer's documentation recommends, over the build type's level.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS -O1)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  set(PERA_EXCLUDE_FROM_ALL EXCLUDE_FROM_ALL)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# The layers, each on those before it only (tests/architecture/dependency_rule_test.cpp):
# common <- model (urdf) <- planning <- control <- analysis; plant builds on model, never on
# planning, control or analysis; sim on plant, control and planning; scenario on sim and
# analysis; io on scenario; render and studies on io; cli and python on everything.
add_subdirectory(common ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(model ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(planning ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(control ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(analysis ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(plant ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(sim ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(scenario ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(io ${PERA_EXCLUDE_FROM_ALL})
# The pera executable and the renderer module it loads live in one folder: build/app/, where
# the scripts and the docs look for it.
set(PERA_EXE_DIR ${PROJECT_BINARY_DIR}/app)
add_subdirectory(render ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(studies ${PERA_EXCLUDE_FROM_ALL})
add_subdirectory(cli ${PERA_EXCLUDE_FROM_ALL})
if(PERA_FUZZ)
  add_subdirectory(tests/fuzz)
  return()  # a fuzz build has no install rules and no test suites
endif()
if(PERA_BUILD_TESTS)
  enable_testing()
endif()
if(PERA_BUILD_PYTHON)
  if(PERA_SANITIZE)
    message(FATAL_ERROR "PERA_BUILD_PYTHON with PERA_SANITIZE: a plain python3 cannot load an "
      "ASan-instrumented module; leave one of them off")
  endif()
  add_subdirectory(python)
endif()
include(cmake/pera_install.cmake)

if(PERA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
