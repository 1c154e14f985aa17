# pera_plant: the physics side. Depends on Eigen, Bullet, urdfdom and assimp; never on the
# controller library. Third-party targets are IMPORTED, so their headers come in as SYSTEM
# includes and their warnings do not break our -Werror build.
find_package(PkgConfig REQUIRED)
# Bullet in double precision (DESIGN.md: plain find_package(Bullet) finds single precision).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(assimp REQUIRED CONFIG)

add_library(pera_plant
  src/bullet_plant.cpp
  src/joint_friction.cpp
  src/joint_stops.cpp
  src/model_plant.cpp
  src/robot_description.cpp
  src/sensed_plant.cpp
)
target_include_directories(pera_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_plant
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM assimp::assimp pera_warnings)
