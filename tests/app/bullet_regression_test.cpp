// The paper's controller on the physical arm (Bullet multibody from the URDF and meshes), run
// through the committed scenario files as a user runs them. Every bound comes with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "pera/app/runner.hpp"
#include "pera/app/scenario_loader.hpp"

namespace pera::app {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

// No torque ever beyond its limit, and none clamped: alpha is chosen so that the law never
// asks for more than the motors give (DESIGN.md, "Motor limits").
void expect_within_limits_unclamped(const RunMetrics& m) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_command(i), m.torque_limit(i)) << "joint " << i + 1;
    EXPECT_LE(m.max_abs_torque(i), m.torque_limit(i)) << "joint " << i + 1;
  }
  EXPECT_FALSE(m.first_clamp_time.has_value());
}

// 0.05 rad after the first period (t >= 10 s), per joint. Measured independently on an exact
// model of this chain with solid-cylinder inertias, paper-model controller: [0.0018, 0.0118,
// 0.0185] rad over 10-20 s, and 0.3-2x the forearm inertia keeps joint 3 within
// 0.014-0.026 rad; so 0.05 is a robust bound, and a result near it means something is wrong.
void expect_tracks_the_circle(const Result& r, const char* label) {
  ASSERT_TRUE(r.status.completed) << r.status.message;
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.ticks, 30001);
  EXPECT_EQ(m.settle_time, 10.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(m.max_abs_error_after_settle(i), 0.05) << label << " joint " << i + 1;
  }
  // Joint 3 starts 1.14 rad off q_d (q0 = 0): the run really swung up onto the circle.
  EXPECT_GT(m.max_abs_error(2), 1.0);
  expect_within_limits_unclamped(m);
  std::printf("%s: max |e| after 10 s [%.3g, %.3g, %.3g] rad, max |u| [%.3g, %.3g, %.3g] N m\n",
              label, m.max_abs_error_after_settle(0), m.max_abs_error_after_settle(1),
              m.max_abs_error_after_settle(2), m.max_abs_command(0), m.max_abs_command(1),
              m.max_abs_command(2));
}

TEST(BulletRegression, PaperModelControllerTracksTheCircle) {
  const Scenario s = load_scenario(kConfigs + "bullet_paper_model.yaml");
  ASSERT_EQ(s.plant.type, "bullet");
  ASSERT_EQ(s.controller.model.type, "paper");
  expect_tracks_the_circle(run_scenario(s), "bullet_paper_model");
}

TEST(BulletRegression, UrdfModelControllerTracksTheCircle) {
  const Scenario s = load_scenario(kConfigs + "bullet_urdf_model.yaml");
  ASSERT_EQ(s.controller.model.type, "urdf");
  const Result r = run_scenario(s);
  expect_tracks_the_circle(r, "bullet_urdf_model");
  // With the plant's own model, joints 1 and 2 track far better than with the paper's model
  // (which is off by its M(q), ~0.002 and ~0.011 rad): what is left is the 1 kHz sampling.
  // 1e-3 rad sits 4x above the measured 2.4e-4 and 1.6e-4 rad and far below the mismatch.
  EXPECT_LT(r.metrics.max_abs_error_after_settle(0), 1e-3);
  EXPECT_LT(r.metrics.max_abs_error_after_settle(1), 1e-3);
}

// 2^16 counts per revolution (resolution 9.6e-5 rad): every reading the controller got is a
// whole count, and the loop still meets the regression bound.
TEST(BulletRegression, EncoderQuantizationKeepsTheBound) {
  const Scenario s = load_scenario(kConfigs + "bullet_paper_model.yaml",
                                   {{"plant.sensors.counts_per_revolution=65536"}});
  const Result r = run_scenario(s);
  expect_tracks_the_circle(r, "bullet_paper_model, 2^16 counts");
  const double res = 2.0 * std::numbers::pi / 65536.0;
  const RecordedTable& t = r.trajectory;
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
  EXPECT_LT(off_grid, 1e-6);  // whole counts, up to the rounding of count * res
  EXPECT_LT(quantization, res);
  EXPECT_GT(quantization, 0.5 * res);  // the encoder was really in the loop
}

// The experiment's gains (R_c = 1e-4: x_c nearly frozen) leave the loop with little damping of
// its own: with the configured joint friction it tracks within the regression bound; without
// friction it does not (DESIGN.md, measured independently in continuous time: joint 2 swings by
// ~0.75 rad frictionless, within 4e-4 rad at 0.1 N m s/rad). The approach starts at rest, so
// the torques stay far below the limits.
TEST(BulletRegression, ExperimentGainsRelyOnJointFriction) {
  const std::string file = kConfigs + "bullet_experiment.yaml";
  const Scenario s = load_scenario(file);
  ASSERT_GT(s.trajectory.approach_duration, 0.0);
  ASSERT_TRUE(s.plant.friction.active());
  ASSERT_EQ(s.plant.sensors.counts_per_revolution, 65536);
  const Result with = run_scenario(s);
  ASSERT_TRUE(with.status.completed) << with.status.message;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(with.metrics.max_abs_error_after_settle(i), 0.05) << "joint " << i + 1;
  }
  expect_within_limits_unclamped(with.metrics);

  const Result without = run_scenario(load_scenario(
      file, {{"plant.friction.viscous=[0,0,0]"}, {"plant.friction.coulomb=[0,0,0]"}}));
  EXPECT_GT(without.metrics.max_abs_error_after_settle.maxCoeff(), 0.1);
  std::printf(
      "bullet_experiment: max |e| after 10 s with friction [%.3g, %.3g, %.3g] rad, "
      "without: [%.3g, %.3g, %.3g] rad\n",
      with.metrics.max_abs_error_after_settle(0), with.metrics.max_abs_error_after_settle(1),
      with.metrics.max_abs_error_after_settle(2), without.metrics.max_abs_error_after_settle(0),
      without.metrics.max_abs_error_after_settle(1), without.metrics.max_abs_error_after_settle(2));
}

}  // namespace
}  // namespace pera::app
