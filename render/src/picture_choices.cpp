#include "pera/render/picture_choices.hpp"

#include "pera/common/resource_paths.hpp"

namespace pera::render {

std::string default_robot_urdf() { return common::assets_dir() + "/pera/pera.urdf"; }

std::shared_ptr<const urdf::RobotDescription> robot_to_draw(const scenario::Scenario& scenario) {
  if (scenario.plant.model.description) return scenario.plant.model.description;
  return std::make_shared<const urdf::RobotDescription>(
      urdf::RobotDescription::load(default_robot_urdf()));
}

PictureStyle picture_style_for(const scenario::Scenario& scenario) {
  PictureStyle style;
  if (scenario.trajectory.kind == scenario::TrajectoryKind::kCircle)
    style.dash_period_s = scenario.trajectory.period / 40.0;
  style.plane_fit_from_s = scenario.trajectory.approach_duration;
  return style;
}

RunToDraw run_to_draw(const scenario::Scenario& scenario, const std::string& run_dir) {
  return {run_dir, scenario.name, scenario.output.snapshots, picture_style_for(scenario)};
}

}  // namespace pera::render
