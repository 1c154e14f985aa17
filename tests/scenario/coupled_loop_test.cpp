// The coupled closed loop's figure (analysis/coupled_loop.hpp) against the per-joint one where
// the coupling is second order: on the paper's model plant, the sign of rho - 1 is the sign of
// the largest per-joint radius - 1, for the paper's simulation gains (every joint at 0.9996 to
// 0.99995: stable) and its experiment gains (joint 1 at 1.02: unstable), with and without
// sensor delay; where nothing couples, the two are equal; where the coupling matters (a delay
// within every joint's margin), the coupled figure finds the limit cycle the run has. 1e-4: the
// per-joint radii and the coupled exponent agree where the coupling and the trajectory's motion are
// small against the margin; closer to 1 the test would ask the decoupled model more than it claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "child_process.hpp"
#include "pera/common/number_text.hpp"
#include "pera/io/run_summary.hpp"
#include "pera/scenario/loop_check.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

// Returns whether both figures were clear of 1 (the rule applies).
bool expect_same_sign(const std::string& file, const std::vector<scenario::Override>& overrides) {
  const auto setup = scenario::load_setup(file, overrides);
  const auto per_joint = scenario::loop_analysis(*setup);
  EXPECT_TRUE(per_joint);
  if (!per_joint) return false;
  double worst = 0.0;
  for (const auto& j : per_joint->plant) worst = std::max(worst, j.radius_max);
  const auto coupled = scenario::coupled_loop(*setup);
  EXPECT_TRUE(coupled);
  if (!coupled) return false;
  std::printf("%s: coupled %.7f, per joint %.7f\n", file.c_str(), coupled->rho, worst);
  if (std::abs(worst - 1.0) <= 1e-4 || std::abs(coupled->rho - 1.0) <= 1e-4) return false;
  EXPECT_EQ(coupled->rho > 1.0, worst > 1.0)
      << "coupled " << coupled->rho << ", per joint " << worst;
  return true;
}

TEST(CoupledLoop, AgreesInSignWithThePerJointLoopsOnThePapersGains) {
  // The simulation gains: joint 3's loop is at 0.99995, within 1e-4 of 1: the rule does not
  // apply; the figures are printed.
  expect_same_sign("configs/paper_simulation.yaml", {});
  // The experiment gains on the paper's model: joint 1 at 1.02.
  EXPECT_TRUE(
      expect_same_sign("configs/paper_simulation.yaml", {{"controller.alpha=[11, 2, 6]"},
                                                         {"controller.beta=[400, 100, 120]"},
                                                         {"controller.K_c=[30, 20, 200]"},
                                                         {"controller.R_c=[1e-4, 1e-5, 0.45]"}}));
  // With the sensor delay in the state: the experiment gains at 2 ticks (joint 1 at 1.08), the
  // simulation gains at 12, past joint 3's delay margin of 10 (1.0034).
  EXPECT_TRUE(
      expect_same_sign("configs/paper_simulation.yaml", {{"controller.alpha=[11, 2, 6]"},
                                                         {"controller.beta=[400, 100, 120]"},
                                                         {"controller.K_c=[30, 20, 200]"},
                                                         {"controller.R_c=[1e-4, 1e-5, 0.45]"},
                                                         {"plant.sensors.delay_ticks=2"}}));
  EXPECT_TRUE(
      expect_same_sign("configs/paper_simulation.yaml", {{"plant.sensors.delay_ticks=12"}}));
  // A 7-joint chain's hold with designed gains: both stable, the coupling makes the loop slower
  // (0.988 against 0.975 a joint) but does not break it; no 7-joint hold whose per-joint loops
  // are stable and whose coupled loop is not was found (docs/loop_analysis.md): the delayed
  // circle of the next tests is where the coupled figure finds what the per-joint one misses.
  EXPECT_TRUE(expect_same_sign("tests/scenarios/chain7_hold.yaml", {{"duration=20"}}));
}

// Where there is nothing to couple (one joint, turning about the vertical: no gravity, no other
// joint), the coupled figure at the held point is the per-joint loop's spectral radius: two
// computations that share no code (an exact zero-order-hold discretisation of the linear loop
// against central differences of the law itself and an RK4 step of the rigid body), with the
// sensor delay in each state. 1e-6: RK4 at the 1 ms step against the exact ZOH differs by
// about (omega h)^5 / 120 = 4e-8 a tick (omega h = 0.087), central differences by ~1e-10.
TEST(CoupledLoop, EqualsTheJointLoopWhereThereIsNothingToCouple) {
  for (const int delay : {0, 1, 3}) {
    const auto setup =
        scenario::load_setup("tests/scenarios/rotor1_hold.yaml",
                             {{"plant.sensors.delay_ticks=" + std::to_string(delay)}});
    const auto per_joint = scenario::loop_analysis(*setup);
    const auto coupled = scenario::coupled_loop(*setup);
    ASSERT_TRUE(per_joint && coupled);
    ASSERT_EQ(per_joint->plant.size(), 1u);
    EXPECT_EQ(coupled->window, analysis::CoupledWindow::kFixedPoint) << "delay " << delay;
    EXPECT_TRUE(coupled->hold_at_rest);
    EXPECT_EQ(coupled->dimension, 3 + delay);
    EXPECT_NEAR(coupled->rho, per_joint->plant[0].radius_max, 1e-6) << "delay " << delay;
  }
}

