// Scenario validation: every bad file under tests/scenarios/bad gives its expected one-line
// error (the file's first line, "# expect: ..."), and --set overrides are validated the same.
#include "pera/app/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace pera::app {
namespace {

namespace fs = std::filesystem;

const std::string kBadDir = std::string(PERA_SOURCE_DIR) + "/tests/scenarios/bad";
const std::string kPaper = std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml";

std::vector<std::string> bad_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kBadDir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string expected_error(const std::string& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  EXPECT_EQ(first.rfind(tag, 0), 0u) << file << " has no '# expect:' first line";
  return first.substr(tag.size());
}

std::string load_error(const std::string& file, const std::vector<Override>& overrides = {}) {
  try {
    load_scenario(file, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioLoader, AtLeastFifteenKindsOfBadFiles) { EXPECT_GE(bad_files().size(), 15u); }

TEST(ScenarioLoader, EachBadFileGivesItsExpectedOneLineError) {
  for (const auto& file : bad_files()) {
    const std::string expected = expected_error(file);
    const std::string got = load_error(file);
    EXPECT_NE(got.find(expected), std::string::npos)
        << file << "\n  expected: " << expected << "\n  got:      " << got;
    EXPECT_EQ(got.find('\n'), std::string::npos) << "not one line: " << got;
  }
}

TEST(ScenarioLoader, PaperScenarioLoadsWithItsValues) {
  const Scenario s = load_scenario(kPaper);
  EXPECT_EQ(s.name, "paper_simulation");
  EXPECT_EQ(s.duration, 30.0);
  EXPECT_EQ(s.control_period, 1e-3);
  EXPECT_EQ(s.periods(), 30000);
  EXPECT_EQ(s.output.decimation, 1);  // 1 ms recording at 1 kHz
  EXPECT_EQ(s.controller.gains.alpha(1), 1.7);
  EXPECT_EQ(s.controller.gains.r_c(2), 0.5);
  EXPECT_EQ(s.torque_limits(2), 7.72);
  EXPECT_EQ(s.settle_time, 20.0);
}

TEST(ScenarioLoader, OverridesReachTheScenario) {
  const Scenario s = load_scenario(
      kPaper, {{"control_period=1e-4"}, {"controller.alpha=[10, 1.5, 5]"}, {"output.dir=x/y"}});
  EXPECT_EQ(s.control_period, 1e-4);
  EXPECT_EQ(s.periods(), 300000);
  EXPECT_EQ(s.output.decimation, 10);  // still 1 ms recording
  EXPECT_EQ(s.controller.gains.alpha(0), 10.0);
  EXPECT_EQ(s.output.dir, "x/y");
  EXPECT_NE(s.resolved_yaml.find("control_period: 1e-4"), std::string::npos) << s.resolved_yaml;
  // A section the file does not have is created.
  EXPECT_EQ(load_scenario(kPaper, {{"output.decimation=5"}}).output.decimation, 5);
  // Later overrides win.
  EXPECT_EQ(load_scenario(kPaper, {{"duration=40"}, {"duration=35"}}).duration, 35.0);
}

TEST(ScenarioLoader, BadOverridesNameTheKeyPath) {
  EXPECT_EQ(load_error(kPaper, {{"controller.alpha=[1,2]"}}),
            "--set controller.alpha=[1,2]: controller.alpha: expected a list of 3 numbers (one "
            "per joint), got 2");
  EXPECT_EQ(load_error(kPaper, {{"controller.alphx=1"}}),
            "--set controller.alphx=1: controller.alphx: unknown key (expected one of: type, "
            "model, urdf, parameters, alpha, beta, K_I, K_c, R_c, x_c0)");
  EXPECT_EQ(load_error(kPaper, {{"control_period=-1"}}),
            "--set control_period=-1: control_period: must be positive (not -1)");
  EXPECT_EQ(load_error(kPaper, {{"duration"}}), "--set duration: expected key.path=value");
  EXPECT_EQ(load_error(kPaper, {{"plant.type.x=1"}}),
            "--set plant.type.x=1: plant.type: is not a mapping, cannot set a key inside it");
  EXPECT_EQ(load_error(kPaper, {{"controller.beta=[1, 2"}})
                .rfind("--set controller.beta=[1, 2: controller.beta: value is not valid YAML", 0),
            0u);
  // An error in the file, not in the override, still points into the file.
  const std::string e = load_error(kPaper, {{"duration=10"}});
  EXPECT_NE(e.find("paper_simulation.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("metrics.settle_time: must be in [0, duration)"), std::string::npos) << e;
}

// Values and keys are echoed escaped and cut: a message stays one short line of plain text
// whatever the input holds (newlines, escape sequences, non-ASCII bytes, a 10 MB value).
TEST(ScenarioLoader, MessagesEscapeAndCutWhatTheInputHolds) {
  const std::string esc = load_error(kPaper, {{"control_period=\"fast\\e[31m\\nred\""}});
  EXPECT_NE(esc.find("expected a number, got 'fast\\x1b[31m\\x0ared'"), std::string::npos) << esc;
  const std::string utf8 = load_error(kPaper, {{"plant.type=\"mod\u00e9l\""}});
  EXPECT_NE(utf8.find("unknown value 'mod\\xc3\\xa9l'"), std::string::npos) << utf8;
  const std::string key = load_error(kPaper, {{"plant.\"ty\\npe\"=model"}});
  EXPECT_EQ(key.find('\n'), std::string::npos) << key;
  const std::string huge = load_error(kPaper, {{"control_period=" + std::string(10'000'000, 'x')}});
  EXPECT_LT(huge.size(), 400u);
  EXPECT_NE(huge.find("xxx...'"), std::string::npos) << huge.substr(0, 400);
  // A folder is not a scenario.
  EXPECT_EQ(load_error(std::string(PERA_SOURCE_DIR) + "/configs"),
            std::string(PERA_SOURCE_DIR) + "/configs: is a folder, not a scenario file");
}

TEST(ScenarioLoader, MissingFileIsAnError) {
  EXPECT_EQ(load_error("no/such/file.yaml"), "no/such/file.yaml: cannot open the scenario file");
}

}  // namespace
}  // namespace pera::app
