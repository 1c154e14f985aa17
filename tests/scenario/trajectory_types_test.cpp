// The trajectory types of a scenario (docs/trajectories.md): waypoints and csv files are read
// and checked value by value with their file:line or key path, cartesian_circle works on a robot
// that is not the PERA, and the example configs track within the paper's 0.05 rad.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
const std::string kRepo = PERA_SOURCE_DIR;

std::string error_of(const std::string& yaml, const std::string& source,
                     const std::vector<scenario::Override>& overrides = {}) {
  try {
    scenario::parse_scenario(yaml, source, overrides);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kPaperHead = R"(duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0.0, 0.0, 0.5]}
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
)";

TEST(TrajectoryTypes, WaypointsLoadAndOverridesAreBlamed) {
  const std::string yaml = std::string(kPaperHead) + R"(trajectory:
  type: waypoints
  times: [0.0, 1.0, 1.5]
  q: [[0.0, 0.0, 0.5], [0.2, 0.1, 0.9], [0.1, 0.0, 0.7]]
)";
  const scenario::Scenario s = scenario::parse_scenario(yaml, "w.yaml");
  ASSERT_EQ(s.trajectory.times.size(), 3u);
  EXPECT_EQ(s.trajectory.waypoints[1](2), 0.9);
  const auto traj = scenario::compile(s)->trajectory();
  EXPECT_EQ(traj->sample(1.0).q, s.trajectory.waypoints[1]);
  EXPECT_EQ(traj->sample(5.0).q, s.trajectory.waypoints[2]);  // holds after the last
  EXPECT_EQ(error_of(yaml, "w.yaml", {{"trajectory.times=[0, 1, 0.9]"}}),
            "--set trajectory.times=[0, 1, 0.9]: trajectory.times[2]: must be after the "
            "previous time (1 s)");
  EXPECT_EQ(error_of(yaml, "w.yaml", {{"trajectory.times=[0.1, 1, 2]"}}),
            "--set trajectory.times=[0.1, 1, 2]: trajectory.times[0]: the first time must be 0 "
            "(not 0.1)");
  EXPECT_EQ(error_of(yaml, "w.yaml", {{"trajectory.velocities=[[0, 0, 0], [1, 0, 0]]"}}),
            "--set trajectory.velocities=[[0, 0, 0], [1, 0, 0]]: trajectory.velocities: expected "
            "one joint vector per time (3), got 2");
  // As a hold, the times belong to another type (q is read first: a list of lists is not one
  // configuration).
  EXPECT_EQ(error_of(yaml, "w.yaml", {{"trajectory.type=hold"}, {"trajectory.q=[0, 0, 0.5]"}}),
            "w.yaml:13:10: trajectory.times: belongs to trajectory types 'waypoints' and "
            "'cartesian_waypoints'");
}

// A csv next to a scenario in a scratch folder; returns the scenario's error or "(no error)".
struct CsvCase {
  fs::path dir;
  explicit CsvCase(const std::string& name) : dir(testing::scratch("trajectory_types", name)) {
    fs::create_directories(dir);
  }
  std::string scenario() const { return (dir / "s.yaml").string(); }
  std::string load(const std::string& csv) const {
    std::ofstream(dir / "w.csv", std::ios::binary) << csv;
    return error_of(std::string(kPaperHead) + "trajectory: {type: csv, file: w.csv}\n", scenario());
  }
};

TEST(TrajectoryTypes, CsvColumnsByJointNameInAnyOrder) {
  const CsvCase c("columns");
  // Columns permuted, CRLF line ends, spaces, a comment and a blank line.
  ASSERT_EQ(c.load("# PERA\r\nelbow_pitch, t, shoulder_pitch,shoulder_yaw\r\n\r\n0.5,0,0,0\r\n"
                   "0.9, 1.5 ,0.2,-0.1\r\n"),
            "(no error)");
  const scenario::Scenario s = scenario::parse_scenario(
      std::string(kPaperHead) + "trajectory: {type: csv, file: w.csv}\n", c.scenario());
  ASSERT_EQ(s.trajectory.times.size(), 2u);
  EXPECT_EQ(s.trajectory.times[1], 1.5);
  EXPECT_EQ(s.trajectory.waypoints[1](0), 0.2);   // shoulder_pitch
  EXPECT_EQ(s.trajectory.waypoints[1](1), -0.1);  // shoulder_yaw
  EXPECT_EQ(s.trajectory.waypoints[1](2), 0.9);   // elbow_pitch
}

