#include "pera/app/urdf_robot_model.hpp"

namespace pera::app {

control::RigidChainParameters rigid_chain_parameters(const plant::RobotDescription& description,
                                                     double gravity) {
  control::RigidChainParameters p;
  p.name = "urdf:" + description.name();
  p.gravity = Eigen::Vector3d(0.0, 0.0, -gravity);
  for (const plant::ChainBody& b : description.chain_bodies()) {
    control::RigidBody body;
    body.joint_rotation = b.joint_origin.linear();
    body.joint_translation = b.joint_origin.translation();
    body.axis = b.axis;
    body.mass = b.inertial.mass;
    body.com = b.inertial.com;
    body.inertia = b.inertial.inertia;
    p.bodies.push_back(body);
  }
  return p;
}

std::shared_ptr<const control::RigidChainModel> make_urdf_robot_model(
    const plant::RobotDescription& description, double gravity) {
  return std::make_shared<control::RigidChainModel>(rigid_chain_parameters(description, gravity));
}

}  // namespace pera::app
