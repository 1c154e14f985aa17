// The tool frame of a URDF robot as model::ChainToolKinematics: the position of a link's
// origin through the moving joints it rides on (the description's chain bodies).
#pragma once

#include <memory>
#include <string>

#include "pera/model/tool_kinematics.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::urdf {

/// The link that is the tool by default: the deepest link fixed to the last moving body (the
/// PERA's tool0).
int default_tool_link(const RobotDescription& description);

/// Throws DescriptionError for a link the description does not have, or one fixed to the base
/// (no joint moves it).
std::shared_ptr<const model::ChainToolKinematics> make_urdf_tool_kinematics(
    const RobotDescription& description, const std::string& link);

}  // namespace pera::urdf
