// A validated scenario: everything a run needs, with every value checked. Loading it from YAML
// (scenario_loader.hpp) is the only way user input reaches the runner.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pera/analysis/starting_gains.hpp"
#include "pera/control/baseline_controllers.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/types.hpp"
#include "pera/planning/task_axes.hpp"
#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/joint_friction.hpp"
#include "pera/plant/sensed_plant.hpp"
#include "pera/scenario/kinds.hpp"
#include "pera/scenario/picture_settings.hpp"
#include "pera/sim/trajectory_columns.hpp"
#include "pera/urdf/mass_changes.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::scenario {

/// Which robot model, with its parameters.
struct ModelSpec {
  ModelKind kind = ModelKind::kPaper;
  model::PaperModelParameters paper;  ///< kPaper; g is also the URDF model's gravity
  std::string urdf;                   ///< kUrdf: the file, resolved
  std::shared_ptr<const urdf::RobotDescription> description;  ///< kUrdf: the file, loaded
};

/// The physics engines' settings (plant types bullet and mujoco: is_physics_engine).
struct BulletSpec {
  double physics_step = 1e-3;  ///< [s]; a whole number of them per control period
  plant::BulletIntegrator integrator = plant::BulletIntegrator::kRk4;
  bool collision_shapes = false;
};

struct PlantSpec {
  PlantKind kind = PlantKind::kModel;
  ModelSpec model;
  double substep = 1e-3;  ///< largest RK4 step [s]; a control period takes ceil(period / substep)
  BulletSpec bullet;
  plant::JointFriction friction;  ///< the physics engines only; off by default
  plant::SensorOptions sensors;   ///< encoder effects on the measured angles; off by default
  /// URDF plants: enforce the URDF's joint position limits (a stiff, damped stop)
  bool joint_limits = true;
  /// URDF plants: link masses scaled and a payload; the controller's model keeps the file's.
  /// Applied to model.description by the loader.
  urdf::MassChanges masses;
};

struct TrajectorySpec {
  TrajectoryKind kind = TrajectoryKind::kCircle;
  double radius = 0.2;   ///< circle, cartesian_circle: radius [m]
  double period = 10.0;  ///< circle, cartesian_circle: period [s]
  Vector hold_q;         ///< "hold": the configuration to hold [rad]
  /// "waypoints" and "csv" (the file's rows): times from 0, strictly increasing [s], one joint
  /// position per time [rad], and for "waypoints" optionally one velocity per time [rad/s].
  std::vector<double> times;
  std::vector<Vector> waypoints;
  std::optional<std::vector<Vector>> velocities;
  std::string file;  ///< "csv": the file, resolved
  /// "cartesian_waypoints": the tool frame's positions at `times` [m], the robot's base frame.
  std::vector<Eigen::Vector3d> points;
  /// "cartesian_circle": the tool frame's position on a circle (docs/trajectories.md).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   ///< [m], the robot's base frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< of the circle's plane (any length)
  double start_angle = 0.0;  ///< where it starts, from the reference direction [rad]
  /// cartesian_circle and cartesian_waypoints: a URDF link; empty: the chain's last link (the
  /// paper: its tip). The IK's start and posture; the loader sets it to initial_state.q when
  /// it is not given.
  std::string tool_frame;
  Vector posture;
  /// cartesian_circle and cartesian_waypoints: the coordinates of the tool frame's position
  /// the path constrains (a planar arm: its plane's two); the others follow from the arm.
  planning::TaskAxes task_axes;
  double approach_duration =
      0.0;  ///< > 0: blend from the initial q at rest onto the trajectory [s]
};

struct ControllerSpec {
  LawKind law = LawKind::kSaturated;
  ModelSpec model;
  control::PassivityGains gains;  ///< the paper's laws
  Vector x_c0;
  control::PdGains baseline;  ///< the baselines: K_p, K_d, velocity_cutoff
  /// `gains: auto` (saturated law): the gains the file does not give come from
  /// analysis::starting_gains at `bandwidth` (0: its default); the design is kept here.
  bool auto_gains = false;
  double bandwidth = 0.0;  ///< [rad/s]
  std::optional<analysis::StartingGains> starting_gains;

  bool is_baseline() const { return scenario::is_baseline(law); }
};

// The picture settings are the renderer's (plain data, header-only).

