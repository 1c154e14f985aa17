// parse_variation (scenario_loader.hpp): a scenario's text parsed again with more overrides, as
// Python's Scenario.with_overrides does, takes the files its earlier spec read from that spec
// instead of reading them again, and reads a file the overrides name anew.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pera/scenario/scenario_loader.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PERA_SOURCE_DIR;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(ScenarioVariation, IsTheSpecOfAllTheOverridesWithTheEarlierUrdf) {
  const std::string path = kSource + "/configs/bullet_urdf_model.yaml";
  const std::string text = testing::slurp(path);
  const scenario::Scenario base =
      scenario::parse_spec(text, path, {{"duration=1"}, {"metrics.settle_time=0.5"}});
  const scenario::Scenario varied = scenario::parse_variation(
      text, path, {{"duration=1"}, {"metrics.settle_time=0.5"}, {"controller.beta=[50,35,35]"}},
      base);
  const scenario::Scenario direct = scenario::parse_spec(
      text, path, {{"duration=1"}, {"metrics.settle_time=0.5"}, {"controller.beta=[50,35,35]"}});
  EXPECT_EQ(varied.resolved_yaml, direct.resolved_yaml);
  EXPECT_DOUBLE_EQ(varied.controller.gains.beta(1), 35.0);
  // The same description object: the URDF was not read and parsed again.
  ASSERT_TRUE(base.plant.model.description);
  EXPECT_EQ(varied.plant.model.description, base.plant.model.description);
  EXPECT_EQ(varied.controller.model.description, base.controller.model.description);
  EXPECT_NE(direct.plant.model.description, base.plant.model.description);

  // Another file named by the overrides is read (a copy of the URDF, at another path).
  const fs::path dir = testing::scratch("scenario_variation", "other_urdf");
  fs::create_directories(dir);
  // The whole folder: the URDF names its meshes relative to itself.
  fs::copy(kSource + "/assets/pera", dir, fs::copy_options::recursive);
  fs::rename(dir / "pera.urdf", dir / "copy.urdf");
  const scenario::Scenario other =
      scenario::parse_variation(text, path, {{"plant.urdf=" + (dir / "copy.urdf").string()}}, base);
  EXPECT_NE(other.plant.model.description, base.plant.model.description);
  EXPECT_EQ(other.plant.model.urdf, (dir / "copy.urdf").string());
}

// The plant's masses changed (plant.mass_scale, plant.payload): the variation's plant gets them
// once, from the file's description, not again on top of its earlier spec's changed copy (the
// controller here is the paper model, so nothing else names the file).
TEST(ScenarioVariation, ChangesThePlantsMassesOnceFromTheFile) {
  const std::string path = kSource + "/configs/bullet_experiment.yaml";
  const std::string text = testing::slurp(path);
  const std::vector<scenario::Override> masses = {{"plant.mass_scale=[1.2, 1.2, 1.2]"},
                                                  {"plant.payload.mass=0.2"}};
  const scenario::Scenario base = scenario::parse_spec(text, path, masses);
  auto more = masses;
  more.push_back({"controller.beta=[50,35,35]"});
  const scenario::Scenario varied = scenario::parse_variation(text, path, more, base);
  const scenario::Scenario direct = scenario::parse_spec(text, path, more);
  const auto& v = varied.plant.model.description->links();
  const auto& d = direct.plant.model.description->links();
  ASSERT_EQ(v.size(), d.size());
  double total = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_EQ(v[i].inertial.has_value(), d[i].inertial.has_value()) << v[i].name;
    if (!v[i].inertial) continue;
    EXPECT_EQ(v[i].inertial->mass, d[i].inertial->mass) << v[i].name;  // the same arithmetic
    total += v[i].inertial->mass;
  }
  EXPECT_GT(total, 0.0);
  // Back to the file's masses: none of the earlier changes remain.
  const scenario::Scenario plain = scenario::parse_variation(text, path, {}, base);
  const scenario::Scenario file = scenario::parse_spec(text, path);
  const auto& f = file.plant.model.description->links();
  const auto& p = plain.plant.model.description->links();
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i].inertial) {
      EXPECT_EQ(p[i].inertial->mass, f[i].inertial->mass) << f[i].name;
    }
  }
}

TEST(ScenarioVariation, KeepsTheCsvRowsItsEarlierSpecRead) {
  const fs::path dir = testing::scratch("scenario_variation", "csv");
  fs::create_directories(dir);
  const std::string yaml = testing::slurp(kSource + "/configs/examples/pera_csv.yaml");
  write(dir / "pera_csv.yaml", yaml);
  write(dir / "pera_csv.csv",
        "t_s,shoulder_pitch,shoulder_yaw,elbow_pitch\n0,0,0,0.5\n2.5,0.2,-0.2,0.9\n");
  const std::string path = (dir / "pera_csv.yaml").string();
  const scenario::Scenario base = scenario::parse_spec(yaml, path);
  ASSERT_EQ(base.trajectory.waypoints.size(), 2u);
  // The file changes after the load: a variation keeps what was read, a new load reads it.
  write(dir / "pera_csv.csv",
        "t_s,shoulder_pitch,shoulder_yaw,elbow_pitch\n0,0,0,0.5\n2,0.3,0.3,0.3\n4,0,0,0.5\n");
  const scenario::Scenario varied =
      scenario::parse_variation(yaml, path, {{"controller.alpha=[10,1.6,5.5]"}}, base);
  ASSERT_EQ(varied.trajectory.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(varied.trajectory.times[1], 2.5);
  EXPECT_DOUBLE_EQ(varied.trajectory.waypoints[1](2), 0.9);
  EXPECT_DOUBLE_EQ(varied.controller.gains.alpha(0), 10.0);
  EXPECT_EQ(scenario::parse_spec(yaml, path).trajectory.waypoints.size(), 3u);
}

}  // namespace
}  // namespace pera::tests
