// Turning a validated Scenario into the objects of a run: robot models, the desired
// trajectory, the plant and the controller. The only place that wires plant and controller.
#pragma once

#include <memory>

#include "pera/app/scenario.hpp"
#include "pera/controller/controller.hpp"
#include "pera/controller/trajectory.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/plant/plant.hpp"

namespace pera::app {

std::shared_ptr<const model::RobotModel> make_robot_model(const ModelSpec& spec);

/// The forearm length L2 that defines the circle (docs/pera_models.md) [m]: the paper's L2, or for
/// a URDF the distance from the last joint to the farthest frame riding on the last body (the
/// PERA's tool0); 0 if the URDF has no such frame.
double forearm_length(const ModelSpec& spec);

/// The trajectory to track, without the approach phase (the circle or the held configuration).
std::shared_ptr<const control::Trajectory> make_target_trajectory(
    const TrajectorySpec& spec, const ModelSpec& controller_model);

/// The desired trajectory of the run: the target, preceded by the approach from q0 if asked.
std::shared_ptr<const control::Trajectory> make_trajectory(const Scenario& scenario);

std::unique_ptr<plant::Plant> make_plant(const Scenario& scenario);

std::unique_ptr<control::Controller> make_controller(
    const Scenario& scenario, std::shared_ptr<const control::Trajectory> trajectory);

}  // namespace pera::app
