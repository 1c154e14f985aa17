#include "pera/scenario/scenario_setup.hpp"

#include "pera/scenario/setup.hpp"
#include "pera/sim/true_velocity_controller.hpp"

#include <optional>

#include "pera/common/number_text.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/planning/approach_trajectory.hpp"
#include "pera/planning/cartesian_circle_trajectory.hpp"
#include "pera/planning/cartesian_waypoint_trajectory.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/planning/constant_trajectory.hpp"
#include "pera/planning/waypoint_trajectory.hpp"
#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/joint_stops.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/plant/mujoco_plant.hpp"
#include "pera/plant/sensed_plant.hpp"
#include "pera/urdf/urdf_robot_model.hpp"
#include "pera/urdf/urdf_tool_kinematics.hpp"

namespace pera::scenario {

std::shared_ptr<const model::RobotModel> make_robot_model(const ModelSpec& spec) {
  ++build_counts().robot_models;
  if (spec.kind == ModelKind::kUrdf)
    return urdf::make_urdf_robot_model(*spec.description, spec.paper.g);
  return std::make_shared<model::PaperModel>(spec.paper);
}

std::vector<std::string> joint_names(const Scenario& scenario) {
  for (const ModelSpec* m : {&scenario.plant.model, &scenario.controller.model}) {
    if (m->kind != ModelKind::kUrdf || !m->description) continue;
    std::vector<std::string> names;
    for (const int j : m->description->moving_joints()) {
      names.push_back(m->description->joints()[static_cast<std::size_t>(j)].name);
    }
    return names;
  }
  return {kPeraJointNames.begin(), kPeraJointNames.end()};
}

std::shared_ptr<const model::ToolKinematics> make_tool_kinematics(const ModelSpec& spec,
                                                                  const std::string& tool_frame) {
  if (spec.kind == ModelKind::kUrdf)
    return urdf::make_urdf_tool_kinematics(*spec.description, tool_frame);
  return std::make_shared<model::PaperToolKinematics>(spec.paper.L1, spec.paper.L2);
}

double forearm_length(const ModelSpec& spec) {
  if (spec.kind != ModelKind::kUrdf) return spec.paper.L2;
  const urdf::RobotDescription& d = *spec.description;
  const urdf::ChainBody last = d.chain_bodies().back();
  const auto poses = d.link_poses(Vector::Zero(d.dof()));
  const Eigen::Isometry3d& joint = poses[static_cast<std::size_t>(last.links.front())];
  double length = 0.0;
  for (int l : last.links) {
    length = std::max(
        length, (poses[static_cast<std::size_t>(l)].translation() - joint.translation()).norm());
  }
  return length;
}

std::optional<JointLimitViolation> joint_limit_violation(const ModelSpec& robot, const Vector& q) {
  if (robot.kind != ModelKind::kUrdf) return std::nullopt;
  const urdf::RobotDescription& d = *robot.description;
  const Vector lower = d.lower_limits();
  const Vector upper = d.upper_limits();
  for (int i = 0; i < q.size(); ++i) {
    if (q(i) >= lower(i) && q(i) <= upper(i)) continue;
    std::string text = "joint '";
    text +=
        d.joints()[static_cast<std::size_t>(d.moving_joints()[static_cast<std::size_t>(i)])].name;
    text += "' at " + common::format_number(q(i));
    text += " rad, outside its URDF limits [" + common::format_number(lower(i));
    text += ", " + common::format_number(upper(i)) + "]";
    return JointLimitViolation{i, std::move(text)};
  }
  return std::nullopt;
}

std::shared_ptr<const planning::Trajectory> make_target_trajectory(
    const TrajectorySpec& spec, const ModelSpec& controller_model) {
  ++build_counts().target_trajectories;
  if (spec.kind == TrajectoryKind::kCartesianWaypoints ||
      spec.kind == TrajectoryKind::kCartesianCircle) {
    ++build_counts().inverse_kinematics;
  }
  if (spec.kind == TrajectoryKind::kHold)
    return std::make_shared<planning::ConstantTrajectory>(spec.hold_q);
  if (spec.kind == TrajectoryKind::kWaypoints || spec.kind == TrajectoryKind::kCsv) {
    return planning::make_waypoint_trajectory(spec.times, spec.waypoints, spec.velocities);
  }
  if (spec.kind == TrajectoryKind::kCartesianWaypoints) {
    return planning::make_cartesian_waypoint_trajectory(
        spec.times, spec.points, *make_tool_kinematics(controller_model, spec.tool_frame),
        spec.posture, planning::kCartesianPathStep, spec.task_axes);
  }
  if (spec.kind == TrajectoryKind::kCartesianCircle) {
    planning::CartesianCircle c;
    c.center = spec.center;
    c.normal = spec.normal;
    c.radius = spec.radius;
    c.period = spec.period;
    c.start_angle = spec.start_angle;
    return planning::make_cartesian_circle_trajectory(
        c, *make_tool_kinematics(controller_model, spec.tool_frame), spec.posture,
        planning::kCircleSamplesPerPeriod, spec.task_axes);
  }
  return std::make_shared<planning::CircleTrajectory>(spec.radius, spec.period,
                                                      forearm_length(controller_model));
}

analysis::StartingGains design_starting_gains(const Scenario& s,
                                              const model::RobotModel& controller_model,
                                              const planning::Trajectory& trajectory) {
  ++build_counts().gain_designs;
  analysis::StartingGainsRequest r;
  r.torque_limits = s.torque_limits;
  r.period = s.control_period;
  r.duration = s.duration;
  r.bandwidth = s.controller.bandwidth;
  return analysis::starting_gains(controller_model, trajectory, r);
}

std::unique_ptr<plant::Plant> make_plant(const Scenario& scenario,
                                         std::shared_ptr<const model::RobotModel> plant_model) {
  const PlantSpec& spec = scenario.plant;
  std::unique_ptr<plant::Plant> p;
  if (spec.kind == PlantKind::kBullet) {
    plant::BulletPlantOptions o;
    o.physics_step = spec.bullet.physics_step;
    o.integrator = spec.bullet.integrator;
    o.collision_shapes = spec.bullet.collision_shapes;
    o.gravity = Eigen::Vector3d(0.0, 0.0, -spec.model.paper.g);
    // The actuators clamp to the scenario's limits, which the loader keeps within the URDF's.
    o.effort_limits = scenario.torque_limits;
    o.friction = spec.friction;
    o.joint_limits = spec.joint_limits;
    p = std::make_unique<plant::BulletPlant>(*spec.model.description, o);
  } else if (spec.kind == PlantKind::kMuJoCo) {
    // The same settings with the same meaning as Bullet's (docs/engines.md).
    plant::MuJoCoPlantOptions o;
    o.physics_step = spec.bullet.physics_step;
    o.integrator = spec.bullet.integrator == plant::BulletIntegrator::kRk4
                       ? plant::MuJoCoIntegrator::kRk4
                       : plant::MuJoCoIntegrator::kSemiImplicitEuler;
    o.collision_shapes = spec.bullet.collision_shapes;
    o.gravity = Eigen::Vector3d(0.0, 0.0, -spec.model.paper.g);
    o.effort_limits = scenario.torque_limits;
    o.friction = spec.friction;
    o.joint_limits = spec.joint_limits;
    p = std::make_unique<plant::MuJoCoPlant>(*spec.model.description, o);
  } else {
    auto dynamics = std::make_shared<model::EquationsOfMotion>(std::move(plant_model));
    // A URDF robot's stops, designed for the largest RK4 step (stable at any smaller one).
    std::optional<plant::JointStops> stops;
    if (spec.model.kind == ModelKind::kUrdf && spec.joint_limits) {
      stops = plant::JointStops::from_description(*spec.model.description, spec.substep);
    }
    p = std::make_unique<plant::ModelPlant>(std::move(dynamics), spec.substep, std::move(stops));
  }
  if (spec.sensors.active()) p = std::make_unique<plant::SensedPlant>(std::move(p), spec.sensors);
  return p;
}

std::unique_ptr<control::Controller> make_controller(
    const Scenario& scenario, std::shared_ptr<const model::RobotModel> controller_model,
    std::shared_ptr<const planning::Trajectory> trajectory) {
  // The loop's period is the nominal one: a tick that comes late is reported in its status.
  const ControllerSpec& c = scenario.controller;
  if (c.law == LawKind::kPdGravity || c.law == LawKind::kComputedTorque) {
    std::unique_ptr<control::StateFeedbackController> law;
    if (c.law == LawKind::kPdGravity) {
      law = std::make_unique<control::PdGravityController>(
          std::move(controller_model), std::move(trajectory), c.baseline, scenario.torque_limits);
    } else {
      law = std::make_unique<control::ComputedTorqueController>(
          std::move(controller_model), std::move(trajectory), c.baseline, scenario.torque_limits);
    }
    return std::make_unique<sim::TrueVelocityController>(std::move(law));
  }
  if (c.law == LawKind::kPdGravityFiltered) {
    return std::make_unique<control::FilteredPdGravityController>(
        std::move(controller_model), std::move(trajectory), c.baseline, scenario.torque_limits);
  }
  control::PassivityOptions options;
  options.nominal_period = scenario.control_period;
  return std::make_unique<control::PassivityController>(
      std::move(controller_model), std::move(trajectory), scenario.controller.gains,
      scenario.torque_limits, scenario.controller.x_c0, options);
}

}  // namespace pera::scenario
