// The paper's controller on the physical arm (Bullet multibody from the URDF and meshes), run
// through the committed scenario files as a user runs them. The headline is the paper's bound,
// 0.05 rad on every joint after the first period; below it, per-joint bounds sit 2-3x above
// what this code measured (Release; the runs are deterministic), so a 10x regression fails even
// where it stays inside 0.05 rad. Every bound comes with its measured value and its reason.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

// The paper's tracking bound [rad].
constexpr double kPaperBound = 0.05;

// No torque ever beyond its limit, and none clamped: alpha is chosen so that the law never
// asks for more than the motors give (docs/control_law.md, "Torque limits").
void expect_within_limits_unclamped(const sim::RunMetrics& m) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_command(i), m.torque_limit(i)) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_torque(i), m.torque_limit(i)) << "joint " << i + 1;
  }
  EXPECT_FALSE(m.first_clamp_time.has_value());
}

// The paper's 0.05 rad after the first period (t >= 10 s), per joint. Measured independently on
// an exact model of a physical chain with solid-cylinder inertias, paper-model controller:
// [0.0018, 0.0118, 0.0185] rad over 10-20 s, and 0.3-2x the forearm inertia keeps joint 3
// within 0.014-0.026 rad (docs/pera_models.md); so 0.05 is a robust headline, and a result near
// it means something is wrong. `bound`: the per-joint bounds near this code's measured values.
void expect_tracks_the_circle(const sim::Result& r, const char* label,
                              const std::array<double, 3>& bound) {
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const sim::RunMetrics& m = r.metrics;
  EXPECT_EQ(m.ticks, 30001);
  EXPECT_EQ(m.settle_time, 10.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(m.max_abs_error_after_settle(i), kPaperBound) << label << " joint " << i + 1;
    EXPECT_LE(m.max_abs_error_after_settle(i), bound[static_cast<std::size_t>(i)])
        << label << " joint " << i + 1;
  }
  // Joint 3 starts 1.14 rad off q_d (q0 = 0): the run really swung up onto the circle.
  EXPECT_GT(m.max_abs_error(2), 1.0);
  expect_within_limits_unclamped(m);
  std::printf("%s: max |e| after 10 s [%.3g, %.3g, %.3g] rad, max |u| [%.3g, %.3g, %.3g] N m\n",
              label, m.max_abs_error_after_settle(0), m.max_abs_error_after_settle(1),
              m.max_abs_error_after_settle(2), m.max_abs_command(0), m.max_abs_command(1),
              m.max_abs_command(2));
}

// Paper-model controller on Bullet: max |error| over 10-30 s measured [0.00244, 0.0114,
// 0.0148] rad (joints 1 and 2: the model mismatch; joint 3: also its slow mode, 1 / (K_c3 R_c3)
// = 20 s, still decaying from the swing-up), max |command| [8.26, 0.35, 6.84] N m. Bounds
// [0.006, 0.025, 0.035] rad: 2.5x, 2.2x, 2.4x.
TEST(BulletRegression, PaperModelControllerTracksTheCircle) {
  const scenario::Scenario s = scenario::load_scenario(kConfigs + "bullet_paper_model.yaml");
  ASSERT_EQ(s.plant.kind, scenario::PlantKind::kBullet);
  ASSERT_EQ(s.controller.model.kind, scenario::ModelKind::kPaper);
  expect_tracks_the_circle(scenario::run_scenario(s), "bullet_paper_model", {0.006, 0.025, 0.035});
}

// With the plant's own model, joints 1 and 2 track far better than with the paper's model
// (which is off by its M(q), 0.0024 and 0.011 rad above): what is left is the 1 kHz sampling.
// Measured [2.42e-4, 1.61e-4, 0.0148] rad over 10-30 s (joint 3: its slow mode, as above),
// max |command| [8.27, 0.352, 6.85] N m. Bounds [6e-4, 4e-4, 0.035] rad: 2.5x, 2.5x, 2.4x;
// joints 1 and 2 stay far below the mismatched figures, so a model mix-up fails them.
TEST(BulletRegression, UrdfModelControllerTracksTheCircle) {
  const scenario::Scenario s = scenario::load_scenario(kConfigs + "bullet_urdf_model.yaml");
  ASSERT_EQ(s.controller.model.kind, scenario::ModelKind::kUrdf);
  expect_tracks_the_circle(scenario::run_scenario(s), "bullet_urdf_model", {6e-4, 4e-4, 0.035});
}

