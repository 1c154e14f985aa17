# pera_plant: the physics side. Builds on model/ (the equations of motion for the model plant,
# the URDF description and its meshes for the engines), Bullet and MuJoCo; never on planning/,
# control/ or analysis/ (tests/architecture/dependency_rule_test.cpp). Third-party targets are
# IMPORTED, so their headers come in as SYSTEM includes and their warnings do not break our
# -Werror build.
find_package(PkgConfig REQUIRED)
# Bullet in double precision (docs/bullet.md: plain find_package(Bullet) finds single precision).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# MuJoCo (Debian libmujoco-dev 2.2.2) by header and library, not by its CMake package: Debian's
# mujocoConfig.cmake names an include folder it does not install (/usr/include/libqhull_r),
# which is an error at generation time. The imported target's name is fixed: the installed
# static pera_plant names it as a link dependency, and peraConfig.cmake makes it the same way.
if(NOT TARGET MuJoCo::MuJoCo)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY mujoco)
  if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
    message(FATAL_ERROR "MuJoCo not found (mujoco/mujoco.h and libmujoco): install Debian's "
      "libmujoco-dev (tools/bootstrap.sh does), or set MUJOCO_INCLUDE_DIR and MUJOCO_LIBRARY")
  endif()
  add_library(MuJoCo::MuJoCo UNKNOWN IMPORTED GLOBAL)
  set_target_properties(MuJoCo::MuJoCo PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})
endif()

add_library(pera_plant
  src/bullet_plant.cpp
  src/engine_step.cpp
  src/joint_friction.cpp
  src/joint_stops.cpp
  src/model_plant.cpp
  src/mujoco_plant.cpp
  src/mujoco_urdf.cpp
  src/sensed_plant.cpp
)
add_library(pera::plant ALIAS pera_plant)
target_compile_features(pera_plant PUBLIC cxx_std_20)
target_include_directories(pera_plant PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_plant
  PUBLIC pera_model pera_urdf
  PRIVATE pera_urdf_meshes PkgConfig::BULLET MuJoCo::MuJoCo
  $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