// A hold whose run does not come to rest (8 ticks of delay: the step of 0.4 rad ends in a
// 0.4 rad limit cycle through tanh's saturation, though the linearised loop is stable at
// 0.978) is not given its point's Jacobian: the figure is the walk's after the settle time, and
// says so.
TEST(CoupledLoop, AHoldThatNeverComesToRestIsMeasuredAlongItsOrbit) {
  const auto setup =
      scenario::load_setup("tests/scenarios/rotor1_hold.yaml", {{"plant.sensors.delay_ticks=8"}});
  const auto per_joint = scenario::loop_analysis(*setup);
  const auto coupled = scenario::coupled_loop(*setup);
  ASSERT_TRUE(per_joint && coupled);
  EXPECT_LT(per_joint->plant[0].radius_max, 1.0);
  EXPECT_FALSE(coupled->hold_at_rest);
  EXPECT_EQ(coupled->window, analysis::CoupledWindow::kAfterSettle);
  // The cycle's own direction neither grows nor decays: the figure cannot be far below 1.
  EXPECT_GT(coupled->rho, 0.999);
}

// The coupling the per-joint loops leave out, found where it matters: with 9 ticks of sensor
// delay on the paper's simulation every joint's loop is stable at the plant (delay margins
// [26, 47, 10]), but the coupled loop along the circle grows (1.0005 a tick) and the run
// itself limit-cycles on joints 1 and 3 at 11 Hz (0.07 rad RMS on joint 3), as its spectrum
// says. 1e-4 from 1: the rule of the sign test above.
TEST(CoupledLoop, FlagsTheDelayedLimitCycleThePerJointLoopsMiss) {
  const auto setup =
      scenario::load_setup("configs/paper_simulation.yaml", {{"plant.sensors.delay_ticks=9"},
                                                             {"metrics.certificate=off"},
                                                             {"output.snapshots=false"},
                                                             {"output.figures=false"}});
  const auto per_joint = scenario::loop_analysis(*setup);
  ASSERT_TRUE(per_joint);
  for (const auto& j : per_joint->plant) EXPECT_LT(j.radius_max, 1.0);
  for (const auto& m : per_joint->delay_margin_ticks) {
    ASSERT_TRUE(m);
    EXPECT_GE(*m, 9);
  }
  const auto coupled = scenario::coupled_loop(*setup);
  ASSERT_TRUE(coupled);
  EXPECT_GT(coupled->rho, 1.0 + 1e-4);
  const sim::Result run = scenario::run_scenario(*setup);
  ASSERT_EQ(run.metrics.oscillation.size(), 3u);
  const sim::JointOscillation& j3 = run.metrics.oscillation[2];
  EXPECT_GT(j3.share, sim::kOscillationShare);
  EXPECT_GT(j3.amplitude, 0.01);  // rad RMS: a limit cycle, far above any round-off
}

// The summary has the figure when metrics.coupled_loop asks for it, the same the library
// computes, and nothing otherwise (the other runs' summaries keep their bytes).
TEST(CoupledLoop, TheSummaryHasItWhenAskedFor) {
  const std::vector<scenario::Override> base = {{"plant.sensors.delay_ticks=1"},
                                                {"metrics.certificate=off"}};
  auto asked = base;
  asked.push_back({"metrics.coupled_loop=true"});
  const auto setup = scenario::load_setup("tests/scenarios/rotor1_hold.yaml", asked);
  const auto coupled = scenario::coupled_loop(*setup);
  ASSERT_TRUE(coupled);
  const std::string yaml =
      io::format_summary_yaml(io::run_summary(setup->scenario(), scenario::run_scenario(*setup)));
  char expected[96];
  std::snprintf(expected, sizeof expected, "coupled_loop:\n  growth_per_tick: %s\n",
                common::format_number(coupled->rho).c_str());
  EXPECT_NE(yaml.find(expected), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  window: fixed_point\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  delay_ticks: 1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  at_rest: true\n"), std::string::npos) << yaml;

  const auto plain = scenario::load_setup("tests/scenarios/rotor1_hold.yaml", base);
  const std::string without =
      io::format_summary_yaml(io::run_summary(plain->scenario(), scenario::run_scenario(*plain)));
  EXPECT_EQ(without.find("coupled_loop"), std::string::npos) << without;
}

// The walk reads the stop flag: set, it ends with no figure (and says it was interrupted).
TEST(CoupledLoop, StopsOnTheStopFlag) {
  const auto setup = scenario::load_setup("configs/paper_simulation.yaml");
  const std::atomic<bool> stop{true};
  const auto coupled = scenario::coupled_loop(*setup, &stop);
  ASSERT_TRUE(coupled);
  EXPECT_TRUE(coupled->interrupted);
  EXPECT_TRUE(std::isnan(coupled->rho));
}

// The command prints the figure the library computes, and only pera check takes the option.
TEST(CoupledLoop, PeraCheckCoupledPrintsIt) {
  const std::vector<std::string> check = {"check", "configs/paper_simulation.yaml", "--set",
                                          "metrics.certificate=off", "--coupled"};
  const testing::Ended e = testing::run_pera(testing::unique_streams("coupled_check"), check);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto c = scenario::coupled_loop(*scenario::load_setup("configs/paper_simulation.yaml"));
  ASSERT_TRUE(c);
  char expected[64];
  std::snprintf(expected, sizeof expected, "coupled loop:   growth %.7g a tick", c->rho);
  EXPECT_NE(e.out.find(expected), std::string::npos) << e.out;
  const testing::Ended run =
      testing::run_pera(testing::unique_streams("coupled_run"),
                        {"run", "configs/paper_simulation.yaml", "--coupled"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--coupled is an option of pera check"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace pera::tests