/// What a run writes (output.*): its folder, how often it records, its pictures. The pictures'
/// settings are the renderer's own type (picture_settings.hpp).
struct OutputSpec {
  std::string dir;         ///< run folder; default runs/<name>
  int decimation = 1;      ///< record every N-th control tick; default: the ticks in 1 ms
  SnapshotSpec snapshots;  ///< pictures of the run (output.snapshots)
  bool figures = true;     ///< the paper's plots into <run folder>/figures (output.figures)
  /// Evaluate the law's Lyapunov function H_J at every tick (output.lyapunov): the H_J column
  /// and the summary's lyapunov section. Off, neither costs anything: no H_J column (columns
  /// leaves it out), the section null.
  bool lyapunov = true;
  bool video = false;  ///< an MP4 of the 3d view at 30 fps, video_3d.mp4 (output.video)
  /// The column groups recorded (output.columns; t_s always). The loader keeps it and
  /// `lyapunov` consistent: H_J is in it exactly when lyapunov is true.
  sim::ColumnGroups columns = sim::ColumnGroups::all();
  TrajectoryFormat format = TrajectoryFormat::kCsv;  ///< output.format
};

/// The work budget (budget.*): a scenario beyond it is refused before it runs, naming the key
/// that makes it so. The defaults keep a mistyped value from running for hours or filling the
/// disk; a user who means it raises a limit here, on purpose. The hard ceilings
/// (scenario_loader.hpp) keep every count representable.
struct BudgetSpec {
  double max_ticks = 1e8;                 ///< control ticks in a run (~28 h simulated at 1 kHz)
  double max_plant_steps_per_tick = 1e4;  ///< physics (Bullet) or RK4 (model) steps per period
  double max_output_bytes = 1e10;         ///< trajectory.csv, at most this large (10 GB)
  double max_pictures = 1000;             ///< snapshots a run draws (about 1 s each)
  /// cartesian_waypoints: inverse-kinematics samples of the path (one per 2.5 ms; 1.1e-5 s of
  /// CPU and 0.4 kB each: 4e5, the most, is 1000 s of path, 4.4 s and 165 MB to build)
  double max_path_samples = 4e5;
  /// The torque certificate's boxes, all its branch and bounds together
  /// (analysis::TorqueCertificateSettings::box_budget): a count, so the same on any machine.
  double certificate_boxes = 3e6;
};

/// Where the keys of a scenario were written (file:line:col, or the --set that brought them), so
/// that a check made after loading (compile(), setup.hpp) blames a key as the loader would.
struct SpecLocations {
  std::string source;                          ///< the scenario's file (or source name)
  std::map<std::string, std::string> written;  ///< key path -> where it was written
  /// Throws ScenarioError at `path`'s location, or, for a default, the nearest section's.
  [[noreturn]] void fail_at(const std::string& path, const std::string& message) const;
};

/// A scenario: the simulation (duration through metrics) and its outputs. The loader gives it
/// validated, with nothing built (the spec); compile() (setup.hpp) resolves what needs building:
/// q0 for an offset start and `gains: auto`.
struct Scenario {
  std::string name;           ///< from `name:` or the file name
  std::string source;         ///< the file it was loaded from
  std::string resolved_yaml;  ///< the scenario as run (file plus overrides), for the run folder

  double duration = 0.0;         ///< [s]
  double control_period = 1e-3;  ///< [s]
  PlantSpec plant;
  Vector q0;  ///< initial joint angles [rad]; for an offset start, set by compile()
  /// initial_state.q_offset_from_desired: q0 is this plus the target's first sample [rad]
  std::optional<Vector> q_offset;
  Vector q_dot0;  ///< initial joint velocities [rad/s]
  TrajectorySpec trajectory;
  ControllerSpec controller;
  Vector torque_limits;  ///< [N m], per joint; default: the URDF efforts or the PERA motors
  /// metrics.certificate: what a run computes of the torque certificate
  CertificateMode certificate = CertificateMode::kRadius;
  double settle_time = 0.0;  ///< metrics "after settle" start here [s]
  /// metrics.coupled_loop: the summary's coupled-loop figure (seconds of CPU for a long run)
  bool coupled_loop = false;
  /// The tracking bound a run passes below [rad]: the paper's 0.05 rad by default; the
  /// figures' band and a sweep's pass rule (the summary's numbers do not depend on it).
  double error_threshold = 0.05;
  OutputSpec output;  ///< what the run writes, and where
  BudgetSpec budget;  ///< the limits the run is checked against

  /// Where each key was written; null for a scenario built in code.
  std::shared_ptr<const SpecLocations> locations;

  /// The joints (q_dot0 has one entry per joint from the loader on; q0 only once compiled).
  int dof() const { return static_cast<int>(q0.size() > 0 ? q0.size() : q_dot0.size()); }
  /// Number of control periods in the run; ticks happen at k * control_period, k = 0..periods.
  long periods() const;
};

}  // namespace pera::scenario
