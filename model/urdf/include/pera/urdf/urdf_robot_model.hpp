// The rigid-body model of a URDF robot: the parsed description turned into the plain chain
// parameters of model::RigidChainModel (pera_model knows nothing of URDF).
#pragma once

#include <memory>

#include "pera/model/rigid_chain_model.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::urdf {

/// One rigid body per moving joint (fixed-attached links lumped, see ChainBody), the base frame
/// being the URDF root link's; gravity along -z of that frame; the joints' position and effort
/// limits.
model::RigidChainParameters rigid_chain_parameters(const RobotDescription& description,
                                                   double gravity = kStandardGravity);

std::shared_ptr<const model::RigidChainModel> make_urdf_robot_model(
    const RobotDescription& description, double gravity = kStandardGravity);

}  // namespace pera::urdf
