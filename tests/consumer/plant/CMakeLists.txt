# An outside project that wants the engines: find_package(pera COMPONENTS plant) must find the
# private dependencies of the static libraries (urdfdom, assimp, Bullet) so that it links.
cmake_minimum_required(VERSION 3.25)
project(pera_plant_consumer LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(pera 0.1 CONFIG REQUIRED COMPONENTS plant)

add_executable(pera_plant_consumer main.cpp)
target_compile_options(pera_plant_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(pera_plant_consumer PRIVATE pera::plant pera::urdf_meshes)
