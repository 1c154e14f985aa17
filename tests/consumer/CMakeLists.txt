# A project outside the bench that uses the installed package the way a controller author would:
# find_package(pera) and the libraries a robot's control computer links only (control,
# planning, model, common). tests/consumer/install_test.sh configures it against a fresh install
# with the package lookups of Bullet, assimp, yaml-cpp and pkg-config disabled, so that it fails
# if the package reaches for any of them.
cmake_minimum_required(VERSION 3.25)
project(pera_consumer LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(pera 0.1 CONFIG REQUIRED)

# Nothing beyond the default components may have been loaded (not even the analysis library).
foreach(target pera::analysis pera::urdf pera::urdf_meshes pera::plant PkgConfig::URDFDOM
               PkgConfig::BULLET MuJoCo::MuJoCo
               assimp::assimp yaml-cpp)
  if(TARGET ${target})
    message(FATAL_ERROR "find_package(pera) without components defined ${target}")
  endif()
endforeach()

add_executable(pera_consumer main.cpp)
target_compile_options(pera_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(pera_consumer PRIVATE pera::model pera::planning pera::control)
