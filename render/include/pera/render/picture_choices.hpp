// What a scenario's pictures show and how, chosen here from the scenario so that the renderer
// takes plain data (pera/render/run_to_draw.hpp) and knows nothing of scenarios.
#pragma once

#include <memory>
#include <string>

#include "pera/render/picture_style.hpp"
#include "pera/render/run_to_draw.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

/// The URDF the pictures show when the plant is not a URDF robot: the PERA's
/// (assets/pera/pera.urdf of this source tree), whose kinematics are the paper model's
/// (docs/pera_models.md, "Kinematics that reproduce V").
std::string default_robot_urdf();

/// The robot a scenario's pictures show, parsed (the renderer loads its meshes): the plant's
/// URDF robot if it has one, else the PERA.
std::shared_ptr<const urdf::RobotDescription> robot_to_draw(const scenario::Scenario& scenario);

/// The picture style for a scenario: for a circle, dashes that divide its period (40 a lap),
/// so the laps overlay dash on dash; the side view's plane fitted after the approach phase.
PictureStyle picture_style_for(const scenario::Scenario& scenario);

/// Everything the renderer needs of a scenario besides the table and the robot.
RunToDraw run_to_draw(const scenario::Scenario& scenario, const std::string& run_dir);

}  // namespace pera::render
