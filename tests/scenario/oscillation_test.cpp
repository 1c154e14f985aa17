// Limit cycles named (docs/loop_analysis.md): the paper's experiment on the simulated PERA
// (configs/bullet_experiment.yaml) limit-cycles on joint 1 at 27.8 Hz, measured independently
// when the issue was filed (from the recorded error, by counting its zero crossings over the
// last 20 s); the paper's simulation tracks without any oscillation. And a run that fails its
// purpose says so, its exit code unchanged.
#include <gtest/gtest.h>

#include <string>

#include "pera/io/run_purpose.hpp"
#include "pera/io/run_summary.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

TEST(Oscillation, TheExperimentLimitCyclesOnJointOneAt27Hz) {
  const auto setup = scenario::load_setup(kConfigs + "bullet_experiment.yaml");
  const sim::Result r = scenario::run_scenario(*setup);
  ASSERT_TRUE(r.status.completed);
  ASSERT_EQ(r.metrics.oscillation.size(), 3u);
  const sim::JointOscillation& j1 = r.metrics.oscillation[0];
  // +-1 Hz: the figure is 27.8 Hz; the spectrum's bins are 0.12 Hz wide.
  EXPECT_NEAR(j1.frequency, 27.8, 1.0);
  EXPECT_TRUE(io::oscillating_joints(setup->scenario(), r.metrics)[0])
      << "share " << j1.share << ", amplitude " << j1.amplitude;
  // The chatter: the command's sign flips at about twice the cycle's frequency, or less (the
  // cycle is bursty), never at the 500 flips a second of a tick-to-tick dither.
  EXPECT_GT(r.metrics.sign_flips_per_second(0), 1.0);
  EXPECT_LT(r.metrics.sign_flips_per_second(0), 2.0 * 27.8 + 5.0);
  // The run's printed summary says so.
  bool named = false;
  for (const std::string& w : io::run_purpose(setup->scenario(), r).warnings) {
    named = named || w.find("joint 1 oscillates at") != std::string::npos;
  }
  EXPECT_TRUE(named);
}

TEST(Oscillation, ThePaperSimulationDoesNotOscillate) {
  const auto setup = scenario::load_setup(kConfigs + "paper_simulation.yaml");
  const sim::Result r = scenario::run_scenario(*setup);
  ASSERT_TRUE(r.status.completed);
  ASSERT_EQ(r.metrics.oscillation.size(), 3u);
  const std::vector<bool> oscillating = io::oscillating_joints(setup->scenario(), r.metrics);
  for (std::size_t i = 0; i < 3; ++i) {
    const sim::JointOscillation& o = r.metrics.oscillation[i];
    EXPECT_FALSE(oscillating[i]) << "share " << o.share << " at " << o.frequency << " Hz";
  }
  const io::RunPurpose p = io::run_purpose(setup->scenario(), r);
  EXPECT_TRUE(p.met);
  EXPECT_TRUE(p.warnings.empty());
}

// A threshold below the error the paper's simulation reaches: the run fails its purpose, and
// its summary marks it (the Lyapunov bound is not crossed: the error is small).
TEST(RunPurpose, AnErrorAboveTheThresholdIsMarked) {
  const auto setup =
      scenario::load_setup(kConfigs + "paper_simulation.yaml", {{"metrics.error_threshold=1e-7"}});
  const sim::Result r = scenario::run_scenario(*setup);
  const io::RunPurpose p = io::run_purpose(setup->scenario(), r);
  EXPECT_FALSE(p.met);
  ASSERT_EQ(p.error_above_threshold.size(), 3u);
  ASSERT_FALSE(p.warnings.empty());
  EXPECT_NE(p.warnings.front().find("exceeds metrics.error_threshold"), std::string::npos);
  const std::string yaml = io::format_summary_yaml(io::run_summary(setup->scenario(), r));
  EXPECT_NE(yaml.find("purpose:\n  met: false\n"), std::string::npos) << yaml;
}

// The divergent case: the experiment without friction drifts on joint 2 (0.6 rad by
// 30 s): both marks.
TEST(RunPurpose, TheFrictionlessExperimentFailsItsPurpose) {
  const auto setup = scenario::load_setup(
      kConfigs + "bullet_experiment.yaml",
      {{"plant.friction.viscous=[0, 0, 0]"}, {"plant.friction.coulomb=[0, 0, 0]"}});
  const sim::Result r = scenario::run_scenario(*setup);
  const io::RunPurpose p = io::run_purpose(setup->scenario(), r);
  EXPECT_FALSE(p.met);
  ASSERT_EQ(p.error_above_threshold.size(), 3u);
  EXPECT_TRUE(p.error_above_threshold[1]);
  ASSERT_TRUE(p.lyapunov_above_bound);
  EXPECT_TRUE(*p.lyapunov_above_bound);
}

}  // namespace
}  // namespace pera::tests
