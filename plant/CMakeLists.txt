# pera_plant: the physics side. Builds on model/ (the equations of motion for the model plant,
# the URDF description and its meshes for the Bullet plant) and Bullet; never on planning/,
# control/ or analysis/ (tests/architecture/dependency_rule_test.cpp). Third-party targets are
# IMPORTED, so their headers come in as SYSTEM includes and their warnings do not break our
# -Werror build.
find_package(PkgConfig REQUIRED)
# Bullet in double precision (docs/bullet.md: plain find_package(Bullet) finds single precision).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_library(pera_plant
  src/bullet_plant.cpp
  src/joint_friction.cpp
  src/joint_stops.cpp
  src/model_plant.cpp
  src/sensed_plant.cpp
)
add_library(pera::plant ALIAS pera_plant)
target_compile_features(pera_plant PUBLIC cxx_std_20)
target_include_directories(pera_plant PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_plant
  PUBLIC pera_model pera_urdf
  PRIVATE pera_urdf_meshes PkgConfig::BULLET
  $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
