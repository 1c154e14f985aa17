#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::urdf {

model::RigidChainParameters rigid_chain_parameters(const RobotDescription& description,
                                                   double gravity) {
  model::RigidChainParameters p;
  p.name = "urdf:" + description.name();
  p.gravity = Eigen::Vector3d(0.0, 0.0, -gravity);
  for (const ChainBody& b : description.chain_bodies()) {
    model::RigidBody body;
    body.joint_rotation = b.joint_origin.linear();
    body.joint_translation = b.joint_origin.translation();
    body.axis = b.axis;
    body.mass = b.inertial.mass;
    body.com = b.inertial.com;
    body.inertia = b.inertial.inertia;
    p.bodies.push_back(body);
  }
  p.limits.lower = description.lower_limits();
  p.limits.upper = description.upper_limits();
  p.limits.effort = description.effort_limits();
  return p;
}

std::shared_ptr<const model::RigidChainModel> make_urdf_robot_model(
    const RobotDescription& description, double gravity) {
  return std::make_shared<model::RigidChainModel>(rigid_chain_parameters(description, gravity));
}

}  // namespace pera::urdf
