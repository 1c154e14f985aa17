// Snapshot and frame files of a run folder: the names, count and size asked for, each written
// completely (no temporary file left), frames encoded on the second thread.
#include "pera/render/run_rendering.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "pera/render/render_error.hpp"
#include "pera/scenario/frame_sequence.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "render_test_support.hpp"

namespace pera::render {
namespace {

namespace fs = std::filesystem;

const char* const kScenario = R"(
duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10.0}
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
output:
  snapshots: {times: [0.5], final: true, views: [side], width: 320, height: 180}
)";

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The renderer takes plain data: the scenario only gives the settings here.
RunToDraw run_of(const scenario::Scenario& s, const fs::path& dir) {
  return {dir.string(), s.name, s.output.snapshots, PictureStyle{}};
}

TEST(RunRendering, SnapshotsAsTheScenarioAsks) {
  testing::forget_display();
  const fs::path dir = fs::path(PERA_TEST_OUTPUT_DIR) / "run_rendering_snapshots";
  fs::remove_all(dir);
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "test.yaml");
  const sim::RecordedTable table = testing::circle_recording(2.0, Eigen::Vector3d::Zero());
  const urdf::RobotDescription robot = urdf::RobotDescription::load(testing::pera_urdf());
  const RenderTiming t = render_snapshots(run_of(s, dir), table, robot,
                                          scenario::snapshot_requests(s.output.snapshots, 2.0));
  EXPECT_EQ(t.pictures, 2);
  EXPECT_EQ(files_in(dir / "snapshots"),
            (std::vector<std::string>{"side_final.png", "side_t0000.500.png"}));
  EXPECT_EQ(testing::png_size(dir / "snapshots" / "side_final.png"), std::make_pair(320u, 180u));
}

TEST(RunRendering, FramesAreNumberedAndComplete) {
  testing::forget_display();
  const fs::path dir = fs::path(PERA_TEST_OUTPUT_DIR) / "run_rendering_frames";
  fs::remove_all(dir);
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "test.yaml");
  const sim::RecordedTable table = testing::circle_recording(2.0, Eigen::Vector3d::Zero());
  const urdf::RobotDescription robot = urdf::RobotDescription::load(testing::pera_urdf());
  const RenderTiming t = render_frames(run_of(s, dir), table, robot, 5.0, "3d");
  // 0, 0.2, ..., 2.0 s: 11 frames.
  EXPECT_EQ(t.pictures, 11);
  const std::vector<std::string> names = files_in(dir / "frames");
  ASSERT_EQ(names.size(), 11u);
  EXPECT_EQ(names.front(), "frame_00000.png");
  EXPECT_EQ(names.back(), "frame_00010.png");
  for (const auto& n : names)
    EXPECT_EQ(testing::png_size(dir / "frames" / n), std::make_pair(320u, 180u));
  EXPECT_THROW(render_frames(run_of(s, dir), table, robot, 0.0, "3d"), std::invalid_argument);
}

// The renderer counts the frames itself and refuses more than kMaxFramesCeiling before writing
// anything (the count is a double until then: no out-of-range conversion for any times).
TEST(RunRendering, AFrameSequenceBeyondTheCeilingIsRefusedBeforeWriting) {
  testing::forget_display();
  const fs::path dir = fs::path(PERA_TEST_OUTPUT_DIR) / "run_rendering_ceiling";
  fs::remove_all(dir);
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "test.yaml");
  // Two rows, 1001 s apart: at 1000 frames a second, 1001001 frames.
  const sim::RecordedTable table =
      testing::circle_recording(1001.0, Eigen::Vector3d::Zero(), 1001.0);
  ASSERT_EQ(table.rows(), 2u);
  const urdf::RobotDescription robot = urdf::RobotDescription::load(testing::pera_urdf());
  try {
    render_frames(run_of(s, dir), table, robot, 1000.0, "3d");
    ADD_FAILURE() << "a sequence of 1001001 frames was started";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()),
              "a sequence of 1001001 frames: at most 1000000 are drawn at once");
  }
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_EQ(scenario::frame_count(0.0, 1001.0, 1000.0), 1001001.0);
  EXPECT_EQ(scenario::frame_count(0.0, 2.0, 5.0),
            11.0);  // 0, 0.2, ..., 2.0 (rounding keeps the last)
  EXPECT_EQ(scenario::frame_count(0.0, 1.9999, 5.0), 10.0);
}

}  // namespace
}  // namespace pera::render
