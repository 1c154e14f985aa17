#include "pera/app/scenario_setup.hpp"

#include "pera/app/robot_model_dynamics.hpp"
#include "pera/controller/approach_trajectory.hpp"
#include "pera/controller/circle_trajectory.hpp"
#include "pera/controller/constant_trajectory.hpp"
#include "pera/controller/paper_model.hpp"
#include "pera/controller/passivity_controller.hpp"
#include "pera/plant/model_plant.hpp"

namespace pera::app {

std::shared_ptr<const control::RobotModel> make_robot_model(const ModelSpec& spec) {
  // Only the paper's model exists so far; the loader rejects other names.
  return std::make_shared<control::PaperModel>(spec.paper);
}

std::shared_ptr<const control::Trajectory> make_target_trajectory(
    const TrajectorySpec& spec, const ModelSpec& controller_model) {
  if (spec.type == "hold") return std::make_shared<control::ConstantTrajectory>(spec.hold_q);
  return std::make_shared<control::CircleTrajectory>(spec.radius, spec.period,
                                                     controller_model.paper.L2);
}

std::shared_ptr<const control::Trajectory> make_trajectory(const Scenario& scenario) {
  auto target = make_target_trajectory(scenario.trajectory, scenario.controller.model);
  if (scenario.trajectory.approach_duration > 0.0) {
    return std::make_shared<control::ApproachTrajectory>(scenario.q0, std::move(target),
                                                         scenario.trajectory.approach_duration);
  }
  return target;
}

std::unique_ptr<plant::Plant> make_plant(const Scenario& scenario) {
  auto dynamics = std::make_shared<RobotModelDynamics>(make_robot_model(scenario.plant.model));
  return std::make_unique<plant::ModelPlant>(std::move(dynamics), scenario.plant.substep);
}

std::unique_ptr<control::Controller> make_controller(
    const Scenario& scenario, std::shared_ptr<const control::Trajectory> trajectory) {
  return std::make_unique<control::PassivityController>(
      make_robot_model(scenario.controller.model), std::move(trajectory), scenario.controller.gains,
      scenario.torque_limits, scenario.controller.x_c0);
}

}  // namespace pera::app
