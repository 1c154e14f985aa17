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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

add_subdirectory(model)
add_subdirectory(controller)
add_subdirectory(plant)
add_subdirectory(app)
include(cmake/pera_install.cmake)

if(PERA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