TEST(TrajectoryTypes, BadCsvFilesNameTheirLine) {
  const CsvCase c("bad");
  const std::string file = (c.dir / "w.csv").lexically_normal().string();
  const std::string header = "t,shoulder_pitch,shoulder_yaw,elbow_pitch\n";
  const std::pair<std::string, std::string> cases[] = {
      {header + "0,0,0,0\n1,0,nan,0\n", ":3: column 3: expected a finite number, got 'nan'"},
      {header + "0,0,0,0\n1,0,0\n", ":3: 3 fields, the header has 4"},
      {header + "0,0,0,0\n1,0,0,0,\n", ":3: 5 fields, the header has 4"},
      {header + "0,0,0,0\n1,0,,0\n", ":3: column 3: expected a number, got ''"},
      {header + "0,0,0,0\n1e400,0,0,0\n", ":3: column 1: expected a number, got '1e400'"},
      {header + "0,0,0,0\n", ": has 1 waypoint row(s), needs at least 2"},
      {header + "0.2,0,0,0\n1,0,0,0\n", ":2: the first time must be 0 (not 0.2 s)"},
      {"t,shoulder_pitch,elbow_pitch\n0,0,0\n1,0,0\n",
       ":1: no column for joint 'shoulder_yaw' (expected the columns t (or t_s), "
       "shoulder_pitch, shoulder_yaw, elbow_pitch)"},
      {"t,t_s,shoulder_pitch,shoulder_yaw,elbow_pitch\n", ":1: two time columns"},
      {"shoulder_pitch,shoulder_yaw,elbow_pitch,shoulder_yaw\n",
       ":1: column 'shoulder_yaw' given twice"},
      {"shoulder_pitch,shoulder_yaw,elbow_pitch\n0,0,0\n", ":1: no time column (t or t_s)"},
      {"", ": empty (expected a header: t (or t_s), shoulder_pitch, shoulder_yaw, elbow_pitch)"},
  };
  for (const auto& [csv, expected] : cases) {
    EXPECT_EQ(c.load(csv), file + expected) << csv;
  }
  fs::remove(c.dir / "w.csv");
  EXPECT_EQ(c.load(""), file +
                            ": empty (expected a header: t (or t_s), shoulder_pitch, "
                            "shoulder_yaw, elbow_pitch)");
}

// A trajectory.file that is not a regular file is refused, not read: a FIFO without a writer
// would block the loader for ever (it is opened without waiting, then found not regular), a
// folder has nothing to read. The test finishing at all is the bound on its time.
TEST(TrajectoryTypes, ACsvThatIsNotARegularFileIsRefusedAtOnce) {
  const CsvCase c("not_regular");
  const std::string head = std::string(kPaperHead) + "trajectory: {type: csv, file: ";
  const fs::path fifo = c.dir / "fifo.csv";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(head + "fifo.csv}\n", c.scenario()),
            fifo.lexically_normal().string() + ": is not a regular file");
  fs::create_directories(c.dir / "folder.csv");
  EXPECT_EQ(error_of(head + "folder.csv}\n", c.scenario()),
            (c.dir / "folder.csv").lexically_normal().string() + ": is not a regular file");
}

// Read by the schema's range (>= 0), with the words that say what 0 means; and a csv trajectory
// without its file reports that before another type's stray key (the order of the file's
// checks, kept when the readers were split).
TEST(TrajectoryTypes, ApproachAndFileMessages) {
  const std::string hold = std::string(kPaperHead) + "trajectory: {type: hold, q: [0, 0, 0.5]}\n";
  EXPECT_EQ(error_of(hold, "h.yaml", {{"trajectory.approach_duration=-1"}}),
            "--set trajectory.approach_duration=-1: trajectory.approach_duration: must not be "
            "negative (0: no approach)");
  EXPECT_EQ(
      error_of(std::string(kPaperHead) + "trajectory: {type: csv, center: [0, 0, 0]}\n", "c.yaml")
          .substr(0, 50),
      std::string("c.yaml:11:13: trajectory.file: missing (required)").substr(0, 50));
}

