// trajectory.task_axes (docs/trajectories.md): a 3-joint arm that moves its tool in the x-z
// plane only (assets/arms/planar3.urdf) follows a Cartesian circle and Cartesian waypoints in
// that plane once the task names x and z, on Bullet with designed gains; the task of all three
// axes is refused with a message that names them; bad values are the loader's one-line errors.
// The tool's position is computed here with the URDF description's own forward kinematics
// (link_poses), not with the tool kinematics the inverse kinematics under test uses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "pera/planning/cartesian_circle_trajectory.hpp"
#include "pera/planning/cartesian_waypoint_trajectory.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;
const std::string kCircleConfig = kRepo + "/configs/arms/planar3_cartesian_circle.yaml";

// tool0's origin in the base frame, from the URDF's link poses.
Eigen::Vector3d tool_point(const urdf::RobotDescription& d, const Vector& q) {
  const int tool = d.link_index("tool0");
  return d.link_poses(q)[static_cast<std::size_t>(tool)].translation();
}

// The tool's points x(t) of the recorded run from `from` on (measured q: the plant's truth).
template <class Check>
void for_each_recorded_tool_point(const sim::Result& r, const urdf::RobotDescription& d,
                                  double from, const Check& check) {
  const std::size_t t_col = r.trajectory.column_index("t_s");
  const int n = d.dof();
  std::vector<std::size_t> q_cols;
  for (int i = 1; i <= n; ++i) {
    // Built with += : GCC 12 warns falsely (-Wrestrict) on "q" + std::to_string(i) + "_rad".
    std::string name = "q";
    name += std::to_string(i);
    name += "_rad";
    q_cols.push_back(r.trajectory.column_index(name));
  }
  for (std::size_t row = 0; row < r.trajectory.rows(); ++row) {
    const double t = r.trajectory.at(row, t_col);
    if (t < from) continue;
    Vector q(n);
    for (int i = 0; i < n; ++i) q(i) = r.trajectory.at(row, q_cols[static_cast<std::size_t>(i)]);
    check(t, tool_point(d, q));
  }
}

// The circle's arm, gains and posture on a path through four points of the plane y = 0, at
// rest at both ends: the blend from rest takes 2 s, the path runs until 6 s, the run until 8 s.
const char* kWaypoints = R"(name: planar3_cartesian_waypoints
duration: 8.0
control_period: 1.0e-3
plant: {type: bullet, urdf: assets/arms/planar3.urdf}
initial_state: {q: [0.0, 0.0, 0.0]}
trajectory:
  type: cartesian_waypoints
  times: [0.0, 2.0, 4.0, 6.0]
  points: [[0.45, 0.0, -0.35], [0.3, 0.0, -0.2], [0.25, 0.0, -0.45], [0.45, 0.0, -0.35]]
  task_axes: [x, z]
  posture: [-0.3, -0.8, 0.4]
  approach_duration: 2.0
controller: {type: saturated, model: urdf, urdf: assets/arms/planar3.urdf, gains: auto}
metrics: {settle_time: 3.0}
output: {snapshots: false, figures: false}
)";

