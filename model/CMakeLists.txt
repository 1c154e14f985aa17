# model/: what a robot is.
#   pera_model        robot models (the paper's, a rigid chain), their equations of motion, the
#                     shared types and constants. Eigen and pera_common only: planning/ and
#                     control/ build on it and could run on the robot's control computer.
#   pera_urdf         a URDF robot description (urdfdom) and its rigid-chain model.
#   pera_urdf_meshes  the description's triangles (assimp): for the renderer and the Bullet
#                     plant's colliders, not for model-only users.
# Eigen is found here too, so that model/ can be added to another project on its own.
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

add_library(pera_model
  src/equations_of_motion.cpp
  src/paper_model.cpp
  src/rigid_chain_model.cpp
  src/robot_dynamics.cpp
  src/tool_kinematics.cpp
  src/types.cpp
)
add_library(pera::model ALIAS pera_model)
# C++20 for whoever links it (the headers need it): this project, a project that adds the
# folder, or a consumer of the installed package.
target_compile_features(pera_model PUBLIC cxx_std_20)
target_include_directories(pera_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The warnings target is this project's: a project that adds these folders builds without it.
target_link_libraries(pera_model PUBLIC pera_common Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)

find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(assimp REQUIRED CONFIG)

add_library(pera_urdf
  urdf/src/mass_changes.cpp
  urdf/src/robot_description.cpp
  urdf/src/urdf_robot_model.cpp
  urdf/src/urdf_text_checks.cpp
  urdf/src/urdf_tool_kinematics.cpp
)
add_library(pera::urdf ALIAS pera_urdf)
target_include_directories(pera_urdf PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/urdf/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(pera_urdf PUBLIC pera_model pera_common
  PRIVATE PkgConfig::URDFDOM $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)

add_library(pera_urdf_meshes urdf/src/robot_meshes.cpp)
add_library(pera::urdf_meshes ALIAS pera_urdf_meshes)
target_link_libraries(pera_urdf_meshes PUBLIC pera_urdf
  PRIVATE assimp::assimp $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:pera_warnings>>)
