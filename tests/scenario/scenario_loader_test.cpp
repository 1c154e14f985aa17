// Scenario validation: every bad file under tests/scenarios/bad gives its expected one-line
// error (the file's first line, "# expect: ..."), and --set overrides are validated the same.
#include "pera/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "test_files.hpp"

namespace pera::tests {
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

std::string load_error(const std::string& file,
                       const std::vector<scenario::Override>& overrides = {}) {
  try {
    scenario::load_scenario(file, overrides);
  } catch (const scenario::ScenarioError& e) {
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
  const scenario::Scenario s = scenario::load_scenario(kPaper);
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
  const scenario::Scenario s = scenario::load_scenario(
      kPaper, {{"control_period=1e-4"}, {"controller.alpha=[10, 1.5, 5]"}, {"output.dir=x/y"}});
  EXPECT_EQ(s.control_period, 1e-4);
  EXPECT_EQ(s.periods(), 300000);
  EXPECT_EQ(s.output.decimation, 10);  // still 1 ms recording
  EXPECT_EQ(s.controller.gains.alpha(0), 10.0);
  EXPECT_EQ(s.output.dir, "x/y");
  EXPECT_NE(s.resolved_yaml.find("control_period: 1e-4"), std::string::npos) << s.resolved_yaml;
  // A section the file does not have is created.
  EXPECT_EQ(scenario::load_scenario(kPaper, {{"output.decimation=5"}}).output.decimation, 5);
  // Later overrides win.
  EXPECT_EQ(scenario::load_scenario(kPaper, {{"duration=40"}, {"duration=35"}}).duration, 35.0);
}

TEST(ScenarioLoader, BadOverridesNameTheKeyPath) {
  EXPECT_EQ(load_error(kPaper, {{"controller.alpha=[1,2]"}}),
            "--set controller.alpha=[1,2]: controller.alpha: expected a list of 3 numbers (one "
            "per joint), got 2");
  EXPECT_EQ(
      load_error(kPaper, {{"controller.alphx=1"}}),
      "--set controller.alphx=1: controller.alphx: unknown key (expected one of: type, "
      "model, urdf, parameters, gains, bandwidth, alpha, beta, K_I, K_c, R_c, x_c0, K_p, K_d, "
      "velocity_cutoff)");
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

// An override that creates a section is blamed for what is wrong with that section.
TEST(ScenarioLoader, OverrideThatCreatesASectionIsBlamed) {
  EXPECT_EQ(load_error(kPaper, {{"foo.bar=1"}}).rfind("--set foo.bar=1: foo: unknown key", 0), 0u)
      << load_error(kPaper, {{"foo.bar=1"}});
  EXPECT_EQ(load_error(kPaper, {{"budget.max_tick=1"}})
                .rfind("--set budget.max_tick=1: budget.max_tick: unknown key", 0),
            0u);
}

// The work budget names the key that makes the run too large: the one an override just changed,
// else duration; and a documented key raises a limit on purpose, up to a ceiling.
TEST(ScenarioLoader, WorkBudgetNamesTheKeyAndCanBeRaised) {
  EXPECT_EQ(load_error(kPaper, {{"duration=1e9"}}),
            "--set duration=1e9: duration: duration 1e+09 s at control_period 0.001 s is 1e+12 "
            "control ticks, more than budget.max_ticks (1e+08; raise it on purpose to run this)");
  EXPECT_EQ(load_error(kPaper, {{"control_period=1e-9"}})
                .rfind("--set control_period=1e-9: control_period: duration 30 s at control_period "
                       "1e-09 s is 3e+10 control ticks",
                       0),
            0u);
  // 3e5 ticks with a budget of 1e5: refused, naming the budget that was just lowered.
  EXPECT_EQ(load_error(kPaper, {{"control_period=1e-4"}, {"budget.max_ticks=1e5"}})
                .rfind("--set budget.max_ticks=1e5: budget.max_ticks: ", 0),
            0u);
  // 2e8 ticks: past the default budget, accepted once it is raised (recorded every 10 s, so
  // that the output budget holds too).
  const std::vector<scenario::Override> long_run = {
      {"duration=2e5"}, {"output.decimation=10000"}, {"output.snapshots=false"}};
  EXPECT_NE(load_error(kPaper, long_run).find("more than budget.max_ticks"), std::string::npos);
  std::vector<scenario::Override> raised = long_run;
  raised.push_back({"budget.max_ticks=1e9"});
  EXPECT_EQ(scenario::load_scenario(kPaper, raised).budget.max_ticks, 1e9);
  // Beyond the ceiling, no budget helps: the count would not fit its integer.
  EXPECT_EQ(load_error(kPaper, {{"budget.max_ticks=1e13"}}),
            "--set budget.max_ticks=1e13: budget.max_ticks: at most 1e+12 (not 1e13): beyond it "
            "the count does not fit the integers that hold it");
  EXPECT_NE(load_error(kPaper, {{"budget.max_output_bytes=0"}}).find("must be positive"),
            std::string::npos);
}

// A Cartesian path is counted in inverse-kinematics samples (one per 2.5 ms) before they are
// solved: the example's 8 s path is 3200.
TEST(ScenarioLoader, PathSampleBudgetIsCheckedBeforeInverseKinematics) {
  const std::string path =
      std::string(PERA_SOURCE_DIR) + "/configs/examples/pera_cartesian_waypoints.yaml";
  EXPECT_EQ(scenario::load_scenario(path).budget.max_path_samples, 4e5);
  EXPECT_NE(load_error(path, {{"budget.max_path_samples=1000"}})
                .find("budget.max_path_samples: a path of 8 s is 3200 inverse-kinematics samples "
                      "of 0.0025 s, more than budget.max_path_samples (1000; raise it on purpose"),
            std::string::npos);
  EXPECT_NO_THROW(scenario::load_scenario(path, {{"budget.max_path_samples=3200"}}));
  EXPECT_NE(load_error(path, {{"trajectory.times=[0, 3, 6, 2000]"}})
                .find("trajectory.times: a path of 2000 s is 800000 inverse-kinematics samples"),
            std::string::npos);
  EXPECT_NE(load_error(path, {{"budget.max_path_samples=1e6"}})
                .find("at most 400000 (not 1e6): the most a Cartesian path may have"),
            std::string::npos);
}

TEST(ScenarioLoader, PlantStepBudgetNamesTheStepKey) {
  EXPECT_EQ(load_error(kPaper, {{"plant.substep=1e-9"}}),
            "--set plant.substep=1e-9: plant.substep: a step of 1e-09 s gives 1e+06 RK4 steps per "
            "control period, more than budget.max_plant_steps_per_tick (10000; raise it on "
            "purpose to run this)");
  EXPECT_EQ(scenario::load_scenario(
                kPaper, {{"plant.substep=1e-7"}, {"budget.max_plant_steps_per_tick=1e5"}})
                .plant.substep,
            1e-7);
}

// The recording's size is bounded before the run: 1e8 rows of 32 values at 25 bytes each (80
// GB) are refused; recorded every 100 ticks the same run fits (800 MB).
TEST(ScenarioLoader, OutputBudgetBoundsTheRecording) {
  EXPECT_EQ(load_error(kPaper, {{"duration=1e5"}}),
            "--set duration=1e5: duration: trajectory.csv would take up to 80 GB (1e+08 rows of "
            "32 values), more than budget.max_output_bytes (10 GB): record less often "
            "(output.decimation) or raise the budget on purpose");
  EXPECT_EQ(scenario::load_scenario(kPaper, {{"duration=1e5"}, {"output.decimation=100"}}).duration,
            1e5);
  EXPECT_NE(load_error(kPaper, {{"budget.max_output_bytes=1e6"}})
                .find("--set budget.max_output_bytes=1e6: budget.max_output_bytes: "),
            std::string::npos);
}

// A scenario is read up to 1 MB: an endless file stops there, a file of exactly 1 MB loads.
TEST(ScenarioLoader, ReadsAtMostOneMegabyte) {
  EXPECT_EQ(load_error("/dev/zero"), "/dev/zero: is not a regular file");
  std::ifstream in(kPaper);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "#";
  text.resize(scenario::kMaxScenarioBytes - 1, 'x');
  text += "\n";  // a comment fills the file to exactly the limit
  const std::string path = ::testing::TempDir() + "one_megabyte.yaml";
  std::ofstream(path, std::ios::binary) << text;
  EXPECT_EQ(scenario::load_scenario(path).duration, 30.0);
  std::ofstream(path, std::ios::binary | std::ios::app) << "\n";
  EXPECT_EQ(load_error(path), path + ": larger than 1 MB: not a scenario file");
}

// output.video: a yes or no; its frames (the snapshots' size) need an even width and height,
// and at 30 fps a run of more than 3333.3 s is more than the 100000 frames of pera render's
// default budget.
TEST(ScenarioLoader, VideoNeedsEvenSizesAndFitsTheFrameBudget) {
  EXPECT_TRUE(scenario::load_scenario(kPaper, {{"output.video=true"}}).output.video);
  EXPECT_FALSE(scenario::load_scenario(kPaper).output.video);
  EXPECT_NE(load_error(kPaper, {{"output.video=3"}}).find("output.video"), std::string::npos);
  EXPECT_EQ(load_error(kPaper, {{"output.video=true"}, {"output.snapshots.height=161"}}),
            "--set output.snapshots.height=161: output.snapshots.height: output.snapshots.height "
            "is 161: output.video needs an even width and height (H.264 in yuv420p)");
  // An odd size without a video is a picture like any other.
  EXPECT_EQ(
      scenario::load_scenario(kPaper, {{"output.snapshots.height=161"}}).output.snapshots.height,
      161);
  // 3333 s at 30 fps: 99991 frames fit; 3334 s: 100021 do not.
  EXPECT_TRUE(
      scenario::load_scenario(kPaper, {{"output.video=true"}, {"duration=3333"}}).output.video);
  EXPECT_EQ(load_error(kPaper, {{"output.video=true"}, {"duration=3334"}}),
            "--set duration=3334: duration: a video of 3334 s at 30 fps is 100021 frames, more "
            "than 100000 (make it afterwards with pera render --video FPS --max-frames N)");
}

// Snapshots are counted before they are listed: every 0.01 s of 1e4 s from two views is 2e6.
TEST(ScenarioLoader, PictureBudgetCountsTheSnapshots) {
  EXPECT_EQ(load_error(kPaper, {{"duration=1e4"}, {"output.snapshots.every=0.01"}}),
            "--set output.snapshots.every=0.01: output.snapshots.every: asks for up to 2e+06 "
            "snapshots (about 1 s each), more than budget.max_pictures (1000; raise it on purpose "
            "to draw them)");
  // 30 s every 0.1 s: 301 times, two views and the final one: 604 pictures fit the budget.
  EXPECT_EQ(
      scenario::load_scenario(kPaper, {{"output.snapshots.every=0.1"}}).output.snapshots.every,
      0.1);
  EXPECT_NE(load_error(kPaper, {{"output.snapshots.every=0.1"}, {"budget.max_pictures=600"}})
                .find("asks for up to 604 snapshots"),
            std::string::npos);
}

// The baselines take their own gains and refuse the paper's (and the other way round).
TEST(ScenarioLoader, BaselineControllers) {
  const std::string pd =
      "controller={type: pd_gravity, model: paper, K_p: [1, 2, 3], K_d: [0.1, 0.2, 0.3]}";
  const scenario::Scenario s = scenario::load_scenario(kPaper, {{pd}});
  EXPECT_EQ(s.controller.law, scenario::LawKind::kPdGravity);
  EXPECT_EQ(s.controller.baseline.k_p(2), 3.0);
  EXPECT_TRUE(s.controller.is_baseline());
  EXPECT_NE(load_error(kPaper, {{"controller={type: pd_gravity, model: paper, K_p: [1, 2, 3], "
                                 "K_d: [0, 0, 0], alpha: [1, 1, 1]}"}})
                .find("controller.alpha: belongs to the paper's laws"),
            std::string::npos);
  EXPECT_NE(load_error(kPaper, {{"controller={type: pd_gravity_filtered, model: paper, "
                                 "K_p: [1, 2, 3], K_d: [0, 0, 0]}"}})
                .find("controller.velocity_cutoff: missing (required)"),
            std::string::npos);
  EXPECT_NE(load_error(kPaper, {{"controller.K_p=[1, 2, 3]"}})
                .find("controller.K_p: belongs to the baselines"),
            std::string::npos);
  EXPECT_NE(load_error(kPaper, {{"controller={type: computed_torque, model: paper, K_p: [1, 2], "
                                 "K_d: [1, 1, 1]}"}})
                .find("controller.K_p: expected a list of 3 numbers"),
            std::string::npos);
}

// Plant variations change the plant's robot only: the controller keeps the file's masses (it is
// the robustness question), even when both sections name one URDF.
TEST(ScenarioLoader, MassChangesReachThePlantOnly) {
  const std::string bullet = std::string(PERA_SOURCE_DIR) + "/configs/bullet_experiment.yaml";
  const scenario::Scenario s = scenario::load_scenario(
      bullet,
      {{"plant.payload={mass: 0.5, position: [0, 0, 0.01]}"}, {"plant.mass_scale=[1, 1, 2]"}});
  const auto plant_bodies = s.plant.model.description->chain_bodies();
  const scenario::Scenario nominal = scenario::load_scenario(bullet);
  const auto file_bodies = nominal.plant.model.description->chain_bodies();
  EXPECT_DOUBLE_EQ(plant_bodies[2].inertial.mass, 2.0 * file_bodies[2].inertial.mass + 0.5);
  EXPECT_DOUBLE_EQ(plant_bodies[1].inertial.mass, file_bodies[1].inertial.mass);
  EXPECT_EQ(s.plant.masses.payload->link, "");  // the default: the tip link
  const std::string urdf_controller =
      std::string(PERA_SOURCE_DIR) + "/configs/bullet_urdf_model.yaml";
  const scenario::Scenario u =
      scenario::load_scenario(urdf_controller, {{"plant.payload.mass=0.5"}});
  EXPECT_DOUBLE_EQ(u.controller.model.description->chain_bodies()[2].inertial.mass,
                   file_bodies[2].inertial.mass);
  EXPECT_DOUBLE_EQ(u.plant.model.description->chain_bodies()[2].inertial.mass,
                   file_bodies[2].inertial.mass + 0.5);
}

TEST(ScenarioLoader, BadMassChangesNameTheKey) {
  const std::string bullet = std::string(PERA_SOURCE_DIR) + "/configs/bullet_experiment.yaml";
  EXPECT_NE(load_error(bullet, {{"plant.payload={mass: 1, link: gripper}"}})
                .find("plant.payload.link: no link 'gripper' in the plant's URDF (its links: "
                      "base_link, shoulder_housing, upper_arm, forearm, tool0)"),
            std::string::npos);
  EXPECT_NE(load_error(bullet, {{"plant.payload={mass: 1, link: base_link}"}})
                .find("plant.payload.link: "),
            std::string::npos);
  EXPECT_NE(load_error(bullet, {{"plant.payload={link: tool0}"}})
                .find("plant.payload.mass: missing (required)"),
            std::string::npos);
  EXPECT_NE(load_error(bullet, {{"plant.payload={mass: 1, position: [0, 0]}"}})
                .find("plant.payload.position: "),
            std::string::npos);
  EXPECT_NE(load_error(bullet, {{"plant.mass_scale=[1, 1]"}})
                .find("plant.mass_scale: expected a list of 3 numbers (one per joint), got 2"),
            std::string::npos);
  EXPECT_NE(load_error(bullet, {{"plant.mass_scale=[1, 0, 1]"}})
                .find("plant.mass_scale[1]: must be positive"),
            std::string::npos);
  EXPECT_NE(load_error(kPaper, {{"plant.payload.mass=1"}})
                .find("plant.payload: needs a URDF plant (the paper's analytic model's masses are "
                      "plant.parameters)"),
            std::string::npos);
}
// Found by the fuzz target: the path of a URDF that is not found was echoed as written, so that
// a newline in plant.urdf made the error two lines and a 1 MB path a 1 MB message.
TEST(ScenarioLoader, AUrdfPathNotFoundIsEchoedEscapedAndCut) {
  const std::string file = std::string(PERA_SOURCE_DIR) + "/configs/bullet_urdf_model.yaml";
  const std::string e =
      load_error(file, {{"plant.urdf=\"no/such\\n\\e[31m" + std::string(1000, 'x') + ".urdf\""}});
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_LT(e.size(), 400u) << e;
  EXPECT_NE(e.find("plant.urdf: URDF file 'no/such\\x0a\\x1b[31mxxx"), std::string::npos) << e;
  EXPECT_NE(e.find("xxx...' not found"), std::string::npos) << e;
}

// Found by the fuzz target: yaml-cpp's syntax errors name the offending character, which was
// echoed as the input held it (a byte 0xf8 after a backslash: "unknown escape character: \xf8").
TEST(ScenarioLoader, YamlSyntaxErrorsAreEchoedEscaped) {
  std::string e;
  try {
    scenario::parse_scenario("duration: \"\\\xf8\"\n", "x.yaml");
  } catch (const scenario::ScenarioError& error) {
    e = error.what();
  }
  EXPECT_EQ(e.rfind("x.yaml:1:", 0), 0u) << e;  // the column is yaml-cpp's
  EXPECT_NE(e.find(": YAML syntax error: unknown escape character: \\xf8"), std::string::npos) << e;
  EXPECT_EQ(load_error(kPaper, {{"duration=\"\\\x01\""}}),
            "--set duration=\"\\\\\\x01\": duration: value is not valid YAML: unknown escape "
            "character: \\x01");
}

// Found by the fuzz target: the errors of a --set that cannot be applied echoed its key path as
// given, so that a newline or a byte 0xe9 in it went into the one-line message as it was.
TEST(ScenarioLoader, OverrideKeyPathsAreEchoedEscaped) {
  EXPECT_EQ(load_error(kPaper, {{"plant.\xe9=[1"}}),
            "--set plant.\\xe9=[1: plant.\\xe9: value is not valid YAML: end of sequence flow not "
            "found");
  EXPECT_EQ(load_error(kPaper, {{"output.\n.=1"}}),
            "--set output.\\x0a.=1: output.\\x0a.: empty key in the path");
  EXPECT_EQ(load_error(kPaper, {{"output.\x01="}}),
            "--set output.\\x01=: output.\\x01: expected a value after '='");
  EXPECT_EQ(load_error(kPaper, {{"name.\x7f=1"}}),
            "--set name.\\x7f=1: name: is not a mapping, cannot set a key inside it");
  // An unknown key such a --set brings is blamed on the --set, not on the file.
  EXPECT_EQ(load_error(kPaper, {{"output.\x01=1"}}),
            "--set output.\\x01=1: output.\\x01: unknown key (expected one of: dir, decimation, "
            "snapshots, figures, lyapunov, video, format, columns)");
}

// A number out of its range was echoed whole: 1000 digits made a 1000-character message.
TEST(ScenarioLoader, AnOutOfRangeNumberIsEchoedCut) {
  const std::string e = load_error(
      kPaper, {{"output.snapshots.camera_3d.azimuth_deg=400." + std::string(1000, '0')}});
  EXPECT_LT(e.size(), 300u) << e;
  EXPECT_NE(e.find("output.snapshots.camera_3d.azimuth_deg: must be in [-360, 360] (not 400.000"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("000...)"), std::string::npos) << e;
}

// Found reviewing the fuzz target's seeds: the keys of a second YAML document were never read (two
// scenario files concatenated loaded as the first), and a syntax error in it went unseen.
TEST(ScenarioLoader, ASecondYamlDocumentIsAnError) {
  const std::string paper = testing::slurp(kPaper);
  const auto error = [](const std::string& text) {
    try {
      scenario::parse_scenario(text, "x.yaml");
    } catch (const scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const auto lines = std::count(paper.begin(), paper.end(), '\n');
  EXPECT_EQ(error(paper + "---\nduration: 5.0\n"),
            "x.yaml:" + std::to_string(lines + 1) +  // the '---' line
                ":1: a second YAML document (after '---'): a scenario is one document");
  EXPECT_EQ(error(paper + "---\nduration: [\n").rfind("x.yaml:", 0), 0u);
  EXPECT_NE(error(paper + "---\nduration: [\n").find("YAML syntax error"), std::string::npos);
  // A document end marker alone is not a second document; the paper's scenario still loads.
  EXPECT_EQ(error(paper + "...\n"), "(no error)");
  EXPECT_EQ(error("---\n" + paper), "(no error)");
}

// Found by the fuzz target: yaml-cpp 0.7's LoadAll, which the first version of the check above
// used, never returns on these four bytes (it adds an empty document at each turn, without
// bound). Run in a child, so that a loop ends the child and fails the test instead of hanging
// it: SIGALRM after 10 s (a parse takes microseconds) and, outside AddressSanitizer (whose
// shadow memory needs the address space), at most 2 GB of memory.
TEST(ScenarioLoader, ATextOnWhichYamlCppLoopsIsRefused) {
  const pid_t pid = fork();
  if (pid == 0) {
    alarm(10);
#ifndef __SANITIZE_ADDRESS__
    const rlimit two_gb{rlim_t{2} << 30, rlim_t{2} << 30};
    setrlimit(RLIMIT_AS, &two_gb);
#endif
    try {
      scenario::parse_scenario(",#\xe7\xff", "x.yaml");
    } catch (const scenario::ScenarioError& e) {
      _exit(std::string(e.what()) == "x.yaml: empty scenario (expected a mapping of keys to values)"
                ? 0
                : 1);
    } catch (...) {
      _exit(2);
    }
    _exit(3);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  EXPECT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: another message, 2: another exception, 3: accepted";
}

// The peak resident memory [kB] of a child process that loads the paper's scenario with
// `overrides`, which must refuse it (a ScenarioError). A child, so that the peak is this load's.
long peak_kb_of_refused_load(const std::vector<scenario::Override>& overrides) {
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      scenario::load_scenario(kPaper, overrides);
    } catch (const scenario::ScenarioError&) {
      _exit(0);
    } catch (...) {
      _exit(2);
    }
    _exit(1);
  }
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0) {
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  return usage.ru_maxrss;
}

// Found by the fuzz target (a seed timed out): the loader computed the scenario's cost, the rows
// kept for the snapshots included, before it checked the snapshot count against
// budget.max_pictures, and counting those rows lists every snapshot. Every 0.1 s over 1e5 s
// listed 2e6 of them (~300 MB) only to refuse them; every 0.01 s, 3 GB and a minute. Both loads
// below are refused by the count alone, so their peaks differ by the noise of the allocator, not
// by a list: 32 MB is a tenth of what the list of the larger one takes.
TEST(ScenarioLoader, SnapshotsAreCountedBeforeAnyListOfThemIsMade) {
  const std::vector<scenario::Override> few = {
      {"control_period=0.01"}, {"duration=1e5"}, {"output.snapshots.every=100"}};
  const std::vector<scenario::Override> many = {
      {"control_period=0.01"}, {"duration=1e5"}, {"output.snapshots.every=0.1"}};
  EXPECT_NE(load_error(kPaper, few).find("asks for up to 2004 snapshots"), std::string::npos)
      << load_error(kPaper, few);
  EXPECT_NE(load_error(kPaper, many).find("asks for up to 2e+06 snapshots"), std::string::npos)
      << load_error(kPaper, many);
  const long few_kb = peak_kb_of_refused_load(few);
  const long many_kb = peak_kb_of_refused_load(many);
  EXPECT_LT(many_kb - few_kb, 32 * 1024) << few_kb << " kB vs " << many_kb << " kB";
}

TEST(ScenarioLoader, MissingFileIsAnError) {
  EXPECT_EQ(load_error("no/such/file.yaml"), "no/such/file.yaml: cannot open the scenario file");
}

// The resolve stage's hook (what the fuzz target uses so that no fuzzed path is opened): given a
// UrdfReader, the loader asks it for every URDF, with the path as written and the scenario's name,
// and opens nothing itself; nullptr is the usual "not found", a DescriptionError the key's error.
TEST(ScenarioLoader, AUrdfReaderIsAskedForEveryUrdfAndNothingIsOpened) {
  const std::string text =
      testing::slurp(std::string(PERA_SOURCE_DIR) + "/configs/bullet_urdf_model.yaml");
  const auto pera = std::make_shared<const urdf::RobotDescription>(
      urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"));
  std::vector<std::pair<std::string, std::string>> asked;
  const scenario::UrdfReader give_pera = [&](const std::string& written,
                                             const std::string& source) {
    asked.emplace_back(written, source);
    return pera;
  };
  // A source name under which the default lookup would find no URDF next to the scenario: the
  // reader is the only way the description gets in.
  const scenario::Scenario s =
      scenario::parse_scenario(text, "/no/such/folder/x.yaml", {}, give_pera);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"assets/pera/pera.urdf", "/no/such/folder/x.yaml"},
      {"assets/pera/pera.urdf", "/no/such/folder/x.yaml"}};
  EXPECT_EQ(asked, expected);
  EXPECT_EQ(s.plant.model.description, pera);
  EXPECT_EQ(s.controller.model.description, pera);
  EXPECT_EQ(s.plant.model.urdf, pera->source());

  const scenario::UrdfReader none = [](const std::string&, const std::string&) {
    return std::shared_ptr<const urdf::RobotDescription>();
  };
  try {
    scenario::parse_scenario(text, "x.yaml", {}, none);
    ADD_FAILURE() << "a URDF the reader does not have was accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.yaml:11:9: plant.urdf: URDF file 'assets/pera/pera.urdf' not found (looked next "
              "to the scenario, in its parent folders and in the working directory)");
  }
  const scenario::UrdfReader broken =
      [](const std::string&, const std::string&) -> std::shared_ptr<const urdf::RobotDescription> {
    throw urdf::DescriptionError("robot.urdf: cannot parse the URDF");
  };
  try {
    scenario::parse_scenario(text, "x.yaml", {}, broken);
    ADD_FAILURE() << "a URDF the reader cannot read was accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "x.yaml:11:9: plant.urdf: robot.urdf: cannot parse the URDF");
  }
}

}  // namespace
}  // namespace pera::tests