TEST(TrajectoryTypes, CsvRowsOutsideTheUrdfLimitsNameTheLine) {
  const CsvCase c("limits");
  std::ofstream(c.dir / "w.csv") << "t,shoulder_pitch,shoulder_yaw,elbow_pitch\n0,0,0,0\n"
                                    "1,0,0,2.9\n";
  const std::string yaml = R"(duration: 2.0
plant: {type: model, model: urdf, urdf: )" +
                           kRepo + R"(/assets/pera/pera.urdf}
initial_state: {q: [0.0, 0.0, 0.0]}
trajectory: {type: csv, file: w.csv}
controller: {type: pd_gravity, model: urdf, urdf: )" +
                           kRepo +
                           R"(/assets/pera/pera.urdf, K_p: [1, 1, 1], K_d: [1, 1, 1]}
)";
  const std::string file = (c.dir / "w.csv").lexically_normal().string();
  EXPECT_EQ(error_of(yaml, c.scenario()),
            file + ":3: puts joint 'elbow_pitch' at 2.9 rad, outside its URDF limits [-2.8, 2.8]");
}

// A 4-joint arm (joint names not the PERA's) tracking a Cartesian circle with computed torque
// on its own rigid-body model: the tool on the circle needs inverse kinematics with a posture
// in the null space (one redundant joint).
std::string four_joint_arm(const std::string& trajectory) {
  const std::string urdf = kRepo + "/tests/data/urdf/four_joint_arm.urdf";
  return R"(duration: 12.0
plant: {type: model, model: urdf, urdf: )" +
         urdf + R"(}
initial_state: {q: [0.0, 0.4, 0.9, 0.6]}
trajectory:
)" + trajectory +
         R"(controller:
  type: computed_torque
  model: urdf
  urdf: )" +
         urdf + R"(
  K_p: [400, 400, 400, 400]
  K_d: [40, 40, 40, 40]
metrics: {settle_time: 4.0}
output: {snapshots: false, figures: false}
)";
}

TEST(TrajectoryTypes, CartesianCircleOnAnotherArm) {
  const std::string circle = R"(  type: cartesian_circle
  center: [0.45, 0.0, 0.5]
  normal: [1.0, 0.3, 0.0]
  radius: 0.15
  period: 5.0
  tool_frame: flange
  approach_duration: 2.0
)";
  const scenario::Scenario s =
      scenario::parse_scenario(four_joint_arm(circle), kRepo + "/tests/arm.yaml");
  EXPECT_EQ(s.trajectory.posture, s.q0);  // the default posture
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  // Computed torque with the plant's own model: the error is the torque hold over the 1 ms
  // period. Measured after 4 s [1.0e-6, 1.0e-5, 1.6e-5, 3.6e-5] rad; bound 1e-4 (2.8x).
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(r.metrics.max_abs_error_after_settle(i), 1e-4) << "joint " << i + 1;
  }
  // The paper's circle is the PERA's: here it is an error that names the replacement.
  const std::string paper_circle = "  type: circle\n  radius: 0.1\n  period: 5.0\n";
  EXPECT_NE(error_of(four_joint_arm(paper_circle), kRepo + "/tests/arm.yaml")
                .find("use type cartesian_circle"),
            std::string::npos);
  // A link the robot does not have, a posture of the wrong size.
  EXPECT_NE(
      error_of(four_joint_arm(circle), kRepo + "/tests/arm.yaml", {{"trajectory.tool_frame=hand"}})
          .find("--set trajectory.tool_frame=hand: trajectory.tool_frame: 'hand' is not a "
                "link of the controller's robot"),
      std::string::npos);
  EXPECT_NE(error_of(four_joint_arm(circle), kRepo + "/tests/arm.yaml",
                     {{"trajectory.posture=[0, 0, 0]"}})
                .find("trajectory.posture: expected a list of 4 numbers (one per joint), got 3"),
            std::string::npos);
}

