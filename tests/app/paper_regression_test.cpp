// The seed paper's simulation section, reproduced: the numbers a control engineer checks first.
// Every bound below comes with the figure measured independently (DESIGN.md and the issue) and
// the failure it is there to catch.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pera/app/runner.hpp"
#include "pera/app/scenario_loader.hpp"

namespace pera::app {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

void expect_no_clamping(const RunMetrics& m) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_command(i), m.torque_limit(i)) << "joint " << i + 1;
  }
  EXPECT_FALSE(m.first_clamp_time.has_value());
}

// Saturated law, 1 kHz, error held over the period. Measured independently: max |error| over
// 20-30 s [2.3e-6, 1.5e-4, 1.8e-4] rad. Bound 5e-4 rad per joint: ~3x the largest, while letting
// q_d move inside the period (the sampling pitfall of DESIGN.md) gives 0.025 rad on joint 3.
// Largest unclamped command measured independently at [7.7, 0.84, 7.44] N m (continuous time;
// the 1 kHz torque hold peaks at 7.9 N m on joint 1 during the swing-up), within the limits.
TEST(PaperRegression, SaturatedLawTracksTheCircleWithinHalfAMilliradian) {
  const Scenario s = load_scenario(kConfigs + "paper_simulation.yaml");
  const Result r = run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.ticks, 30001);
  EXPECT_EQ(m.settle_time, 20.0);
  for (int i = 0; i < 3; ++i) EXPECT_LE(m.max_abs_error_after_settle(i), 5e-4) << "joint " << i + 1;
  // Joint 3 starts 1.14 rad away (q0 = 0): the run really swung up rather than starting on q_d.
  EXPECT_GT(m.max_abs_error(2), 1.0);
  expect_no_clamping(m);
}

// The same scenario at a 1e-4 s control period agrees with the 1 kHz run within 2e-3 rad after the
// first period (measured independently: 5.7e-4 rad; during the first second's swing-up they
// differ by up to 0.04 rad, which is the torque hold, not an error). And H_sat rises from one
// tick to the next by at most 1e-9 H_sat(0) (measured independently: 3e-11 H_sat(0)); this is
// observed behaviour for this configuration, not a theorem (DESIGN.md), so it is asserted only
// here. At 1 kHz it rises by up to 0.55% of H_sat(0) in the first 0.1 s.
TEST(PaperRegression, FinerControlPeriodAgreesAndLyapunovNeverRises) {
  const Scenario coarse = load_scenario(kConfigs + "paper_simulation.yaml");
  const Scenario fine =
      load_scenario(kConfigs + "paper_simulation.yaml", {{"control_period=1e-4"}});
  ASSERT_EQ(fine.decimation, 10);  // both record every 1 ms, so rows align
  const Result a = run_scenario(coarse), b = run_scenario(fine);
  ASSERT_TRUE(a.status.completed && b.status.completed);
  ASSERT_EQ(a.trajectory.rows(), b.trajectory.rows());
  const std::size_t t_col = a.trajectory.column_index("t_s");
  double worst = 0.0;
  for (std::size_t r = 0; r < a.trajectory.rows(); ++r) {
    ASSERT_NEAR(a.trajectory.at(r, t_col), b.trajectory.at(r, t_col), 1e-9);
    if (a.trajectory.at(r, t_col) < 10.0) continue;
    for (int j = 1; j <= 3; ++j) {
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "q" + to_string(j) + "_rad".
      std::string name = "q";
      name += std::to_string(j);
      name += "_rad";
      const std::size_t c = a.trajectory.column_index(name);
      worst = std::max(worst, std::abs(a.trajectory.at(r, c) - b.trajectory.at(r, c)));
    }
  }
  EXPECT_LE(worst, 2e-3);
  EXPECT_GT(worst, 0.0);  // two different discretisations do differ

  const RunMetrics& m = b.metrics;
  ASSERT_TRUE(m.lyapunov_initial.has_value());
  EXPECT_LE(m.lyapunov_max_rise, 1e-9 * *m.lyapunov_initial)
      << "at t = " << m.lyapunov_max_rise_time << " s";
  EXPECT_LT(*m.lyapunov_final, 1e-6 * *m.lyapunov_initial);  // and it did decay
  expect_no_clamping(m);
}

// Proposition 1 (K_I = diag(100, 20, 40)), from rest 0.05 rad off q_d(0) on every joint, 1 kHz.
// Measured independently: max |error| over 20-30 s [9.3e-7, 1.5e-4, 3.5e-5] rad (joint 2's slow
// mode dominates), torques up to about [3.2, 1.0, 2.5] N m.
TEST(PaperRegression, UnsaturatedLawFromAnOffsetStart) {
  const Scenario s = load_scenario(kConfigs + "paper_prop1.yaml");
  const Result r = run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const RunMetrics& m = r.metrics;
  for (int i = 0; i < 3; ++i) EXPECT_LE(m.max_abs_error_after_settle(i), 5e-4) << "joint " << i + 1;
  // The start really is 0.05 rad off on every joint.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.max_abs_error(i), 0.05, 0.02) << "joint " << i + 1;
  expect_no_clamping(m);
  // The torques are the paper's order of magnitude (within 25% of the measured figures).
  EXPECT_NEAR(m.max_abs_command(0), 3.2, 0.8);
  EXPECT_NEAR(m.max_abs_command(1), 1.0, 0.25);
  EXPECT_NEAR(m.max_abs_command(2), 2.5, 0.6);
}

}  // namespace
}  // namespace pera::app
