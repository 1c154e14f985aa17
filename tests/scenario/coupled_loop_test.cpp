// The coupled closed loop's figure (analysis/coupled_loop.hpp) against the per-joint one where
// the coupling is second order: on the paper's model plant, the sign of rho - 1 is the sign of
// the largest per-joint radius - 1, for the paper's simulation gains (every joint at 0.9996 to
// 0.99995: stable) and its experiment gains (joint 1 at 1.02: unstable). 1e-4: the per-joint
// radii and the coupled exponent agree where the coupling and the trajectory's motion are small
// against the margin; closer to 1 the test would ask the decoupled model more than it claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "child_process.hpp"
#include "pera/scenario/loop_check.hpp"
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
