# Bring your own simulator (docs/cpp_api.md): programs outside the bench built against the
# installed package. Configure with -DCMAKE_PREFIX_PATH=<the prefix pera was installed into>.
cmake_minimum_required(VERSION 3.25)
project(pera_own_simulator LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# scenario: the loader, the Setup and everything it builds (plant brings MuJoCo::MuJoCo); io: the
# run-folder reader.
find_package(pera 0.1 CONFIG REQUIRED COMPONENTS scenario io)

# MuJoCo for our own loop. Debian's mujocoConfig.cmake (libmujoco-dev 2.2.2) names an include
# folder it does not install (/usr/include/libqhull_r), so find_package(mujoco) fails; the header
# and the library are found directly instead. peraConfig.cmake has already made this target for
# pera::plant; the lines below make it where it has not.
if(NOT TARGET MuJoCo::MuJoCo)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
  find_library(MUJOCO_LIBRARY mujoco REQUIRED)
  add_library(MuJoCo::MuJoCo UNKNOWN IMPORTED)
  set_target_properties(MuJoCo::MuJoCo PROPERTIES IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()

foreach(program own_loop mujoco_loop read_run)
  add_executable(${program} ${program}.cpp)
  target_compile_options(${program} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()
target_link_libraries(own_loop PRIVATE pera::scenario)
target_link_libraries(mujoco_loop PRIVATE pera::scenario MuJoCo::MuJoCo)
target_link_libraries(read_run PRIVATE pera::io)
