#include "pera/scenario/scenario_schema.hpp"

#include "pera/common/number_text.hpp"
#include "pera/scenario/kinds.hpp"
#include "pera/scenario/scenario.hpp"

namespace pera::scenario {

namespace {

ValueRange positive() { return {ValueRange::Kind::kPositive, 0.0, 0.0}; }
ValueRange non_negative() { return {ValueRange::Kind::kNonNegative, 0.0, 0.0}; }
ValueRange closed(double low, double high) { return {ValueRange::Kind::kClosed, low, high}; }

// The path without list indices: "controller.alpha[2]" -> "controller.alpha".
std::string without_indices(std::string_view path) {
  std::string out;
  int depth = 0;
  for (const char c : path) {
    if (c == '[') ++depth;
    if (depth == 0) out += c;
    if (c == ']') --depth;
  }
  return out;
}

std::string number(double x) { return common::format_number(x); }
std::string boolean(bool b) { return b ? "true" : "false"; }

// The table, a function a section (each key's default from the spec `s`). Help and default
// notes are the README's words (a test holds them equal). Left as written, one key a line or
// two, as a table reads.
// clang-format off
// The run: its name, duration and control period.
std::vector<ScenarioKey> run_keys([[maybe_unused]] const Scenario& s) {
  return {
      {"name", ValueType::kText, "", "the file name", {}, "", "", "names the run and its folder (letters, digits, `_-.`)"},
      {"duration", ValueType::kNumber, "", "required", positive(), "s", "", "simulated time [s], a whole number of control periods"},
      {"control_period", ValueType::kNumber, number(s.control_period), "", positive(), "s", "", "controller period [s]"},
  };
}

// The plant: its kind, its model, its integration.
std::vector<ScenarioKey> plant_keys([[maybe_unused]] const Scenario& s) {
  const PlantSpec& p = s.plant;
  return {
      {"plant", ValueType::kSection, "", "required", {}, "", "", "the simulated arm"},
      {"plant.type", ValueType::kWord, "", "required", {}, "", kind_words<PlantKind>(), "`model`: integrate a robot model's equations of motion with RK4; `bullet`: the Bullet multibody of a URDF robot; `mujoco`: MuJoCo's model of the same URDF (docs/engines.md)"},
      {"plant.model", ValueType::kWord, "", "required for `model`", {}, "", kind_words<ModelKind>(), "`paper` (the paper's analytic PERA model) or `urdf` (the rigid-body model of a URDF); a `bullet` or `mujoco` plant is always `urdf`"},
      {"plant.urdf", ValueType::kPath, kDefaultUrdf, "", {}, "", "", "the plant's URDF, relative to the scenario's folder or a parent of it, or the working directory"},
      {"plant.parameters", ValueType::kParameters, "", "Table 1", {}, "", "", "paper model parameters to change: `g L1 L2 m1 m2 I1 I2 I3`"},
      {"plant.substep", ValueType::kNumber, number(p.substep), "", positive(), "s", "", "`model` plant: largest RK4 step [s]; a period takes ceil(period / substep) steps"},
      {"plant.physics_step", ValueType::kNumber, number(p.bullet.physics_step), "", positive(), "s", "", "`bullet` and `mujoco` plants: the engine's step [s]; must divide the control period"},
      {"plant.integrator", ValueType::kWord, p.bullet.integrator == plant::BulletIntegrator::kRk4 ? "rk4" : "euler", "", {}, "", "rk4, euler", "`bullet` and `mujoco` plants: `rk4` or `euler` (semi-implicit, Bullet's default)"},
      {"plant.collision_shapes", ValueType::kBool, boolean(p.bullet.collision_shapes), "", {}, "", "", "`bullet`: convex-hull colliders from the collision meshes (no self-collision); `mujoco`: the collision geoms MuJoCo compiles from them (contacts off)"},
      {"plant.joint_limits", ValueType::kBool, boolean(p.joint_limits), "", {}, "", "", "URDF plants: enforce the URDF's joint position limits with a stiff, damped stop"},
  };
}

// What the plant adds to its model: friction, sensors, masses.
std::vector<ScenarioKey> plant_effect_keys([[maybe_unused]] const Scenario& s) {
  const PlantSpec& p = s.plant;
  return {
      {"plant.friction", ValueType::kSection, "", "off", {}, "", "", "`bullet` and `mujoco` plants: joint friction -(b q_dot + F_c tanh(q_dot / v_s))"},
      {"plant.friction.viscous", ValueType::kJointVector, "", "off", non_negative(), "N m s/rad", "", "b per joint [N m s/rad]"},
      {"plant.friction.coulomb", ValueType::kJointVector, "", "off", non_negative(), "N m", "", "F_c per joint [N m]"},
      {"plant.friction.coulomb_velocity", ValueType::kNumber, number(p.friction.coulomb_velocity), "", positive(), "rad/s", "", "v_s [rad/s]"},
      {"plant.sensors", ValueType::kSection, "", "off", {}, "", "", "encoder effects on the measured angles, any plant"},
      {"plant.sensors.counts_per_revolution", ValueType::kWholeNumber, "", "off", closed(1, 1099511627776.0), "", "", "encoder quantization (floor to whole counts)"},
      {"plant.sensors.noise_std", ValueType::kJointVector, "", "off", non_negative(), "rad", "", "Gaussian noise on the measured angles [rad]"},
      {"plant.sensors.seed", ValueType::kWholeNumber, std::to_string(p.sensors.seed), "", non_negative(), "", "", "the noise's seed"},
      {"plant.sensors.delay_ticks", ValueType::kWholeNumber, std::to_string(p.sensors.delay_ticks), "", closed(0, 1000), "", "", "measured angles this many control ticks old"},
      {"plant.mass_scale", ValueType::kJointVector, "", "ones", positive(), "", "", "URDF plants: each joint's moving body (its links' masses and inertia tensors) times this factor; the controller's model keeps the URDF's"},
      {"plant.payload", ValueType::kSection, "", "none", {}, "", "", "URDF plants: a point mass held at a link (what the gripper carries); the controller's model does not know it"},
      {"plant.payload.mass", ValueType::kNumber, "", "required", positive(), "kg", "", "its mass [kg]"},
      {"plant.payload.link", ValueType::kText, "", "the tip body's last link (`tool0` on the PERA)", {}, "", "", "the link that holds it"},
      {"plant.payload.position", ValueType::kPoint, "[0, 0, 0]", "", {}, "m", "", "where, in that link's frame [m]"},
  };
}

// Where the arm starts and the motion it tracks.
std::vector<ScenarioKey> motion_keys([[maybe_unused]] const Scenario& s) {
  return {
      {"initial_state", ValueType::kSection, "", "required", {}, "", "", "where the arm starts"},
      {"initial_state.q", ValueType::kJointVector, "", "one of these two", {}, "rad", "", "initial joint angles [rad] (within the URDF joint limits)"},
      {"initial_state.q_offset_from_desired", ValueType::kJointVector, "", "", {}, "rad", "", "start at q_d(0) + offset [rad]"},
      {"initial_state.q_dot", ValueType::kJointVector, "", "zeros", {}, "rad/s", "", "initial joint velocities [rad/s]"},
      {"trajectory", ValueType::kSection, "", "required", {}, "", "", "the desired joint trajectory q_d(t)"},
      {"trajectory.type", ValueType::kWord, "", "required", {}, "", kind_words<TrajectoryKind>(), "`circle` (the PERA's joint-space circle; an error on another robot), `hold` (a fixed `q`), `waypoints`, `csv` (joint waypoints, C2 splines), `cartesian_circle` or `cartesian_waypoints` (the tool frame on a circle or through points, any arm, by inverse kinematics): [docs/trajectories.md](docs/trajectories.md)"},
      {"trajectory.radius", ValueType::kNumber, "", "required", positive(), "m", "", "`circle`, `cartesian_circle`: radius [m] (`circle`: < L2)"},
      {"trajectory.period", ValueType::kNumber, "", "required", positive(), "s", "", "`circle`, `cartesian_circle`: period [s]"},
      {"trajectory.q", ValueType::kJointVectorOrList, "", "", {}, "rad", "", "`hold`: the configuration [rad]; `waypoints`: one list of joint angles per time"},
      {"trajectory.times", ValueType::kTimes, "", "required", {}, "s", "", "`waypoints`, `cartesian_waypoints`: the times [s], from 0, strictly increasing; it holds still after the last"},
      {"trajectory.velocities", ValueType::kJointVectors, "", "a C2 spline at rest at both ends", {}, "rad/s", "", "`waypoints`: one list of joint velocities per time [rad/s] (the last zero)"},
      {"trajectory.file", ValueType::kPath, "", "required", {}, "", "", "`csv`: columns `t` (or `t_s`) and one per joint named by joint, a row per waypoint; relative like `plant.urdf`"},
      {"trajectory.center", ValueType::kPoint, "", "required", {}, "m", "", "`cartesian_circle`: centre [x, y, z] in the base frame [m]"},
      {"trajectory.normal", ValueType::kPoint, "", "required", {}, "", "", "`cartesian_circle`: normal of the circle's plane (it turns counter-clockwise about it)"},
      {"trajectory.start_angle", ValueType::kNumber, number(s.trajectory.start_angle), "", {}, "rad", "", "`cartesian_circle`: where it starts [rad], from the world -z projected onto the plane (+x if the plane is horizontal)"},
      {"trajectory.points", ValueType::kPoints, "", "required", {}, "m", "", "`cartesian_waypoints`: the tool frame's position [x, y, z] per time [m], a C2 path at rest at both ends"},
      {"trajectory.tool_frame", ValueType::kText, "", "the deepest link on the last moving body", {}, "", "", "`cartesian_circle`, `cartesian_waypoints`: the controller URDF's link on the circle (the paper's model: its tip)"},
      {"trajectory.posture", ValueType::kJointVector, "", "`initial_state.q`", {}, "rad", "", "`cartesian_circle`, `cartesian_waypoints`: where inverse kinematics starts, and the posture it keeps in the null space of a redundant arm [rad]"},
      {"trajectory.task_axes", ValueType::kWords, s.trajectory.task_axes.text(), "", {}, "", "x, y, z", "`cartesian_circle`, `cartesian_waypoints`: the coordinates of the tool frame's position the path constrains, a subset of `x`, `y`, `z` (a planar arm: its plane's two, e.g. `[x, z]`); the others follow from the arm: [docs/trajectories.md](docs/trajectories.md)"},
      {"trajectory.approach_duration", ValueType::kNumber, number(s.trajectory.approach_duration), "", non_negative(), "s", "", "> 0: start at rest at `initial_state.q` and blend onto the trajectory over this time (quintic, C2) [s]"},
  };
}

// The control law.
std::vector<ScenarioKey> controller_keys([[maybe_unused]] const Scenario& s) {
  return {
      {"controller", ValueType::kSection, "", "required", {}, "", "", "the control law and its model"},
      {"controller.type", ValueType::kWord, "", "required", {}, "", kind_words<LawKind>(), "`saturated` (Proposition 3) or `unsaturated` (Proposition 1); the baselines `pd_gravity`, `pd_gravity_filtered`, `computed_torque` ([docs/baselines.md](docs/baselines.md))"},
      {"controller.model", ValueType::kWord, "", "required", {}, "", kind_words<ModelKind>(), "the controller's model, as for the plant (may differ: model mismatch)"},
      {"controller.urdf", ValueType::kPath, kDefaultUrdf, "", {}, "", "", "the controller's URDF, as `plant.urdf`"},
      {"controller.parameters", ValueType::kParameters, "", "Table 1", {}, "", "", "as `plant.parameters`"},
      {"controller.alpha", ValueType::kJointVector, "", "required, unless `gains: auto`", positive(), "N m", "", "saturated law: alpha .* tanh(beta .* z) [N m]"},
      {"controller.beta", ValueType::kJointVector, "", "required, unless `gains: auto`", positive(), "1/rad", "", "saturated law [1/rad]"},
      {"controller.K_I", ValueType::kJointVector, "", "required", positive(), "", "", "unsaturated law: K_I z (diagonal)"},
      {"controller.K_c", ValueType::kJointVector, "", "required, unless `gains: auto`", positive(), "", "", "diagonal of K_c"},
      {"controller.R_c", ValueType::kJointVector, "", "required, unless `gains: auto`", positive(), "", "", "diagonal of R_c"},
      {"controller.gains", ValueType::kWord, "", "none: the gains are given", {}, "", "auto", "`auto`: the saturated law's gains the file does not give come from the controller's model along the trajectory, the limits and the control period (a critically damped joint loop at `controller.bandwidth`; [docs/starting_gains.md](docs/starting_gains.md))"},
      {"controller.bandwidth", ValueType::kNumber, "", "0.05 / `control_period`", positive(), "rad/s", "", "with `gains: auto`: the joint loops' bandwidth omega_b [rad/s], halved per joint where the control period cannot carry it"},
      {"controller.x_c0", ValueType::kJointVector, "", "zeros", {}, "", "", "initial controller state"},
      {"controller.K_p", ValueType::kJointVector, "", "required", positive(), "N m/rad", "", "baselines: the PD's stiffness [N m/rad]; for `computed_torque` omega^2 [1/s^2]"},
      {"controller.K_d", ValueType::kJointVector, "", "required", non_negative(), "N m s/rad", "", "baselines: the PD's damping [N m s/rad]; for `computed_torque` 2 zeta omega [1/s]"},
      {"controller.velocity_cutoff", ValueType::kNumber, "", "required", positive(), "rad/s", "", "`pd_gravity_filtered`: cut-off of the low-pass on the backward difference of q [rad/s]"},
  };
}

// The limits, the metrics, what a run writes and its budget.
std::vector<ScenarioKey> output_keys([[maybe_unused]] const Scenario& s) {
  return {
      {"torque_limits", ValueType::kJointVector, "", "the URDF's efforts, or the PERA's [18.77, 3.32, 7.72]", positive(), "N m", "", "per-joint motor limits [N m]; the command is clamped to them; a URDF robot's may be lowered, never raised"},
      {"metrics", ValueType::kSection, "", "", {}, "", "", "what the summary measures"},
      {"metrics.certificate", ValueType::kWord, word_of(s.certificate), "", {}, "", kind_words<CertificateMode>(), "the saturated law's torque certificate ([docs/torque_certificate.md](docs/torque_certificate.md)), computed beside the loop: `radius` the summary's tube radius, `full` also the global bounds (the run folder's `certificate.yaml`, as `pera check --certificate`), `off` none (the summary's figures null)"},
      {"metrics.settle_time", ValueType::kNumber, number(s.settle_time), "", {}, "s", "", "\"after settle\" metrics start here [s]"},
      {"metrics.error_threshold", ValueType::kNumber, number(s.error_threshold), "", positive(), "rad", "", "the tracking bound a run passes below: the band of the error figures and a sweep's pass rule [rad]"},
      {"metrics.coupled_loop", ValueType::kBool, boolean(s.coupled_loop), "", {}, "", "", "the summary's `coupled_loop` section: the whole arm's closed-loop growth a tick along the run's orbit, sensor delay included (`pera check --coupled`; [docs/loop_analysis.md](docs/loop_analysis.md)); seconds of CPU after a long run, hence off by default"},
      {"output", ValueType::kSection, "", "", {}, "", "", "where and what a run writes"},
      {"output.dir", ValueType::kPath, "", "`runs/<name>`", {}, "", "", "run folder"},
      {"output.decimation", ValueType::kWholeNumber, "", "the ticks in 1 ms (at least 1)", closed(1, 1000000), "", "", "record every N-th tick"},
      {"output.snapshots", ValueType::kSnapshots, "", "a final `3d` and `side` picture", {}, "", "", "pictures of the run, or `false` for none ([docs/rendering.md](docs/rendering.md) has its keys)"},
      {"output.figures", ValueType::kBool, boolean(s.output.figures), "", {}, "", "", "the paper's figures through matplotlib"},
      {"output.lyapunov", ValueType::kBool, boolean(s.output.lyapunov), "", {}, "", "", "evaluate the law's Lyapunov function at every tick: the `H_J` column and the summary's `lyapunov` section; `false` skips it (M at the true q and one ln cosh a joint, every tick): no `H_J` column (as leaving it out of `output.columns`) and the section `null` ([docs/run_outputs.md](docs/run_outputs.md))"},
      {"output.video", ValueType::kBool, boolean(s.output.video), "", {}, "", "", "an MP4 (H.264) of the `3d` view at 30 fps, `video_3d.mp4`, the snapshots' size (even width and height)"},
      {"output.format", ValueType::kWord, word_of(s.output.format), "", {}, "", kind_words<TrajectoryFormat>(), "the recorded rows' file: `csv` (`trajectory.csv`) or `npy` (`trajectory.npy`, a NumPy structured array of float64 whose field names are the CSV's column names; [docs/run_outputs.md](docs/run_outputs.md))"},
      {"output.columns", ValueType::kWords, "", "all", {}, "", sim::column_group_words(sim::ColumnGroups::all()), "the column groups recorded besides `t_s`, in the table's order whatever the list's; leaving out `H_J` is `output.lyapunov: false`; the snapshots and video need `q`, `q_d`, `e`, the figures also `u` ([docs/run_outputs.md](docs/run_outputs.md))"},
      {"budget", ValueType::kSection, "", "", {}, "", "", "the work budget the run is checked against before it starts (raise a limit on purpose)"},
      {"budget.max_ticks", ValueType::kNumber, number(s.budget.max_ticks), "", positive(), "", "", "control ticks in a run (at most 1e12)"},
      {"budget.max_plant_steps_per_tick", ValueType::kNumber, number(s.budget.max_plant_steps_per_tick), "", positive(), "", "", "physics or RK4 steps per control period (at most 1e9)"},
      {"budget.max_output_bytes", ValueType::kNumber, number(s.budget.max_output_bytes), "", positive(), "", "", "the largest `trajectory.csv` the run may write, counting 25 bytes a value (at most 1e15)"},
      {"budget.max_pictures", ValueType::kNumber, number(s.budget.max_pictures), "", positive(), "", "", "snapshots a run draws, every view and time counted (at most 1e9)"},
      {"budget.max_path_samples", ValueType::kNumber, number(s.budget.max_path_samples), "", positive(), "", "", "`cartesian_waypoints`: the path's inverse-kinematics samples, one per 2.5 ms of path (at most 4e5: 1000 s of path, 4.4 s to build)"},
      {"budget.certificate_boxes", ValueType::kNumber, number(s.budget.certificate_boxes), "", closed(1000, 1e15), "", "", "boxes the torque certificate's branch and bounds may evaluate in all (a count, so the same certificate on any machine); beyond it the bounds are rigorous but not tight, and the summary and `certificate.yaml` say so"},
  };
}
// clang-format on

}  // namespace

// Parents before children, in the README's order.
const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> keys = [] {
    const Scenario s;
    std::vector<ScenarioKey> all;
    for (auto section :
         {run_keys, plant_keys, plant_effect_keys, motion_keys, controller_keys, output_keys}) {
      const std::vector<ScenarioKey> part = section(s);
      all.insert(all.end(), part.begin(), part.end());
    }
    return all;
  }();
  return keys;
}

