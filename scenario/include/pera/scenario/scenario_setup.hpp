// The builders compile() (setup.hpp) calls: robot models, the target trajectory, the gain
// design, and the per-run plant and controller made from a Setup's parts. Each builds what it
// is asked for every time it is called: a command reads a Setup instead of calling these.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pera/analysis/starting_gains.hpp"
#include "pera/control/controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/model/tool_kinematics.hpp"
#include "pera/planning/trajectory.hpp"
#include "pera/plant/plant.hpp"
#include "pera/scenario/scenario.hpp"

namespace pera::scenario {

std::shared_ptr<const model::RobotModel> make_robot_model(const ModelSpec& spec);

/// The joints of the paper's model are the PERA's, named as in assets/pera/pera.urdf.
inline constexpr std::array<const char*, 3> kPeraJointNames = {"shoulder_pitch", "shoulder_yaw",
                                                               "elbow_pitch"};

/// The names of the robot's joints in q order, as summary.yaml's joint_names gives them: the
/// plant's URDF's moving joints (the arm that moves), else the controller's URDF's, else the
/// PERA's (kPeraJointNames: the paper's model is the PERA).
std::vector<std::string> joint_names(const Scenario& scenario);

/// The position of the tool frame of a model's robot: a URDF link (empty: the deepest link on
/// the last moving body), or the paper's tip (tool_frame must then be empty).
std::shared_ptr<const model::ToolKinematics> make_tool_kinematics(const ModelSpec& spec,
                                                                  const std::string& tool_frame);

/// The forearm length L2 that defines the circle (docs/pera_models.md) [m]: the paper's L2, or for
/// a URDF the distance from the last joint to the farthest frame riding on the last body (the
/// PERA's tool0); 0 if the URDF has no such frame.
double forearm_length(const ModelSpec& spec);

/// The first joint of `q` outside the plant's URDF position limits (the physical arm's range),
/// with the words of its error: "joint 'elbow' at 2.5 rad, outside its URDF limits [-2, 2]".
/// Nothing for the paper's model (no limits) or when every joint is within.
struct JointLimitViolation {
  int joint = 0;
  std::string text;
};
std::optional<JointLimitViolation> joint_limit_violation(const ModelSpec& robot, const Vector& q);

/// The trajectory to track, without the approach phase (the circle, the path, the held
/// configuration). Counted in build_counts() (setup.hpp).
std::shared_ptr<const planning::Trajectory> make_target_trajectory(
    const TrajectorySpec& spec, const ModelSpec& controller_model);

/// The saturated law's designed gains (analysis::starting_gains) for the scenario's limits,
/// period, duration and controller.bandwidth, on the controller's model along the desired
/// trajectory (approach included). Throws what analysis::starting_gains throws.
analysis::StartingGains design_starting_gains(const Scenario& scenario,
                                              const model::RobotModel& controller_model,
                                              const planning::Trajectory& trajectory);

/// The plant of a run; `plant_model` is the model plant's robot (unused for Bullet).
std::unique_ptr<plant::Plant> make_plant(const Scenario& scenario,
                                         std::shared_ptr<const model::RobotModel> plant_model);

/// The controller of a run, on the controller's model and the desired trajectory.
std::unique_ptr<control::Controller> make_controller(
    const Scenario& scenario, std::shared_ptr<const model::RobotModel> controller_model,
    std::shared_ptr<const planning::Trajectory> trajectory);

}  // namespace pera::scenario
