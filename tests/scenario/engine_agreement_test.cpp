// The two engines in closed loop, through the scenarios as a user runs them: a committed Bullet
// config and the same config with plant.type switched to mujoco (nothing else changed) give the
// same recorded joint angles, tick by tick, to 1e-9 rad per joint. Both plants compile the same
// URDF, integrate with RK4 at plant.physics_step, and add the same clamped, friction and stop
// torques (docs/engines.md): what is left is the engines' round-off, which the stable closed
// loop keeps from growing (open loop it grows chaotically: tests/plant/mujoco_plant_test.cpp).
//
// Why 1e-9 rad: an outside program measured 1.8e-15 rad over the 30 s paper loop, and this
// code's runs below measure 1e-15 to 1e-13 (printed). 1e-9 is far above round-off and far below
// anything physical: a wrong inertial, axis, gravity, clamp, friction or stop shows within a
// second at 1e-5 rad or more (mujoco_plant_test.cpp's mass change: 1e-2 rad in 1 s).
// Unstable gains (the paper's experiment without friction) amplify round-off like an open loop
// does, so they are not a case here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

struct Agreement {
  std::vector<double> max_difference;  ///< per joint, over every recorded row [rad]
  double max_error = 0.0;              ///< the Bullet run's largest |e| after settle [rad]
  int rows = 0;
};

// Runs `config` with `overrides` on Bullet and on MuJoCo; the certificate is off (it does not
// depend on the plant, and costs time).
Agreement run_both(const std::string& config, std::vector<scenario::Override> overrides) {
  overrides.push_back({"metrics.certificate=off"});
  const auto bullet_setup = scenario::load_setup(kConfigs + config, overrides);
  overrides.push_back({"plant.type=mujoco"});
  const auto mujoco_setup = scenario::load_setup(kConfigs + config, overrides, bullet_setup.get());
  EXPECT_EQ(bullet_setup->scenario().plant.kind, scenario::PlantKind::kBullet);
  EXPECT_EQ(mujoco_setup->scenario().plant.kind, scenario::PlantKind::kMuJoCo);
  const sim::Result bullet = scenario::run_scenario(*bullet_setup);
  const sim::Result mujoco = scenario::run_scenario(*mujoco_setup);
  EXPECT_TRUE(bullet.status.completed) << bullet.status.message;
  EXPECT_TRUE(mujoco.status.completed) << mujoco.status.message;
  Agreement a;
  const int n = bullet.metrics.max_abs_error.size();
  a.rows = static_cast<int>(std::min(bullet.trajectory.rows(), mujoco.trajectory.rows()));
  EXPECT_EQ(bullet.trajectory.rows(), mujoco.trajectory.rows());
  for (int i = 1; i <= n; ++i) {
    std::string column = "q";  // built with += (GCC 12's false -Wrestrict on "q" + ...)
    column += std::to_string(i);
    column += "_rad";
    const std::vector<double> qb = bullet.trajectory.column(column);
    const std::vector<double> qm = mujoco.trajectory.column(column);
    double worst = 0.0;
    for (int r = 0; r < a.rows; ++r) {
      const auto k = static_cast<std::size_t>(r);
      worst = std::max(worst, std::abs(qb[k] - qm[k]));
      if (!std::isfinite(qb[k] - qm[k])) worst = INFINITY;
    }
    a.max_difference.push_back(worst);
  }
  a.max_error = bullet.metrics.max_abs_error_after_settle.maxCoeff();
  std::printf("%s: %d rows, max |q_bullet - q_mujoco| per joint [", config.c_str(), a.rows);
  for (std::size_t i = 0; i < a.max_difference.size(); ++i) {
    std::printf("%s%.3g", i ? ", " : "", a.max_difference[i]);
  }
  std::printf("] rad; Bullet's max |e| after settle %.3g rad, MuJoCo's %.3g rad\n", a.max_error,
              mujoco.metrics.max_abs_error_after_settle.maxCoeff());
  return a;
}

void expect_agree(const Agreement& a, int rows, double tolerance) {
  EXPECT_EQ(a.rows, rows);
  for (std::size_t i = 0; i < a.max_difference.size(); ++i) {
    EXPECT_LT(a.max_difference[i], tolerance) << "joint " << i + 1;
  }
}

constexpr double kTolerance = 1e-9;  // rad, see the header

// The paper's 30 s at 1 kHz on the PERA, both controller models, the joint stops on (the
// default): 30001 rows each.
TEST(EngineAgreement, UrdfModelControllerFor30Seconds) {
  expect_agree(run_both("bullet_urdf_model.yaml", {}), 30001, kTolerance);
}

TEST(EngineAgreement, PaperModelControllerFor30Seconds) {
  expect_agree(run_both("bullet_paper_model.yaml", {}), 30001, kTolerance);
}