const ScenarioKey* find_scenario_key(std::string_view path) {
  const std::string bare = without_indices(path);
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.path == bare) return &k;
  }
  return nullptr;
}

const char* type_name(ValueType type) {
  switch (type) {
    case ValueType::kSection:
      return "mapping";
    case ValueType::kNumber:
      return "number";
    case ValueType::kWholeNumber:
      return "whole number";
    case ValueType::kBool:
      return "true or false";
    case ValueType::kWord:
      return "word";
    case ValueType::kWords:
      return "list of words";
    case ValueType::kText:
      return "name";
    case ValueType::kPath:
      return "path";
    case ValueType::kJointVector:
      return "numbers, one per joint";
    case ValueType::kPoint:
      return "[x, y, z]";
    case ValueType::kTimes:
      return "list of times";
    case ValueType::kJointVectors:
      return "list of joint vectors, one per time";
    case ValueType::kJointVectorOrList:
      return "joint vector, or list of them";
    case ValueType::kPoints:
      return "list of [x, y, z], one per time";
    case ValueType::kParameters:
      return "mapping of numbers";
    case ValueType::kSnapshots:
      return "false, or mapping";
  }
  return "?";
}

std::string range_text(const ScenarioKey& key) {
  // Built with += : GCC 12 warns falsely (-Wrestrict) on a chain of string + here.
  const ValueRange& r = key.range;
  std::string out;
  switch (r.kind) {
    case ValueRange::Kind::kAny:
      break;
    case ValueRange::Kind::kPositive:
      out = "> 0";
      break;
    case ValueRange::Kind::kNonNegative:
      out = ">= 0";
      break;
    case ValueRange::Kind::kClosed: {
      if (key.type == ValueType::kWholeNumber) {  // all digits: "1..1000000", not 1e+06
        out += std::to_string(static_cast<long long>(r.low));
        out += "..";
        out += std::to_string(static_cast<long long>(r.high));
        break;
      }
      out += "[";
      out += common::format_number(r.low);
      out += ", ";
      out += common::format_number(r.high);
      out += "]";
      break;
    }
  }
  return out;
}

}  // namespace pera::scenario
