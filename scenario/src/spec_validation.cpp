// The validate stage (spec_draft.hpp): every check that involves more than one value, on the
// final values (defaults included), so that what passes here starts in `pera run`. Errors blame
// the key that was written (ctx.fail_at), or, for a default, the nearest section that was.
#include "pera/common/number_text.hpp"
#include "pera/planning/cartesian_waypoint_trajectory.hpp"
#include "pera/scenario/frame_sequence.hpp"
#include "pera/scenario/scenario_cost.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/scenario/video_request.hpp"
#include "spec_draft.hpp"
#include "waypoint_csv.hpp"

#include <cmath>

namespace pera::scenario::loader {

namespace {

// The PERA's motor limits [N m] (docs/control_law.md, "Torque limits"), the default for the paper's
// analytic model.
Vector pera_motor_limits() {
  Vector v(3);
  v << 18.77, 3.32, 7.72;
  return v;
}

int model_dof(const ModelSpec& m) { return m.kind == ModelKind::kUrdf ? m.description->dof() : 3; }

std::string joint_name(const urdf::RobotDescription& d, int i) {
  return d.joints()[static_cast<std::size_t>(d.moving_joints()[static_cast<std::size_t>(i)])].name;
}

void require_size(const Context& ctx, const std::string& path, const Vector& v, int n) {
  if (v.size() != n) {
    ctx.fail_at(path, "expected a list of " + std::to_string(n) + " numbers (one per joint), got " +
                          std::to_string(v.size()));
  }
}

// The run's ticks: the control period within the duration, a whole number of them, within the
// budget. Counts computed from doubles are range-checked before any cast (a huge ratio is not
// an int), here and below.
void validate_ticks(const Scenario& s, const Context& ctx) {
  if (s.control_period > s.duration) {
    ctx.fail_at("control_period",
                "must not exceed the duration (" + common::format_number(s.duration) + " s)");
  }
  const double ticks = s.duration / s.control_period;
  if (!(ticks <= s.budget.max_ticks)) {
    ctx.fail_at(ctx.blame({"duration", "control_period", "budget.max_ticks"}, "duration"),
                "duration " + common::format_number(s.duration) + " s at control_period " +
                    common::format_number(s.control_period) + " s is " + format_short(ticks) +
                    " control ticks, more than budget.max_ticks (" +
                    format_short(s.budget.max_ticks) + "; raise it on purpose to run this)");
  }
  if (std::abs(ticks - std::round(ticks)) > 1e-6 * ticks) {
    ctx.fail_at("duration",
                "must be a whole number of control periods (" + format_short(ticks) + " here)");
  }
}

// The plant's steps per control period: an engine's a whole number of physics steps, the model's
// RK4 substeps; either within the budget.
void validate_plant_steps(const Scenario& s, const Context& ctx) {
  const BudgetSpec& budget = s.budget;
  if (is_physics_engine(s.plant.kind)) {
    const double h = s.plant.bullet.physics_step;
    const double steps = s.control_period / h;
    if (!(std::round(steps) >= 1.0) || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      ctx.fail_at("plant.physics_step",
                  "must divide the control period (" + common::format_number(s.control_period) +
                      " s) into a whole number of steps (" + format_short(steps) + " here" +
                      (ctx.written("plant.physics_step")
                           ? std::string(")")
                           : ", with the default " + common::format_number(h) + " s: set it)"));
    }
    if (!(steps <= budget.max_plant_steps_per_tick)) {
      ctx.fail_at(
          ctx.blame({"plant.physics_step", "control_period", "budget.max_plant_steps_per_tick"},
                    "plant.physics_step"),
          "a step of " + common::format_number(h) + " s gives " + format_short(steps) +
              " physics steps per control period, more than "
              "budget.max_plant_steps_per_tick (" +
              format_short(budget.max_plant_steps_per_tick) + "; raise it on purpose to run this)");
    }
    return;
  }
  const double steps = std::ceil(s.control_period / s.plant.substep);
  if (!(steps <= budget.max_plant_steps_per_tick)) {
    ctx.fail_at(
        ctx.blame({"plant.substep", "control_period", "budget.max_plant_steps_per_tick"},
                  "plant.substep"),
        "a step of " + common::format_number(s.plant.substep) + " s gives " + format_short(steps) +
            " RK4 steps per control period, more than budget.max_plant_steps_per_tick (" +
            format_short(budget.max_plant_steps_per_tick) + "; raise it on purpose to run this)");
  }
}

// The file the recording streams to disk, at most, within the budget (the typical size is about
// 0.7 of that bound; pera check prints both).
void validate_recording(const Scenario& s, const Context& ctx, const ScenarioCost& cost) {
  if (!(cost.csv_bytes_at_most <= s.budget.max_output_bytes)) {
    ctx.fail_at(
        ctx.blame({"duration", "control_period", "output.decimation", "budget.max_output_bytes"},
                  ctx.written("output.decimation") ? "output.decimation" : "duration"),
        std::string(s.output.format == TrajectoryFormat::kNpy ? "trajectory.npy"
                                                              : "trajectory.csv") +
            " would take up to " + common::format_bytes(cost.csv_bytes_at_most) + " (" +
            format_short(cost.rows) + " rows of " + std::to_string(cost.columns) +
            " values), more than budget.max_output_bytes (" +
            common::format_bytes(s.budget.max_output_bytes) +
            "): record less often (output.decimation) or raise the budget on purpose");
  }
}

// What the pictures read of the recording must be in it: the snapshots and the video draw the
// arm at q and q_d and colour the path by e; the figures plot q, q_d, e and u. A choice of
// columns that leaves one out is refused here, before the run, rather than drawn wrong or
// failing after it (`pera render` of such a folder would refuse it too).
void validate_columns(const Scenario& s, const Context& ctx) {
  using sim::ColumnGroup;
  const sim::ColumnGroups chosen = s.output.columns;
  auto missing = [&](std::initializer_list<ColumnGroup> needed) {
    sim::ColumnGroups left_out = sim::ColumnGroups::none();
    for (ColumnGroup g : needed) {
      if (!chosen.has(g)) left_out = left_out.with(g);
    }
    return left_out;
  };
  const sim::ColumnGroups for_pictures =
      missing({ColumnGroup::kQ, ColumnGroup::kQD, ColumnGroup::kE});
  if ((snapshots_asked(s) || s.output.video) && !(for_pictures == sim::ColumnGroups::none())) {
    ctx.fail_at("output.columns",
                "leaves out " + sim::column_group_words(for_pictures) +
                    ", which the snapshots and the video draw (keep q, q_d and e, or "
                    "output.snapshots: false and output.video: false)");
  }
  const sim::ColumnGroups for_figures =
      missing({ColumnGroup::kQ, ColumnGroup::kQD, ColumnGroup::kE, ColumnGroup::kU});
  if (s.output.figures && !(for_figures == sim::ColumnGroups::none())) {
    ctx.fail_at("output.columns", "leaves out " + sim::column_group_words(for_figures) +
                                      ", which the figures plot (keep q, q_d, e and u, or "
                                      "output.figures: false)");
  }
}

// The video's frames: even sizes for yuv420p, and as many as `pera render --video` would draw.
void validate_video(const Scenario& s, const Context& ctx) {
  const SnapshotSpec& snap = s.output.snapshots;
  // yuv420p halves both sizes for the colour planes; the frames are the snapshots' size.
  for (const auto& [key, px] : {std::pair{"output.snapshots.width", snap.width},
                                std::pair{"output.snapshots.height", snap.height}}) {
    if (px % 2 != 0) {
      ctx.fail_at(ctx.written(key) ? key : "output.video",
                  key + std::string(" is ") + std::to_string(px) +
                      ": output.video needs an even width and height (H.264 in yuv420p)");
    }
  }
  // The same budget as `pera render --frames` and `--video` without --max-frames.
  const double frames = frame_count(0.0, s.duration, kDefaultVideoFps);
  if (!(frames <= static_cast<double>(kDefaultMaxFrames))) {
    ctx.fail_at(ctx.blame({"output.video", "duration"}, "output.video"),
                "a video of " + common::format_number(s.duration) + " s at " +
                    common::format_number(kDefaultVideoFps) + " fps is " + format_short(frames) +
                    " frames, more than " + std::to_string(kDefaultMaxFrames) +
                    " (make it afterwards with pera render --video FPS --max-frames N)");
  }
}

// The pictures: counted before any list of them is made (every: 0.01 over 1e5 s would be 1e7
// times), at most this many, repeats and the final one included; their times within the run.
void validate_pictures(const Scenario& s, const Context& ctx, const ScenarioCost& cost) {
  const SnapshotSpec& snap = s.output.snapshots;
  if (!(cost.pictures <= s.budget.max_pictures)) {
    ctx.fail_at(ctx.blame({"output.snapshots.every", "output.snapshots.times", "duration",
                           "budget.max_pictures"},
                          snap.every > 0.0 ? "output.snapshots.every" : "output.snapshots.times"),
                "asks for up to " + format_short(cost.pictures) +
                    " snapshots (about 1 s each), more than budget.max_pictures (" +
                    format_short(s.budget.max_pictures) + "; raise it on purpose to draw them)");
  }
  if (s.output.video) validate_video(s, ctx);
  for (std::size_t i = 0; i < snap.times.size(); ++i) {
    const double t = snap.times[i];
    if (!(t >= 0.0 && t <= s.duration)) {
      ctx.fail_at("output.snapshots.times[" + std::to_string(i) + "]",
                  "must be in [0, " + common::format_number(s.duration) + "] (not " +
                      common::format_number(t) + ")");
    }
  }
}

void validate_timing(Scenario& s, const Context& ctx, int n) {
  validate_ticks(s, ctx);
  validate_plant_steps(s, ctx);
  if (!(s.settle_time >= 0.0 && s.settle_time < s.duration)) {
    ctx.fail_at("metrics.settle_time",
                "must be in [0, duration) = [0, " + common::format_number(s.duration) + ")");
  }
  // Recording: every 1 ms by default, whatever the control period (at least every tick).
  if (!ctx.written("output.decimation")) {
    s.output.decimation =
        static_cast<int>(std::clamp(std::floor(1e-3 / s.control_period + 1e-9), 1.0, 1e6));
  }
  // Without the rows kept for the snapshots (no check here needs them): counting those lists
  // every snapshot, which must wait for the pictures' count check.
  const ScenarioCost cost = scenario_cost(s, n, /*keeps_rows=*/false);
  validate_recording(s, ctx, cost);
  validate_columns(s, ctx);
  validate_pictures(s, ctx, cost);
}

void validate_sizes(const Scenario& s, const Context& ctx, int n) {
  const int nc = model_dof(s.controller.model);
  if (nc != n) {
    ctx.fail_at("controller.model",
                "has " + std::to_string(nc) + " joints, the plant's robot " + std::to_string(n));
  }
  const control::PassivityGains& g = s.controller.gains;
  const std::pair<const char*, const Vector*> vectors[] = {
      {"plant.friction.viscous", &s.plant.friction.viscous},
      {"plant.friction.coulomb", &s.plant.friction.coulomb},
      {"plant.sensors.noise_std", &s.plant.sensors.noise_std},
      {"plant.mass_scale", &s.plant.masses.mass_scale},
      {"controller.alpha", &g.alpha},
      {"controller.beta", &g.beta},
      {"controller.K_I", &g.k_i},
      {"controller.K_c", &g.k_c},
      {"controller.R_c", &g.r_c},
      {"controller.x_c0", &s.controller.x_c0},
      {"controller.K_p", &s.controller.baseline.k_p},
      {"controller.K_d", &s.controller.baseline.k_d},
      {"initial_state.q_dot", &s.q_dot0},
      {"torque_limits", &s.torque_limits}};
  for (const auto& [path, v] : vectors) {
    if (ctx.written(path)) require_size(ctx, path, *v, n);
  }
  // trajectory.q is one configuration for hold, one per time for waypoints (validate_waypoints).
  if (s.trajectory.kind == TrajectoryKind::kHold)
    require_size(ctx, "trajectory.q", s.trajectory.hold_q, n);
}

// The joint names of the robot (scenario_setup.hpp: the plant's URDF's, else the
// controller's, else the PERA's).
std::vector<std::string> robot_joint_names(const Scenario& s) { return joint_names(s); }

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + shown(w);
  return out;
}

// The joints' URDF position limits against the values a trajectory passes through (the plant's
// robot: it is the arm that moves).
void check_within_limits(const Scenario& s, const Context& ctx, const std::string& path,
                         const Vector& q, const std::string& what) {
  if (const auto v = joint_limit_violation(s.plant.model, q)) {
    ctx.fail_at(path + "[" + std::to_string(v->joint) + "]", what + " " + v->text);
  }
}

void validate_waypoints(const Scenario& s, const Context& ctx, int n) {
  const TrajectorySpec& t = s.trajectory;
  if (t.kind == TrajectoryKind::kCsv)
    return;  // checked row by row as the file was read (waypoint_csv.hpp)
  if (t.waypoints.size() != t.times.size()) {
    ctx.fail_at("trajectory.q", "expected one joint vector per time (" +
                                    std::to_string(t.times.size()) + "), got " +
                                    std::to_string(t.waypoints.size()));
  }
  for (std::size_t i = 0; i < t.waypoints.size(); ++i) {
    const std::string p = "trajectory.q[" + std::to_string(i) + "]";
    require_size(ctx, p, t.waypoints[i], n);
    check_within_limits(s, ctx, p, t.waypoints[i], "puts");
  }
  if (!t.velocities) return;
  if (t.velocities->size() != t.times.size()) {
    ctx.fail_at("trajectory.velocities", "expected one joint vector per time (" +
                                             std::to_string(t.times.size()) + "), got " +
                                             std::to_string(t.velocities->size()));
  }
  for (std::size_t i = 0; i < t.velocities->size(); ++i) {
    require_size(ctx, "trajectory.velocities[" + std::to_string(i) + "]", (*t.velocities)[i], n);
  }
  if (!t.velocities->back().isZero(0.0)) {
    ctx.fail_at("trajectory.velocities[" + std::to_string(t.velocities->size() - 1) + "]",
                "must be zero: the trajectory holds still after the last waypoint");
  }
}

// trajectory.file: its rows become the waypoints, each checked (waypoint_csv.hpp) and within
// the URDF joint limits, errors at FILE:LINE.
void read_trajectory_file(Draft& d, const Context& ctx, int n) {
  TrajectorySpec& t = d.s.trajectory;
  if (!d.opens_files) {
    ctx.fail_at("trajectory.file", "file '" + shown(d.trajectory_file) +
                                       "' not read (this caller's loader opens no files)");
  }
  t.file = resolve_input_path(d.trajectory_file, ctx);
  // A variation (parse_variation) of a scenario that read this file: its rows were checked
  // against the same plant URDF (the same description object), so they are taken as they are.
  if (const Scenario* p = d.previous;
      p != nullptr && p->trajectory.kind == TrajectoryKind::kCsv && p->trajectory.file == t.file &&
      p->plant.model.description == d.s.plant.model.description && p->dof() == n &&
      joint_names(*p) == joint_names(d.s)) {  // the columns map to the same joints
    t.times = p->trajectory.times;
    t.waypoints = p->trajectory.waypoints;
    return;
  }
  WaypointTable table;
  try {
    table = read_waypoint_csv(t.file, t.file, robot_joint_names(d.s));
  } catch (const WaypointCsvError& e) {
    throw ScenarioError(e.where(), "", e.message());
  }
  for (std::size_t r = 0; r < table.q.size(); ++r) {
    if (const auto v = joint_limit_violation(d.s.plant.model, table.q[r])) {
      throw ScenarioError(t.file + ":" + std::to_string(table.lines[r]), "", "puts " + v->text);
    }
  }
  t.times = std::move(table.times);
  t.waypoints = std::move(table.q);
}

void validate_trajectory(Draft& d, const Context& ctx, int n) {
  Scenario& s = d.s;
  TrajectorySpec& t = s.trajectory;
  if (t.kind == TrajectoryKind::kCsv) read_trajectory_file(d, ctx, n);
  if (t.kind == TrajectoryKind::kWaypoints || t.kind == TrajectoryKind::kCsv)
    validate_waypoints(s, ctx, n);
  if (t.kind == TrajectoryKind::kCartesianWaypoints && t.points.size() != t.times.size()) {
    ctx.fail_at("trajectory.points", "expected one point per time (" +
                                         std::to_string(t.times.size()) + "), got " +
                                         std::to_string(t.points.size()));
  }
  if (t.kind == TrajectoryKind::kCartesianCircle || t.kind == TrajectoryKind::kCartesianWaypoints) {
    if (ctx.written("trajectory.posture")) {
      require_size(ctx, "trajectory.posture", t.posture, n);
    } else if (d.q) {
      t.posture = *d.q;
    } else {
      ctx.fail_at("trajectory",
                  std::string(word_of(t.kind)) +
                      " with initial_state.q_offset_from_desired needs "
                      "trajectory.posture (the joint angles inverse kinematics starts from)");
    }
    const ModelSpec& m = s.controller.model;
    if (!t.tool_frame.empty() &&
        (m.kind != ModelKind::kUrdf || m.description->link_index(t.tool_frame) < 0)) {
      ctx.fail_at(
          "trajectory.tool_frame",
          "'" + shown(t.tool_frame) + "' is not a link of the controller's robot" +
              (m.kind == ModelKind::kUrdf ? "" : " (the paper's model has only its tip: omit it)"));
    }
    // The path's samples, counted before inverse kinematics solves them.
    if (t.kind == TrajectoryKind::kCartesianWaypoints && !t.times.empty()) {
      const double samples = std::ceil(t.times.back() / planning::kCartesianPathStep);
      if (!(samples <= s.budget.max_path_samples)) {
        ctx.fail_at(ctx.blame({"trajectory.times", "budget.max_path_samples"}, "trajectory.times"),
                    "a path of " + common::format_number(t.times.back()) + " s is " +
                        format_short(samples) + " inverse-kinematics samples of " +
                        common::format_number(planning::kCartesianPathStep) +
                        " s, more than budget.max_path_samples (" +
                        format_short(s.budget.max_path_samples) +
                        (s.budget.max_path_samples < kCeilingPathSamples
                             ? "; raise it on purpose to build this)"
                             : ", the most a path may have)"));
      }
    }
    return;  // the path's inverse kinematics is solved by compile()
  }
  if (t.kind != TrajectoryKind::kCircle) return;
  const std::vector<std::string> names = robot_joint_names(s);
  if (names != std::vector<std::string>(kPeraJointNames.begin(), kPeraJointNames.end())) {
    ctx.fail_at("trajectory.type",
                "'circle' is the PERA's joint-space circle (joints " +
                    joined({kPeraJointNames.begin(), kPeraJointNames.end()}) +
                    "); this robot's joints are " + joined(names) +
                    ": use type cartesian_circle (a circle of the tool frame for any arm)");
  }
  // The circle is defined through the controller model's forearm length.
  const double l2 = forearm_length(s.controller.model);
  if (!(l2 > 0.0)) {
    ctx.fail_at("trajectory.type",
                "the controller's URDF has no frame beyond its last joint (like the PERA's "
                "tool0) to give the circle's forearm length");
  }
  if (!(t.radius < l2)) {
    ctx.fail_at("trajectory.radius",
                "must be smaller than the controller model's forearm length L2 = " +
                    common::format_number(l2) + " m");
  }
}

void validate_initial_state(Draft& d, const Context& ctx, int n) {
  Scenario& s = d.s;
  if (d.q) {
    require_size(ctx, "initial_state.q", *d.q, n);
    s.q0 = *d.q;
  } else {
    require_size(ctx, "initial_state.q_offset_from_desired", *d.q_offset, n);
    if (s.trajectory.approach_duration > 0.0) {
      ctx.fail_at("initial_state.q_offset_from_desired",
                  "cannot be combined with trajectory.approach_duration (the approach starts at "
                  "initial_state.q)");
    }
    // q0 is the offset from the target's first sample: compile() builds the target.
    s.q_offset = d.q_offset;
  }
  if (!ctx.written("initial_state.q_dot")) s.q_dot0 = Vector::Zero(n);
  if (s.trajectory.approach_duration > 0.0 && !s.q_dot0.isZero(0.0)) {
    ctx.fail_at("initial_state.q_dot",
                "must be zero with trajectory.approach_duration (the approach starts at rest)");
  }
  if (!ctx.written("controller.x_c0")) s.controller.x_c0 = Vector::Zero(n);
  // The physical robot's joint range: the plant's URDF (it is the arm that moves). An offset
  // start is checked by compile(), which knows the target's first sample.
  if (d.q) check_within_limits(s, ctx, "initial_state.q", s.q0, "starts");
  if (s.trajectory.kind == TrajectoryKind::kHold)
    check_within_limits(s, ctx, "trajectory.q", s.trajectory.hold_q, "holds");
}

// A URDF robot's limits come from its <limit effort> (the plant's robot first, it is the
// physical one); a scenario may lower them, never raise them. The paper's model has none of its
// own: the PERA's motors by default.
void validate_torque_limits(Scenario& s, const Context& ctx, int n) {
  const ModelSpec& limited =
      s.plant.model.kind == ModelKind::kUrdf ? s.plant.model : s.controller.model;
  const bool from_urdf = limited.kind == ModelKind::kUrdf;
  const Vector urdf_limits = from_urdf ? limited.description->effort_limits() : Vector();
  if (!ctx.written("torque_limits")) {
    s.torque_limits = from_urdf ? urdf_limits : pera_motor_limits();
    if (s.torque_limits.size() != n) {
      ctx.fail_at("torque_limits",
                  "the PERA's default motor limits are for 3 joints, this robot "
                  "has " +
                      std::to_string(n) + ": give torque_limits");
    }
    return;
  }
  for (int i = 0; from_urdf && i < n; ++i) {
    if (s.torque_limits(i) > urdf_limits(i)) {
      ctx.fail_at("torque_limits[" + std::to_string(i) + "]",
                  "must not exceed the URDF's effort limit of joint '" +
                      joint_name(*limited.description, i) + "' (" +
                      common::format_number(urdf_limits(i)) +
                      " N m): a scenario may lower limits, never raise them");
    }
  }
}

// The plant's masses changed (sizes were checked with the other vectors): the plant gets its own
// copy of the description, the controller's model keeps the file's even when both name one URDF.
void apply_mass_changes(Scenario& s, const Context& ctx) {
  const urdf::MassChanges& changes = s.plant.masses;
  if (changes.empty()) return;
  ModelSpec& robot = s.plant.model;
  const char* key = changes.payload ? "plant.payload" : "plant.mass_scale";
  if (robot.kind != ModelKind::kUrdf) {
    ctx.fail_at(key,
                "needs a URDF plant (the paper's analytic model's masses are plant.parameters)");
  }
  if (changes.payload && !changes.payload->link.empty() &&
      robot.description->link_index(changes.payload->link) < 0) {
    std::string links;
    for (const urdf::Link& l : robot.description->links()) {
      if (!links.empty()) links += ", ";
      links += l.name;
    }
    ctx.fail_at("plant.payload.link", "no link '" + shown(changes.payload->link) +
                                          "' in the plant's URDF (its links: " + links + ")");
  }
  try {
    robot.description = std::make_shared<const urdf::RobotDescription>(
        urdf::with_mass_changes(*robot.description, changes));
  } catch (const urdf::DescriptionError& e) {
    ctx.fail_at(changes.payload ? "plant.payload.link" : "plant.mass_scale", e.what());
  }
}

}  // namespace

void validate_stage(Draft& d, const Context& ctx) {
  Scenario& s = d.s;
  const int n = model_dof(s.plant.model);
  validate_timing(s, ctx, n);
  validate_sizes(s, ctx, n);
  validate_trajectory(d, ctx, n);
  validate_initial_state(d, ctx, n);
  validate_torque_limits(s, ctx, n);
  apply_mass_changes(s, ctx);
  if (s.plant.model.kind != ModelKind::kUrdf && s.plant.joint_limits &&
      d.plant_joint_limits_written) {
    ctx.fail_at("plant.joint_limits", "the paper's analytic model has no joint limits");
  }
  if (s.plant.model.kind != ModelKind::kUrdf) s.plant.joint_limits = false;
  if (!ctx.written("output.dir")) s.output.dir = "runs/" + s.name;
}

}  // namespace pera::scenario::loader
