// The controller's rigid-body model of a URDF robot: the parsed description (plant/) turned into
// the plain chain parameters of control::RigidChainModel (controller/ knows nothing of URDF).
#pragma once

#include <memory>

#include "pera/controller/rigid_chain_model.hpp"
#include "pera/plant/robot_description.hpp"

namespace pera::app {

/// Standard gravity [m/s^2], the paper's g; a URDF does not carry one.
inline constexpr double kStandardGravity = 9.81;

/// One rigid body per moving joint (fixed-attached links lumped, see plant::ChainBody), the
/// base frame being the URDF root link's; gravity along -z of that frame.
control::RigidChainParameters rigid_chain_parameters(const plant::RobotDescription& description,
                                                     double gravity = kStandardGravity);

std::shared_ptr<const control::RigidChainModel> make_urdf_robot_model(
    const plant::RobotDescription& description, double gravity = kStandardGravity);

}  // namespace pera::app
