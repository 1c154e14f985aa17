// `controller.gains: auto` in scenarios (the design itself is tested against its polynomial in
// tests/controller/joint_loop_stability_test.cpp): what the loader fills in and keeps, its errors,
// that the designed gains track on the paper's model and on the physical arm, and what `pera
// check` warns of.
#include <gtest/gtest.h>

#include <string>

#include "pera/cli/gain_check.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";
const std::string kAutoPaper = "controller={type: saturated, model: paper, gains: auto}";

std::string load_error(const std::string& file, const std::vector<scenario::Override>& overrides) {
  try {
    scenario::load_scenario(file, overrides);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines) {
    if (l.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(AutoGains, FillWhatTheFileDoesNotGive) {
  const scenario::Scenario a =
      scenario::load_scenario(kConfigs + "paper_simulation.yaml", {{kAutoPaper}});
  ASSERT_TRUE(a.controller.starting_gains);
  const control::PassivityGains& design = a.controller.starting_gains->gains;
  EXPECT_EQ(a.controller.gains.alpha, design.alpha);
  EXPECT_EQ(a.controller.gains.r_c, design.r_c);
  // Given keys stay; beta keeps the design's stiffness alpha beta for a given alpha.
  const scenario::Scenario b = scenario::load_scenario(
      kConfigs + "paper_simulation.yaml",
      {{kAutoPaper}, {"controller.alpha=[4, 1, 2]"}, {"controller.K_c=[1, 2, 3]"}});
  EXPECT_EQ(b.controller.gains.alpha, (Vector(3) << 4, 1, 2).finished());
  EXPECT_EQ(b.controller.gains.k_c, (Vector(3) << 1, 2, 3).finished());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.controller.gains.alpha(i) * b.controller.gains.beta(i),
                design.alpha(i) * design.beta(i), 1e-12 * design.alpha(i) * design.beta(i));
  }
  EXPECT_EQ(b.controller.gains.r_c, design.r_c);
  // A bandwidth given: the design's first joint is at it (the paper's M_11 range carries 20 rad/s
  // at 1 kHz).
  const scenario::Scenario c = scenario::load_scenario(kConfigs + "paper_simulation.yaml",
                                                       {{kAutoPaper}, {"controller.bandwidth=20"}});
  EXPECT_DOUBLE_EQ(c.controller.starting_gains->bandwidth(0), 20.0);
}

TEST(AutoGains, ErrorsNameTheKey) {
  const std::string paper = kConfigs + "paper_simulation.yaml";
  EXPECT_NE(load_error(paper, {{"controller={type: saturated, model: paper, gains: manual}"}})
                .find("controller.gains: unknown value 'manual' (expected one of: auto)"),
            std::string::npos);
  EXPECT_NE(load_error(paper, {{"controller.bandwidth=10"}})
                .find("controller.bandwidth: belongs to controller.gains: auto"),
            std::string::npos);
  EXPECT_NE(load_error(paper, {{"controller={type: unsaturated, model: paper, gains: auto}"}})
                .find("controller.gains: 'auto' designs the saturated law's gains"),
            std::string::npos);
  EXPECT_NE(load_error(paper, {{kAutoPaper}, {"controller.bandwidth=-1"}})
                .find("controller.bandwidth: must be positive"),
            std::string::npos);
  // Joint 1's gravity on the circle reaches 1.43 N m: a 1 N m limit leaves nothing.
  EXPECT_NE(load_error(paper, {{kAutoPaper}, {"torque_limits=[1, 3.32, 7.72]"}})
                .find("controller.gains: joint 1 has no torque left for feedback"),
            std::string::npos);
  // Without gains: auto the gains stay required.
  EXPECT_NE(load_error(paper, {{"controller={type: saturated, model: paper, beta: [1, 1, 1], "
                                "K_c: [1, 1, 1], R_c: [1, 1, 1]}"}})
                .find("controller.alpha: missing (required)"),
            std::string::npos);
}

// The paper's simulation with the designed gains instead of the paper's: max |error| after 20 s
// measured [5.1e-8, 6.4e-8, 2.7e-6] rad (the paper's gains: [2.3e-6, 1.5e-4, 1.8e-4]); bounds
// 3x those, so that a design that loses its damping fails long before the 0.05 rad bound.
TEST(AutoGains, TrackThePaperCircle) {
  const scenario::Scenario s =
      scenario::load_scenario(kConfigs + "paper_simulation.yaml", {{kAutoPaper}});
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const double bound[] = {1.5e-7, 2e-7, 8e-6};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(r.metrics.max_abs_error_after_settle(i), bound[i]) << "joint " << i + 1;
    EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
  }
}

