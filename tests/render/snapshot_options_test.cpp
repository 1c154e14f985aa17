// output.snapshots and output.figures in a scenario: defaults, strict validation (unknown keys,
// bad views and sizes are errors that name the key), and the schedule of pictures they give.
#include <gtest/gtest.h>

#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/snapshot_requests.hpp"

namespace pera::render {
namespace {

const char* const kBase = R"(
duration: 30.0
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
)";

scenario::Scenario parse(const std::vector<std::string>& sets = {}) {
  std::vector<scenario::Override> o;
  for (const auto& s : sets) o.push_back({s});
  return scenario::parse_scenario(kBase, "test.yaml", o);
}

std::string error_of(const std::vector<std::string>& sets) {
  try {
    parse(sets);
  } catch (const scenario::ScenarioError& e) {
    return e.key_path() + ": " + e.detail();
  }
  return "no error";
}

TEST(SnapshotOptions, DefaultIsAFinal3dAndSideSnapshotAndFigures) {
  const scenario::Scenario s = parse();
  EXPECT_TRUE(s.output.snapshots.final);
  EXPECT_EQ(s.output.snapshots.views, (std::vector<std::string>{"3d", "side"}));
  EXPECT_EQ(s.output.snapshots.width, 1280);
  EXPECT_EQ(s.output.snapshots.height, 720);
  EXPECT_TRUE(s.output.figures);
  const auto requests = scenario::snapshot_requests(s.output.snapshots, 30.0);
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(requests[0].file, "3d_final.png");
  EXPECT_EQ(requests[1].file, "side_final.png");
  EXPECT_EQ(requests[1].time, 30.0);
}

TEST(SnapshotOptions, TimesAndEveryGiveOneSnapshotPerTimeAndView) {
  const scenario::Scenario s =
      parse({"output.snapshots.times=[12.5, 5]", "output.snapshots.every=10",
             "output.snapshots.final=false", "output.snapshots.views=[side]"});
  const auto requests = scenario::snapshot_requests(s.output.snapshots, 30.0);
  std::vector<std::string> files;
  for (const auto& r : requests) files.push_back(r.file);
  // 0, 5, 10, 12.5, 20, 30: sorted, and 5 s from `times` not repeated by `every`.
  EXPECT_EQ(files, (std::vector<std::string>{"side_t0000.000.png", "side_t0005.000.png",
                                             "side_t0010.000.png", "side_t0012.500.png",
                                             "side_t0020.000.png", "side_t0030.000.png"}));
  // A run that stopped at 11 s has no picture after it.
  EXPECT_EQ(scenario::snapshot_requests(s.output.snapshots, 11.0).size(), 3u);
}

TEST(SnapshotOptions, CameraKeysAreRead) {
  const scenario::Scenario s =
      parse({"output.snapshots.camera_3d={azimuth_deg: -150, distance: 2.5, target: [0, 0, -0.4]}",
             "output.snapshots.camera_side.height=1.2", "output.snapshots.width=640",
             "output.figures=false"});
  EXPECT_EQ(s.output.snapshots.camera_3d.azimuth_deg, -150.0);
  EXPECT_EQ(*s.output.snapshots.camera_3d.distance, 2.5);
  EXPECT_EQ(s.output.snapshots.camera_3d.target->z(), -0.4);
  EXPECT_FALSE(s.output.snapshots.camera_3d.fov_deg != 35.0);
  EXPECT_EQ(*s.output.snapshots.camera_side.height, 1.2);
  EXPECT_FALSE(s.output.snapshots.camera_side.target.has_value());
  EXPECT_FALSE(s.output.snapshots.camera_side.direction.has_value());
  const scenario::Scenario d = parse({"output.snapshots.camera_side.direction=[0, -1, 0]"});
  EXPECT_EQ(*d.output.snapshots.camera_side.direction, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(s.output.snapshots.width, 640);
  EXPECT_FALSE(s.output.figures);
}

TEST(SnapshotOptions, InvalidKeysNameThePath) {
  EXPECT_NE(error_of({"output.snapshots.view=[3d]"}).find("output.snapshots.view: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.views=[top]"})
                .find("output.snapshots.views[0]: unknown value 'top'"),
            std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.views=[3d, 3d]"}).find("listed twice"), std::string::npos);
  EXPECT_NE(
      error_of({"output.snapshots.width=8"}).find("output.snapshots.width: must be in 16..8192"),
      std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.times=[40]"})
                .find("output.snapshots.times[0]: must be in [0, 30]"),
            std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.final=yes"}).find("expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.camera_3d.elevation_deg=90"}).find("must be in [-85, 85]"),
            std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.camera_side.direction=[0, 0, 0]"})
                .find("output.snapshots.camera_side.direction: must not be the zero vector"),
            std::string::npos);
  EXPECT_NE(error_of({"output.snapshots.camera_side.distance=3"}).find("unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace pera::render