// 2^16 counts per revolution (resolution 9.6e-5 rad): every reading the controller got is a
// whole count, and the loop still meets the regression bounds. Measured [0.00278, 0.0114,
// 0.0148] rad over 10-30 s (joint 1: +0.0003 from the quantization); the bounds of the
// unquantized run hold (joint 1 at 2.2x).
TEST(BulletRegression, EncoderQuantizationKeepsTheBound) {
  const scenario::Scenario s = scenario::load_scenario(
      kConfigs + "bullet_paper_model.yaml", {{"plant.sensors.counts_per_revolution=65536"}});
  const sim::Result r = scenario::run_scenario(s);
  expect_tracks_the_circle(r, "bullet_paper_model, 2^16 counts", {0.006, 0.025, 0.035});
  const double res = 2.0 * std::numbers::pi / 65536.0;
  const sim::RecordedTable& t = r.trajectory;
  double off_grid = 0.0, quantization = 0.0;
  for (int i = 1; i <= 3; ++i) {
    // Built with append: GCC 12 gives a false -Wrestrict on "literal" + string + "literal".
    const std::string joint = std::to_string(i);
    const std::size_t meas = t.column_index(std::string("q_meas").append(joint).append("_rad"));
    const std::size_t truth = t.column_index(std::string("q").append(joint).append("_rad"));
    for (std::size_t row = 0; row < t.rows(); ++row) {
      const double counts = t.at(row, meas) / res;
      off_grid = std::max(off_grid, std::abs(counts - std::round(counts)));
      quantization = std::max(quantization, t.at(row, truth) - t.at(row, meas));
    }
  }
  // Whole counts, up to the rounding of reading / res: measured 3.6e-12 counts; readings reach
  // ~2.4e4 counts (joint 3 near 2.3 rad), whose rounding is ~2.4e4 * 2^-52 = 5e-12.
  EXPECT_LT(off_grid, 1e-11);
  // Floor quantization: truth - reading lies in [0, res); measured largest 0.99999 res over the
  // 30 000 ticks. Above 0.9 res: the encoder was really in the loop.
  EXPECT_LT(quantization, res);
  EXPECT_GT(quantization, 0.9 * res);
}

Vector v3(double a, double b, double c) { return (Vector(3) << a, b, c).finished(); }

// The paper's experiment gains exactly as printed (alpha = [11, 2, 6], beta = [400, 100, 120],
// K_c = diag(30, 20, 200), R_c = diag(1e-4, 1e-5, 0.45)), approach from rest over 5 s, viscous
// friction 0.1 N m s/rad and Coulomb 0.05 N m per joint, 16-bit encoders, paper-model
// controller. R_c K_c is 3e-3 and 2e-4 1/s on joints 1 and 2, so x_c is nearly frozen there and
// the loop has little damping of its own: it relies on the joint friction.
// With friction: max |error| over 10-30 s measured [0.00374, 0.00168, 0.00364] rad (independent
// reference on this arm: [0.0037, 0.0017, 0.0036]; the paper: < 0.05 rad), max |command|
// [11.4, 0.273, 2.61] N m, no clamping. Bounds [0.009, 0.004, 0.009] rad: 2.4x each.
// Without friction joint 2 loses the circle: measured 0.61 rad over 10-30 s (independent
// reference in continuous time without encoders: ~0.75 rad); asserted above 0.3 rad, half the
// measured value and 75x the bound with friction.
TEST(BulletRegression, ExperimentGainsRelyOnJointFriction) {
  const std::string file = kConfigs + "bullet_experiment.yaml";
  const scenario::Scenario s = scenario::load_scenario(file);
  ASSERT_GT(s.trajectory.approach_duration, 0.0);
  ASSERT_TRUE(s.plant.friction.active());
  ASSERT_EQ(s.plant.sensors.counts_per_revolution, 65536);
  const control::PassivityGains& g = s.controller.gains;
  EXPECT_EQ(g.alpha, v3(11.0, 2.0, 6.0));
  EXPECT_EQ(g.beta, v3(400.0, 100.0, 120.0));
  EXPECT_EQ(g.k_c, v3(30.0, 20.0, 200.0));
  EXPECT_EQ(g.r_c, v3(1e-4, 1e-5, 0.45));
  const sim::Result with = scenario::run_scenario(s);
  ASSERT_TRUE(with.status.completed) << with.status.message;
  const std::array<double, 3> bound = {0.009, 0.004, 0.009};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(with.metrics.max_abs_error_after_settle(i), kPaperBound) << "joint " << i + 1;
    EXPECT_LE(with.metrics.max_abs_error_after_settle(i), bound[static_cast<std::size_t>(i)])
        << "joint " << i + 1;
  }
  expect_within_limits_unclamped(with.metrics);

  const sim::Result without = scenario::run_scenario(scenario::load_scenario(
      file, {{"plant.friction.viscous=[0,0,0]"}, {"plant.friction.coulomb=[0,0,0]"}}));
  EXPECT_GT(without.metrics.max_abs_error_after_settle(1), 0.3);
  std::printf(
      "bullet_experiment: max |e| after 10 s with friction [%.3g, %.3g, %.3g] rad, "
      "max |u| [%.3g, %.3g, %.3g] N m; without friction: [%.3g, %.3g, %.3g] rad\n",
      with.metrics.max_abs_error_after_settle(0), with.metrics.max_abs_error_after_settle(1),
      with.metrics.max_abs_error_after_settle(2), with.metrics.max_abs_command(0),
      with.metrics.max_abs_command(1), with.metrics.max_abs_command(2),
      without.metrics.max_abs_error_after_settle(0), without.metrics.max_abs_error_after_settle(1),
      without.metrics.max_abs_error_after_settle(2));
}

}  // namespace
}  // namespace pera::tests