// configs/bullet_auto_gains.yaml: the physical arm (Bullet, friction, 16-bit encoders, a blend
// from rest) with the URDF's model and designed gains. Max |error| after 10 s measured
// [9.0e-5, 1.65e-3, 1.79e-3] rad, largest command 0.22 of a limit; bounds 3x the errors.
TEST(AutoGains, TrackOnThePhysicalArm) {
  const scenario::Scenario s = scenario::load_scenario(kConfigs + "bullet_auto_gains.yaml");
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const double bound[] = {2.7e-4, 5e-3, 5.4e-3};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(r.metrics.max_abs_error_after_settle(i), bound[i]) << "joint " << i + 1;
    EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
  }
}

// pera check: the experiment gains' loops on joints 1 and 2 grow when linearised (x_c barely
// damps them; the plant's friction and tanh keep the run bounded), the designed ones do not, and
// the designed gains are certified everywhere.
TEST(AutoGains, CheckWarnsOfUndampedLoopsAndNarrowCertificates) {
  const cli::GainCheck experiment = cli::gain_check(
      *scenario::compile(scenario::load_scenario(kConfigs + "bullet_experiment.yaml")), false);
  ASSERT_EQ(experiment.warnings.size(), 2u);
  EXPECT_NE(experiment.warnings[0].find("joint 1: its loop, linearised at zero error, is unstable"),
            std::string::npos);
  EXPECT_NE(experiment.warnings[1].find("joint 2:"), std::string::npos);
  const cli::GainCheck designed = cli::gain_check(
      *scenario::compile(scenario::load_scenario(kConfigs + "bullet_auto_gains.yaml")), true);
  EXPECT_TRUE(designed.warnings.empty());
  EXPECT_TRUE(contains(designed.lines, "proven within 3.142 rad of the trajectory (everywhere)"));
  // alpha on joint 2 raised to where the shoulder yaw's limit holds only close to the circle
  // (3.22 N m: within 0.040 rad; 3.2: 0.065 rad, no warning), then past it (3.25: not even on it).
  const std::string paper = kConfigs + "paper_simulation.yaml";
  const cli::GainCheck narrow = cli::gain_check(
      *scenario::compile(scenario::load_scenario(paper, {{"controller.alpha=[11, 3.22, 6]"}})),
      true);
  EXPECT_TRUE(contains(narrow.warnings, "the torque certificate holds only within"))
      << (narrow.warnings.empty() ? "no warning" : narrow.warnings[0]);
  EXPECT_TRUE(contains(narrow.warnings, "(joint 2)"));
  const cli::GainCheck wide = cli::gain_check(
      *scenario::compile(scenario::load_scenario(paper, {{"controller.alpha=[11, 3.2, 6]"}})),
      true);
  EXPECT_TRUE(wide.warnings.empty());
  const cli::GainCheck broken = cli::gain_check(
      *scenario::compile(scenario::load_scenario(paper, {{"controller.alpha=[11, 3.25, 6]"}})),
      true);
  EXPECT_TRUE(contains(broken.warnings, "the torque certificate fails even on the trajectory"));
}

}  // namespace
}  // namespace pera::tests