TEST(TrajectoryTypes, CartesianWaypointsOnAnotherArm) {
  const std::string path = R"(  type: cartesian_waypoints
  times: [0.0, 2.0, 3.0]
  points: [[0.45, 0.0, 0.5], [0.4, 0.2, 0.6], [0.5, -0.1, 0.45]]
  approach_duration: 1.0
)";
  // Settled from 1.5 s, while the path still moves (until 3 s).
  const scenario::Scenario s = scenario::parse_scenario(
      four_joint_arm(path), kRepo + "/tests/arm.yaml", {{"metrics.settle_time=1.5"}});
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  // Measured after 1.5 s [1.3e-5, 3.2e-5, 3.8e-5, 4.8e-5] rad; bound 1.5e-4 (3.1x).
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(r.metrics.max_abs_error_after_settle(i), 1.5e-4) << "joint " << i + 1;
  }
  EXPECT_EQ(error_of(four_joint_arm(path), kRepo + "/tests/arm.yaml",
                     {{"trajectory.points=[[0.45, 0.0, 0.5], [0.4, 0.2, 0.6]]"}}),
            "--set trajectory.points=[[0.45, 0.0, 0.5], [0.4, 0.2, 0.6]]: trajectory.points: "
            "expected one point per time (3), got 2");
  EXPECT_NE(error_of(four_joint_arm(path), kRepo + "/tests/arm.yaml",
                     {{"trajectory.points=[[0.45, 0.0, 0.5], [0.4, 0.2, 0.6], [3, 0, 0]]"}})
                .find(": trajectory: cartesian_waypoints: out of reach at t = "),
            std::string::npos);
  EXPECT_NE(
      error_of(four_joint_arm(path), kRepo + "/tests/arm.yaml", {{"trajectory.normal=[1, 0, 0]"}})
          .find("trajectory.normal: belongs to trajectory type 'cartesian_circle'"),
      std::string::npos);
}

TEST(TrajectoryTypes, CartesianCircleWithAnOffsetStartNeedsAPosture) {
  const std::string yaml = R"(duration: 2.0
plant: {type: model, model: paper}
initial_state: {q_offset_from_desired: [0.01, 0.01, 0.01]}
trajectory:
  type: cartesian_circle
  center: [-0.43634, 0.0, -0.32]
  normal: [-1.0, 0.0, 0.0]
  radius: 0.2
  period: 10.0
controller: {type: pd_gravity, model: paper, K_p: [1, 1, 1], K_d: [1, 1, 1]}
)";
  EXPECT_NE(error_of(yaml, "c.yaml").find("needs trajectory.posture"), std::string::npos);
  const scenario::Scenario s =
      scenario::parse_scenario(yaml, "c.yaml", {{"trajectory.posture=[0, 0, 1.2]"}});
  const Vector q_d0 = scenario::compile(s)->trajectory()->sample(0.0).q;
  EXPECT_LE((s.q0 - q_d0).cwiseAbs().maxCoeff() - 0.01, 1e-15);
  EXPECT_EQ(error_of(yaml, "c.yaml",
                     {{"trajectory.posture=[0, 0, 1.2]"}, {"trajectory.tool_frame=tool0"}}),
            "--set trajectory.tool_frame=tool0: trajectory.tool_frame: 'tool0' is not a link of "
            "the controller's robot (the paper's model has only its tip: omit it)");
}

// The example configs, run as committed: within the paper's 0.05 rad after their settle time,
// no clamping. Measured (Release, this machine): pera_waypoints [3.2e-4, 8.7e-6, 1.7e-4] rad
// after 5 s, pera_csv [3.5e-4, 8.9e-6, 1.7e-4], pera_cartesian_circle [7.9e-7, 4.0e-6, 1.5e-4]
// after 20 s, pera_cartesian_waypoints [3.2e-4, 5.4e-6, 3.3e-4] after 4 s (docs/trajectories.md).
// The bound is the paper's band, not a regression bound.
TEST(TrajectoryTypes, ExampleConfigsTrackWithinThePapersBand) {
  for (const char* name :
       {"pera_waypoints", "pera_csv", "pera_cartesian_circle", "pera_cartesian_waypoints"}) {
    const scenario::Scenario s =
        scenario::load_scenario(kRepo + "/configs/examples/" + name + ".yaml");
    const sim::Result r = scenario::run_scenario(s);
    ASSERT_TRUE(r.status.completed) << name << ": " << r.status.message;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(r.metrics.max_abs_error_after_settle(i), 0.05) << name << " joint " << i + 1;
      EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0) << name;
    }
  }
}

}  // namespace
}  // namespace pera::tests
