// The bench's other arms (assets/arms, made by tools/make_arm_urdf.py): a 2-joint planar arm
// and a 6-joint arm load as URDF robots, and designed gains (controller.gains: auto) bring each
// from rest onto a pose, a Cartesian circle and joint waypoints on Bullet with no clamped tick.
// Nothing was tuned for them.
#include <gtest/gtest.h>

#include <string>

#include "pera/cli/gain_check.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/urdf/mass_changes.hpp"

namespace pera::tests {
namespace {

const std::string kArms = std::string(PERA_SOURCE_DIR) + "/configs/arms/";

// Max |error| after 3 s (1 s after the blend ends) measured 7.3e-14 rad (planar2) and 7.5e-11
// rad (arm6, whose waist is the slowest loop: 0.997 a tick where M_11 is smallest). The bound,
// 1e-8 rad, is more than 100x both: a design that lost its damping or a model that disagrees
// with the plant leaves errors orders of magnitude larger, while 0.05 rad would not notice.
void expect_holds(const std::string& config, int dof) {
  const scenario::Scenario s = scenario::load_scenario(kArms + config);
  ASSERT_EQ(s.dof(), dof);
  EXPECT_EQ(urdf::tip_link(*s.plant.model.description), "tool0");
  EXPECT_TRUE(cli::gain_check(*scenario::compile(s), false).warnings.empty());
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  for (int i = 0; i < dof; ++i) {
    EXPECT_LT(r.metrics.max_abs_error_after_settle(i), 1e-8) << config << " joint " << i + 1;
    EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0)
        << config << " joint " << i + 1;
  }
}

TEST(OtherArms, PlanarTwoJointArmHoldsAPose) { expect_holds("planar2_hold.yaml", 2); }

TEST(OtherArms, SixJointArmHoldsAPose) { expect_holds("arm6_hold.yaml", 6); }

// A Cartesian circle of the tool frame (inverse kinematics before the run, the null-space
// posture on the redundant arm) and joint waypoints, each on Bullet with designed gains. The
// bound is the paper's 0.05 rad on every joint, and a regression bound about 3x the largest
// joint error measured here (max over joints after settle: planar2 circle 3.8e-6, waypoints
// 8.9e-6; arm6 circle 1.3e-5, waypoints 1.3e-4 rad, on the wrist pitch), so that a loop that
// loses its damping fails long before the paper's bound.
void expect_tracks(const std::string& config, int dof, double regression_bound) {
  const scenario::Scenario s = scenario::load_scenario(kArms + config);
  ASSERT_EQ(s.dof(), dof);
  EXPECT_TRUE(cli::gain_check(*scenario::compile(s), false).warnings.empty()) << config;
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  for (int i = 0; i < dof; ++i) {
    EXPECT_LT(r.metrics.max_abs_error_after_settle(i), 0.05) << config << " joint " << i + 1;
    EXPECT_LT(r.metrics.max_abs_error_after_settle(i), regression_bound)
        << config << " joint " << i + 1;
    EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0)
        << config << " joint " << i + 1;
    EXPECT_LE(r.metrics.max_abs_command(i), r.metrics.torque_limit(i)) << config;
  }
}

TEST(OtherArms, PlanarArmDrawsACircleInItsPlane) {
  expect_tracks("planar2_circle.yaml", 2, 1.2e-5);
}

TEST(OtherArms, PlanarArmFollowsJointWaypoints) {
  expect_tracks("planar2_waypoints.yaml", 2, 3e-5);
}

TEST(OtherArms, SixJointArmDrawsACircle) { expect_tracks("arm6_circle.yaml", 6, 4e-5); }

TEST(OtherArms, SixJointArmFollowsJointWaypoints) { expect_tracks("arm6_waypoints.yaml", 6, 4e-4); }

// The 7-joint reference chain (tests/data/urdf/chain7.urdf, Panda-like) through joint waypoints
// with designed gains: measured max |error| 1.8e-4 rad (joint 3), no clamped tick. The bound is
// the paper's 0.05 rad and a regression bound about 3x the largest joint's, as above. The
// certificate is off: its radius along this path costs seconds of CPU (docs/torque_certificate.md,
// issue 17's open part), and it is not what this test is about.
TEST(OtherArms, SevenJointChainFollowsJointWaypoints) {
  const std::string config =
      std::string(PERA_SOURCE_DIR) + "/tests/scenarios/chain7_waypoints.yaml";
  const scenario::Scenario s = scenario::load_scenario(config, {{"metrics.certificate=off"}});
  ASSERT_EQ(s.dof(), 7);
  EXPECT_TRUE(cli::gain_check(*scenario::compile(s), false).warnings.empty());
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  for (int i = 0; i < 7; ++i) {
    EXPECT_LT(r.metrics.max_abs_error_after_settle(i), 6e-4) << "joint " << i + 1;
    EXPECT_EQ(r.metrics.clamp_count[static_cast<std::size_t>(i)], 0) << "joint " << i + 1;
  }
}

}  // namespace
}  // namespace pera::tests
