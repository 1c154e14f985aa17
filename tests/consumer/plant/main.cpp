// The installed Bullet plant on the installed PERA: its URDF read (urdfdom), its meshes loaded
// (assimp) as colliders (Bullet), released from rest. Usage: pera_plant_consumer PERA_URDF.
//
// Exit code 0 when joint 1, released from rest off the vertical, swings as a pendulum does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "pera/plant/bullet_plant.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/robot_meshes.hpp"

namespace {

constexpr double kRelease = 0.3;  // rad, joint 1 (the one gravity turns from hanging down)
// Released at rest with the other joints free, joint 1 swings through the bottom to -0.215 rad
// on the other side within 2 s (measured). Below -0.1 rad says the plant simulates the arm at
// all, with a factor 2 to spare; a plant that does not move it stays at +0.3 rad.
constexpr double kMustSwingBelow = -0.1;  // rad

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PERA_URDF\n", argv[0]);
    return 1;
  }
  try {
    const auto description = pera::urdf::load_meshes(pera::urdf::RobotDescription::load(argv[1]));
    pera::plant::BulletPlantOptions options;
    options.collision_shapes = true;
    pera::plant::BulletPlant plant(description, options);
    const pera::Vector zero = pera::Vector::Zero(plant.dof());
    pera::Vector q0 = zero;
    q0(0) = kRelease;
    plant.reset(q0, zero);
    double lowest = q0(0);
    for (int k = 0; k < 2000; ++k) {  // 2 s without torque
      plant.step(zero, 1e-3);
      lowest = std::min(lowest, plant.positions()(0));
    }
    std::printf("joint 1 released at %.3g rad swings down to %.4g rad within 2 s\n", kRelease,
                lowest);
    return std::isfinite(lowest) && lowest < kMustSwingBelow ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