// Everything a URDF plant adds, on both: viscous and Coulomb friction, encoders (quantization,
// noise, a tick of delay: the sensor model wraps either plant), a payload and scaled masses.
// 10 s. The paper's gains were not designed for this arm: joint 3 tracks to 0.8 rad only
// (measured, both engines alike); the engines agree all the same (measured 4.4e-16 rad).
TEST(EngineAgreement, WithFrictionSensorsAndPayloadFor10Seconds) {
  expect_agree(run_both("bullet_urdf_model.yaml", {{"duration=10"},
                                                   {"metrics.settle_time=5"},
                                                   {"plant.friction.viscous=[0.1, 0.1, 0.1]"},
                                                   {"plant.friction.coulomb=[0.05, 0.05, 0.05]"},
                                                   {"plant.sensors.counts_per_revolution=1048576"},
                                                   {"plant.sensors.noise_std=[1e-5, 1e-5, 1e-5]"},
                                                   {"plant.sensors.delay_ticks=1"},
                                                   {"plant.mass_scale=[1.1, 0.95, 1.05]"},
                                                   {"plant.payload.mass=0.05"}}),
               10001, kTolerance);
}

// The bench's 2- and 6-joint arms with their designed gains, 5 s (approach and circle).
TEST(EngineAgreement, TwoAndSixJointArmsFor5Seconds) {
  expect_agree(run_both("arms/planar2_circle.yaml", {{"duration=5"}}), 5001, kTolerance);
  expect_agree(run_both("arms/arm6_circle.yaml", {{"duration=5"}}), 5001, kTolerance);
}

// Open loop: the torques a closed loop on Bullet applied (the recorded u column), replayed tick
// by tick on a fresh Bullet plant and a fresh MuJoCo plant from the same start: 1e-10 rad up to
// 1 s. After that the difference grows, and no tolerance would hold: without the feedback that
// damps it, the arms' motion is chaotic, and the engines' round-off (1e-16 rad: they sum the
// same terms in another order) is amplified by orders of magnitude a second. Measured (up to
// 1 s, up to 2 s): the PERA's two configs 1.8e-15 and 4.4e-16 rad, no growth by 2 s (the replayed
// motion stays near the circle); planar2_circle 5.6e-17, 2.2e-16; the 6-joint arm, which starts
// upright at rest (balanced on its light wrist, the fastest-diverging start here): arm6_hold
// 7.3e-11, 2.8e-8; arm6_waypoints 7.2e-11, 1.3e-6; arm6_circle 1.2e-10, 1.0e-5 (e-fold about
// every 0.07 s, so it reaches 1e-10 at 0.99 s: not a case at this bound, and the reason the
// bound is stated up to 1 s).
void expect_open_loop_agreement(const std::string& config) {
  const std::vector<scenario::Override> base = {
      {"duration=2"}, {"metrics.settle_time=1"}, {"metrics.certificate=off"}};
  const auto bullet_setup = scenario::load_setup(kConfigs + config, base);
  std::vector<scenario::Override> on_mujoco = base;
  on_mujoco.push_back({"plant.type=mujoco"});
  const auto mujoco_setup = scenario::load_setup(kConfigs + config, on_mujoco, bullet_setup.get());
  const sim::Result closed = scenario::run_scenario(*bullet_setup);
  ASSERT_TRUE(closed.status.completed) << closed.status.message;
  const int n = bullet_setup->scenario().dof();
  std::vector<std::vector<double>> u;
  for (int i = 1; i <= n; ++i) {
    std::string column = "u";
    column += std::to_string(i);
    column += "_Nm";
    u.push_back(closed.trajectory.column(column));
  }
  auto bullet = bullet_setup->make_plant();
  auto mujoco = mujoco_setup->make_plant();
  const scenario::Scenario& sc = bullet_setup->scenario();
  bullet->reset(sc.q0, sc.q_dot0);
  mujoco->reset(sc.q0, sc.q_dot0);
  const double h = bullet_setup->scenario().control_period;
  double up_to_1s = 0.0, up_to_2s = 0.0;
  Vector torque(n);
  // Row k holds the torque applied over tick k (from t_k to t_k + h).
  for (std::size_t k = 0; k + 1 < u[0].size(); ++k) {
    for (int i = 0; i < n; ++i) torque(i) = u[static_cast<std::size_t>(i)][k];
    bullet->step(torque, h);
    mujoco->step(torque, h);
    const double d = (bullet->positions() - mujoco->positions()).cwiseAbs().maxCoeff();
    if (bullet->time() <= 1.0 + 1e-12) up_to_1s = std::max(up_to_1s, d);
    up_to_2s = std::max(up_to_2s, d);
  }
  std::printf("%s open loop: max |q_bullet - q_mujoco| %.3g rad up to 1 s, %.3g rad up to 2 s\n",
              config.c_str(), up_to_1s, up_to_2s);
  EXPECT_LT(up_to_1s, 1e-10) << config;
}

TEST(EngineAgreement, OpenLoopReplayAgreesForOneSecond) {
  for (const char* config :
       {"bullet_urdf_model.yaml", "bullet_paper_model.yaml", "arms/planar2_circle.yaml",
        "arms/arm6_hold.yaml", "arms/arm6_waypoints.yaml"}) {
    expect_open_loop_agreement(config);
  }
}

}  // namespace
}  // namespace pera::tests
