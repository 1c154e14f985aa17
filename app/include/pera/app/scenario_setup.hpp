// Turning a validated Scenario into the objects of a run: robot models, the desired
// trajectory, the plant and the controller. The only place that wires plant and controller.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "pera/app/scenario.hpp"
#include "pera/control/controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/model/tool_kinematics.hpp"
#include "pera/planning/trajectory.hpp"
#include "pera/plant/plant.hpp"

namespace pera::app {

std::shared_ptr<const model::RobotModel> make_robot_model(const ModelSpec& spec);

/// The joints of the paper's model are the PERA's, named as in assets/pera/pera.urdf.
inline constexpr std::array<const char*, 3> kPeraJointNames = {"shoulder_pitch", "shoulder_yaw",
                                                               "elbow_pitch"};

/// The position of the tool frame of a model's robot: a URDF link (empty: the deepest link on
/// the last moving body), or the paper's tip (tool_frame must then be empty).
std::shared_ptr<const model::ToolKinematics> make_tool_kinematics(const ModelSpec& spec,
                                                                  const std::string& tool_frame);

/// The forearm length L2 that defines the circle (docs/pera_models.md) [m]: the paper's L2, or for
/// a URDF the distance from the last joint to the farthest frame riding on the last body (the
/// PERA's tool0); 0 if the URDF has no such frame.
double forearm_length(const ModelSpec& spec);

/// The trajectory to track, without the approach phase (the circle or the held configuration).
std::shared_ptr<const planning::Trajectory> make_target_trajectory(
    const TrajectorySpec& spec, const ModelSpec& controller_model);

/// The desired trajectory of the run: the target, preceded by the approach from q0 if asked.
std::shared_ptr<const planning::Trajectory> make_trajectory(const Scenario& scenario);

/// The saturated law's designed gains (analysis::starting_gains) for the scenario's controller
/// model, trajectory (approach included), limits, period, duration and controller.bandwidth.
/// Throws what analysis::starting_gains throws.
analysis::StartingGains design_starting_gains(const Scenario& scenario);

std::unique_ptr<plant::Plant> make_plant(const Scenario& scenario);

std::unique_ptr<control::Controller> make_controller(
    const Scenario& scenario, std::shared_ptr<const planning::Trajectory> trajectory);

}  // namespace pera::app
