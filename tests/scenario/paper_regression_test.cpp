// The seed paper's simulation section, reproduced: the numbers a control engineer checks first.
// The headline is the paper's own bound, 0.05 rad on every joint. Below it, per-joint bounds sit
// 2-3x above what this code measured (Release, this machine; the runs are deterministic), so a
// 10x regression fails even where it stays far inside 0.05 rad. Each comes with the measured
// figure, the independent reference (docs/pera_models.md, "Reference figures") and the failure
// it is there to catch.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

// The paper's tracking bound [rad].
constexpr double kPaperBound = 0.05;

void expect_errors_after_settle_below(const sim::RunMetrics& m,
                                      const std::array<double, 3>& bound) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(m.max_abs_error_after_settle(i), kPaperBound) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_error_after_settle(i), bound[static_cast<std::size_t>(i)])
        << "joint " << i + 1;
  }
}

void expect_no_clamping(const sim::RunMetrics& m) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_command(i), m.torque_limit(i)) << "joint " << i + 1;
  }
  EXPECT_FALSE(m.first_clamp_time.has_value());
}

// Saturated law, 1 kHz, error held over the period. Max |error| over 20-30 s measured here
// [2.28e-6, 1.50e-4, 1.79e-4] rad (the independent reference: [2.3e-6, 1.5e-4, 1.8e-4]).
// Bounds [5e-6, 3.5e-4, 4e-4]: 2.2x, 2.3x, 2.2x. Letting q_d move inside the period (the
// sampling pitfall, docs/control_law.md) gives [7e-5, 1.2e-3, 2.5e-2] rad: it fails all three.
// Largest unclamped command measured here [7.94, 0.843, 7.45] N m (the 1 kHz torque hold peaks
// on joint 1 during the swing-up; continuous time 7.7), within the limits.
TEST(PaperRegression, SaturatedLawTracksTheCircle) {
  const scenario::Scenario s = scenario::load_scenario(kConfigs + "paper_simulation.yaml");
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const sim::RunMetrics& m = r.metrics;
  EXPECT_EQ(m.ticks, 30001);
  EXPECT_EQ(m.settle_time, 20.0);
  expect_errors_after_settle_below(m, {5e-6, 3.5e-4, 4e-4});
  // Joint 3 starts 1.14 rad away (q0 = 0): the run really swung up rather than starting on q_d.
  EXPECT_GT(m.max_abs_error(2), 1.0);
  expect_no_clamping(m);
}

// The same scenario at a 1e-4 s control period agrees with the 1 kHz run after the first period:
// largest joint difference over 10-30 s measured here 5.74e-4 rad (independent reference:
// 5.7e-4), bound 1.5e-3 (2.6x); during the first second's swing-up they differ by up to
// 0.04 rad, which is the torque hold, not an error. H_sat rises from one tick to the next by at
// most 3.27e-11 H_sat(0) (measured here; reference 3e-11), bound 1e-10 H_sat(0) (3x); this is
// observed behaviour for this configuration, not a theorem (docs/control_law.md, "Lyapunov
// functions"), so it is asserted only here. At 1 kHz it rises by up to 0.55% of H_sat(0) in the
// first 0.1 s. H_sat(30 s) measured 1.32e-10 H_sat(0), bound 4e-10 (3x): it did decay.
TEST(PaperRegression, FinerControlPeriodAgreesAndLyapunovNeverRises) {
  const scenario::Scenario coarse = scenario::load_scenario(kConfigs + "paper_simulation.yaml");
  const scenario::Scenario fine =
      scenario::load_scenario(kConfigs + "paper_simulation.yaml", {{"control_period=1e-4"}});
  ASSERT_EQ(fine.output.decimation, 10);  // both record every 1 ms, so rows align
  const sim::Result a = scenario::run_scenario(coarse), b = scenario::run_scenario(fine);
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
  EXPECT_LE(worst, 1.5e-3);
  EXPECT_GT(worst, 0.0);  // two different discretisations do differ

  const sim::RunMetrics& m = b.metrics;
  ASSERT_TRUE(m.lyapunov_initial.has_value());
  EXPECT_LE(m.lyapunov_max_rise, 1e-10 * *m.lyapunov_initial)
      << "at t = " << m.lyapunov_max_rise_time << " s";
  EXPECT_LT(*m.lyapunov_final, 4e-10 * *m.lyapunov_initial);
  expect_no_clamping(m);
}

// Proposition 1 (K_I = diag(100, 20, 40)), from rest 0.05 rad off q_d(0) on every joint, 1 kHz.
// Max |error| over 20-30 s measured here [9.33e-7, 1.55e-4, 3.47e-5] rad (reference [9.3e-7,
// 1.5e-4, 3.5e-5]; joint 2's slow mode dominates), bounds [2.5e-6, 4e-4, 1e-4]: 2.7x, 2.6x,
// 2.9x. Largest commands measured here [3.20, 1.00, 2.54] N m (reference: about [3.2, 1.0,
// 2.5]), asserted within 5%: they are set by the start's transient, which a change in the
// gravity term, u_ff or the law moves by more.
TEST(PaperRegression, UnsaturatedLawFromAnOffsetStart) {
  const scenario::Scenario s = scenario::load_scenario(kConfigs + "paper_prop1.yaml");
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const sim::RunMetrics& m = r.metrics;
  expect_errors_after_settle_below(m, {2.5e-6, 4e-4, 1e-4});
  // The start really is 0.05 rad off on every joint (measured whole-run max [0.050, 0.058,
  // 0.050] rad: joint 2 overshoots a little before its slow mode takes over).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.max_abs_error(i), 0.05, 0.02) << "joint " << i + 1;
  expect_no_clamping(m);
  EXPECT_NEAR(m.max_abs_command(0), 3.20, 0.16);
  EXPECT_NEAR(m.max_abs_command(1), 1.00, 0.05);
  EXPECT_NEAR(m.max_abs_command(2), 2.54, 0.13);
}

}  // namespace
}  // namespace pera::tests
