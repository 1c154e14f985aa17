// The reader of the trajectory section (spec_draft.hpp): the keys of each trajectory type, and
// the other types' keys refused with the type they belong to.
#include "pera/common/number_text.hpp"
#include "spec_draft.hpp"

namespace pera::scenario::loader {

namespace {

using K = TrajectoryKind;

// trajectory.times: from 0, strictly increasing, at least two (one is a hold).
std::vector<double> read_times(const YAML::Node& times, const Context& ctx) {
  expect_in_schema("trajectory.times", {ValueType::kTimes});
  ctx.record("trajectory.times", times);
  if (!times.IsSequence() || times.size() < 2) {
    ctx.fail("trajectory.times", times,
             "expected a list of at least 2 times in seconds (for one, use type hold), got " +
                 describe(times));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::string p = "trajectory.times[" + std::to_string(i) + "]";
    const double x = read_number(times[i], p, ctx);
    if (i == 0 && x != 0.0)
      ctx.fail(p, times[i], "the first time must be 0 (not " + shown(times[i].Scalar()) + ")");
    if (i > 0 && !(x > out.back())) {
      ctx.fail(p, times[i],
               "must be after the previous time (" + common::format_number(out.back()) + " s)");
    }
    out.push_back(x);
  }
  return out;
}

// trajectory.points: one [x, y, z] per time (their count is checked in the validate stage).
std::vector<Eigen::Vector3d> read_points(const YAML::Node& points, const Context& ctx) {
  expect_in_schema("trajectory.points", {ValueType::kPoints});
  ctx.record("trajectory.points", points);
  if (!points.IsSequence() || points.size() == 0) {
    ctx.fail("trajectory.points", points,
             "expected a list of points [x, y, z] (one per time), got " + describe(points));
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.push_back(read_point(points[i], "trajectory.points[" + std::to_string(i) + "]", ctx));
  }
  return out;
}

// The joint-space keys: the circle's radius and period, hold's and waypoints' q, the times.
void read_joint_keys(MapReader& t, const Context& ctx, TrajectorySpec& spec) {
  const K type = spec.kind;
  if (type == K::kCircle || type == K::kCartesianCircle) {
    spec.radius = read_key_number(t.at("radius"), "trajectory.radius", ctx);
    spec.period = read_key_number(t.at("period"), "trajectory.period", ctx);
  } else {
    for (const char* k : {"radius", "period"}) {
      t.forbid(k, "belongs to trajectory types 'circle' and 'cartesian_circle'");
    }
  }
  if (type == K::kHold) {
    spec.hold_q = read_key_numbers(t.at("q"), "trajectory.q", ctx);
  } else if (type == K::kWaypoints) {
    spec.waypoints = read_vector_list(t.at("q"), "trajectory.q", ctx);
    if (t.has("velocities")) {
      spec.velocities = read_vector_list(t.node()["velocities"], "trajectory.velocities", ctx);
    }
  } else {
    t.forbid("q", "belongs to trajectory types 'hold' and 'waypoints'");
  }
  if (type == K::kWaypoints || type == K::kCartesianWaypoints) {
    spec.times = read_times(t.at("times"), ctx);
  } else {
    t.forbid("times", "belongs to trajectory types 'waypoints' and 'cartesian_waypoints'");
  }
  if (type != K::kWaypoints) t.forbid("velocities", "belongs to trajectory type 'waypoints'");
}

// The points, the csv file, the circle's plane, the tool frame, the posture and the task's axes
// (in this order: the order in which a file's errors are reported, as before the readers were
// split).
void read_path_keys(MapReader& t, const Context& ctx, TrajectorySpec& spec,
                    std::string& trajectory_file) {
  const K type = spec.kind;
  if (type == K::kCartesianWaypoints) {
    spec.points = read_points(t.at("points"), ctx);
  } else {
    t.forbid("points", "belongs to trajectory type 'cartesian_waypoints'");
  }
  if (type == K::kCsv) {
    trajectory_file = read_text(t.at("file"), "trajectory.file", ctx, "a file path");
  } else {
    t.forbid("file", "belongs to trajectory type 'csv'");
  }
  if (type == K::kCartesianCircle) {
    spec.center = read_point(t.at("center"), "trajectory.center", ctx);
    spec.normal = read_point(t.at("normal"), "trajectory.normal", ctx);
    if (!(spec.normal.norm() > 1e-9)) {
      ctx.fail("trajectory.normal", t.node()["normal"],
               "must not be zero (it is the plane's normal)");
    }
    if (t.has("start_angle")) {
      spec.start_angle = read_key_number(t.node()["start_angle"], "trajectory.start_angle", ctx);
    }
  } else {
    for (const char* k : {"center", "normal", "start_angle"}) {
      t.forbid(k, "belongs to trajectory type 'cartesian_circle'");
    }
  }
  if (is_cartesian(type)) {
    if (t.has("tool_frame")) {
      spec.tool_frame =
          read_text(t.node()["tool_frame"], "trajectory.tool_frame", ctx, "a link name");
    }
    if (t.has("posture")) {
      spec.posture = read_key_numbers(t.node()["posture"], "trajectory.posture", ctx);
    }
    if (t.has("task_axes")) {
      spec.task_axes.named = {false, false, false};
      for (const std::string& w :
           read_key_words(t.node()["task_axes"], "trajectory.task_axes", ctx)) {
        spec.task_axes.named[static_cast<std::size_t>(*planning::task_axis_index(w))] = true;
      }
    }
  } else {
    for (const char* k : {"tool_frame", "posture", "task_axes"}) {
      t.forbid(k, "belongs to trajectory types 'cartesian_circle' and 'cartesian_waypoints'");
    }
  }
}

}  // namespace

void read_trajectory(const YAML::Node& node, const Context& ctx, Draft& d) {
  TrajectorySpec& spec = d.s.trajectory;
  MapReader t(node, "trajectory", ctx);
  spec.kind = read_kind<TrajectoryKind>(t.at("type"), "trajectory.type", ctx);
  read_joint_keys(t, ctx, spec);
  read_path_keys(t, ctx, spec, d.trajectory_file);
  if (t.has("approach_duration")) {
    spec.approach_duration = read_key_number(t.node()["approach_duration"],
                                             "trajectory.approach_duration", ctx, "0: no approach");
  }
  t.finish();
}

}  // namespace pera::scenario::loader