std::string error_of(const std::string& path, const std::vector<scenario::Override>& overrides) {
  try {
    scenario::load_setup(path, overrides);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TaskAxes, PlanarArmFollowsACircleInItsPlane) {
  const scenario::Scenario s = scenario::load_scenario(kCircleConfig);
  ASSERT_EQ(s.dof(), 3);
  EXPECT_EQ(s.trajectory.task_axes.text(), "[x, z]");
  const auto setup = scenario::compile(s);
  const urdf::RobotDescription& d = *s.controller.model.description;
  planning::CartesianCircle c;
  c.center = s.trajectory.center;
  c.normal = s.trajectory.normal;
  c.radius = s.trajectory.radius;
  c.period = s.trajectory.period;
  // The desired path: over two periods at a step that is no multiple of the samples' (most
  // times between samples, where the spline interpolates), its tool point on the circle at
  // the circle's own time. The bound, 1e-6 m, is the one the Cartesian circles of the 3-D arms
  // are held to (tests/planning/cartesian_circle_test.cpp): the quintic spline through 720
  // samples a period; measured here 2.4e-13 m (the circle is slow: 0.094 m/s). The plane's
  // y = 0 is the arm's own (its joints all turn about y), checked to 1e-12 m: nothing but
  // rounding.
  double worst = 0.0;
  for (double t = 0.0; t < 2.0 * c.period; t += c.period / 3001.0) {
    const Eigen::Vector3d x = tool_point(d, setup->target()->sample(t).q);
    worst = std::max(worst, (x - planning::circle_point(c, t)).norm());
    ASSERT_LE(std::abs(x.y()), 1e-12) << "t = " << t;
  }
  EXPECT_LE(worst, 1e-6);
  // Closed loop on Bullet with gains: auto, from the settle time (1 s after the blend from
  // rest ends): the tool within 1e-3 m of the circle's point at each recorded time. The joint
  // errors of such a loop are ~1e-5 rad (planar2_circle: 3.8e-6 rad) and the arm is < 1 m
  // long, so ~1e-5 m; 1e-3 m is the bound a user drawing a circle of 0.12 m cares about
  // (1 % of the radius), far above the loop's error and far below a lost circle. Measured
  // 1.7e-6 m.
  const sim::Result r = scenario::run_scenario(*setup);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  double worst_run = 0.0;
  for_each_recorded_tool_point(
      r, *s.plant.model.description, s.settle_time, [&](double t, const Eigen::Vector3d& x) {
        worst_run = std::max(worst_run, (x - planning::circle_point(c, t)).norm());
      });
  EXPECT_LE(worst_run, 1e-3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0);
}

TEST(TaskAxes, PlanarArmFollowsCartesianWaypointsInItsPlane) {
  const scenario::Scenario s =
      scenario::parse_scenario(kWaypoints, kRepo + "/configs/arms/planar3_waypoints.yaml");
  const auto setup = scenario::compile(s);
  const urdf::RobotDescription& d = *s.controller.model.description;
  const auto cartesian = planning::make_cartesian_path(s.trajectory.times, s.trajectory.points);
  // The desired path against the Cartesian spline through the points, between samples too.
  // Bound 1e-6 m as for the circle; the splined joints' error is largest in the last segments
  // (second-order differences there; docs/trajectories.md: 4e-9 m at the 2.5 ms step on the
  // 3-D arms' paths). Measured here 4.5e-10 m.
  double worst = 0.0;
  for (double t = 0.0; t <= 7.0; t += 1.0 / 1001.0) {
    const Eigen::Vector3d x = tool_point(d, setup->target()->sample(t).q);
    worst = std::max(worst, (x - cartesian->sample(t).q.head<3>()).norm());
  }
  EXPECT_LE(worst, 1e-6);
  // Closed loop, from 1 s after the blend ends while the path still moves: 1e-3 m, as for the
  // circle. Measured 3.0e-6 m.
  const sim::Result r = scenario::run_scenario(*setup);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  double worst_run = 0.0;
  for_each_recorded_tool_point(
      r, *s.plant.model.description, s.settle_time, [&](double t, const Eigen::Vector3d& x) {
        worst_run = std::max(worst_run, (x - cartesian->sample(t).q.head<3>()).norm());
      });
  EXPECT_LE(worst_run, 1e-3);
}

TEST(TaskAxes, ATaskOfMoreAxesThanTheArmMovesNamesThem) {
  // All three axes (the default, and written): the arm moves its tool in two directions.
  for (const std::vector<scenario::Override>& o :
       {std::vector<scenario::Override>{{"trajectory.task_axes=[x, y, z]"}},
        std::vector<scenario::Override>{{"trajectory.task_axes=[z, x, y]"}}}) {
    const std::string e = error_of(kCircleConfig, o);
    EXPECT_NE(e.find(": trajectory: cartesian_circle: the task's axes [x, y, z] need 3 "
                     "independent directions of the tool point; the arm moves it in 2 at 0.0 "
                     "deg on the circle (t = 0 s) (smallest singular value "),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("m/rad): name the axes it can follow with trajectory.task_axes ([x, z])"),
              std::string::npos)
        << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // One axis of the plane and one across it: [x, y] needs 2 directions, the arm has 1 there.
  const std::string e = error_of(kCircleConfig, {{"trajectory.task_axes=[x, y]"}});
  EXPECT_NE(e.find("the task's axes [x, y] need 2 independent directions of the tool point; "
                   "the arm moves it in 1"),
            std::string::npos)
      << e;
}

// The text's error (parse_spec: the loader's stages, nothing built).
std::string spec_error_of(const std::string& yaml, const std::string& source) {
  try {
    scenario::parse_spec(yaml, source);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TaskAxes, BadValuesAreOneLineErrorsNamingTheKey) {
  EXPECT_EQ(error_of(kCircleConfig, {{"trajectory.task_axes=[x, w]"}}),
            "--set trajectory.task_axes=[x, w]: trajectory.task_axes[1]: unknown value 'w' "
            "(expected one of: x, y, z)");
  EXPECT_EQ(error_of(kCircleConfig, {{"trajectory.task_axes=[x, z, x]"}}),
            "--set trajectory.task_axes=[x, z, x]: trajectory.task_axes[2]: 'x' is named twice "
            "(each at most once)");
  EXPECT_EQ(error_of(kCircleConfig, {{"trajectory.task_axes=[]"}}),
            "--set trajectory.task_axes=[]: trajectory.task_axes: expected a list of at least "
            "one of x, y, z (each at most once), got an empty list");
  EXPECT_EQ(error_of(kCircleConfig, {{"trajectory.task_axes=xz"}}),
            "--set trajectory.task_axes=xz: trajectory.task_axes: expected a list of at least "
            "one of x, y, z (each at most once), got 'xz'");
  // In a file: its line and column, as for every key.
  const std::string source = kRepo + "/configs/arms/w.yaml";
  std::string text = kWaypoints;
  text.replace(text.find("[x, z]"), 6, "[x, Z]");
  EXPECT_EQ(
      spec_error_of(text, source),
      source + ":10:18: trajectory.task_axes[1]: unknown value 'Z' (expected one of: x, y, z)");
  // On a joint-space trajectory: the key is not its type's.
  text = kWaypoints;
  text.replace(text.find("  type: cartesian_waypoints"), std::string::npos,
               "  type: hold\n  q: [0.0, 0.0, 0.0]\n  task_axes: [x, z]\n"
               "controller: {type: saturated, model: urdf, urdf: assets/arms/planar3.urdf, "
               "gains: auto}\n");
  EXPECT_EQ(spec_error_of(text, source),
            source +
                ":9:14: trajectory.task_axes: belongs to trajectory types 'cartesian_circle' "
                "and 'cartesian_waypoints'");
}

}  // namespace
}  // namespace pera::tests
