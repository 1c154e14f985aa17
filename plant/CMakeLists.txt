# pera_plant: the physics side. Depends on Eigen (and, for the Bullet plant, on Bullet, urdfdom
# and assimp); never on the controller library.
add_library(pera_plant
  src/model_plant.cpp
)
target_include_directories(pera_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pera_plant PUBLIC Eigen3::Eigen PRIVATE pera_warnings)
