// The per-joint loop analysis against an independent discretisation written here from the
// formulas (docs/loop_analysis.md): the plant's zero-order hold by the matrix exponential of
// the augmented continuous system (not the closed forms the code uses), x_c by stepping the
// controller's RK4 formula on the scalar ODE itself, the delay line as a shift of the state.
// Then the analysis of committed scenarios against the figures measured independently when
// the issue was filed, and its margins against their definition.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/analysis/loop_analysis.hpp"
#include "pera/scenario/loop_check.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"

namespace pera::tests {
namespace {

struct Joint {
  double k, m, k_c, r_c, b, h;
  int substeps, delay;
};

// One tick of x_c' = -r (k (e + x) + K_c x), e held, by `substeps` RK4 steps.
double rk4_xc(const Joint& j, double x, double e) {
  const double dt = j.h / j.substeps;
  auto f = [&](double y) { return -j.r_c * (j.k * (e + y) + j.k_c * y); };
  for (int s = 0; s < j.substeps; ++s) {
    const double k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2),
                 k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// The spectral radius of the one-tick map of the state (e, e_dot, x_c, e_{k-1} .. e_{k-d}).
double independent_radius(const Joint& j) {
  // The plant: d/dt (e, v, u) = (v, (u - b v) / m, 0) over the tick, u held.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  a(0, 1) = 1.0;
  a(1, 1) = -j.b / j.m;
  a(1, 2) = 1.0 / j.m;
  const Eigen::Matrix3d phi = (a * j.h).exp();
  const int n = 3 + j.delay;
  const int read = j.delay == 0 ? 0 : 2 + j.delay;  // the error the law reads
  const double xc_x = rk4_xc(j, 1.0, 0.0), xc_e = rk4_xc(j, 0.0, 1.0);
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(n, n);
  for (int row = 0; row < 2; ++row) {
    map(row, 0) += phi(row, 0);
    map(row, 1) += phi(row, 1);
    // u = -k (e_read + x_c)
    map(row, read) += -j.k * phi(row, 2);
    map(row, 2) += -j.k * phi(row, 2);
  }
  map(2, 2) = xc_x;
  map(2, read) += xc_e;
  if (j.delay > 0) map(3, 0) = 1.0;
  for (int r = 4; r < n; ++r) map(r, r - 1) = 1.0;
  return map.eigenvalues().cwiseAbs().maxCoeff();
}

double code_radius(const Joint& j) {
  analysis::JointLoop l{j.k, j.m, j.k_c, j.r_c, j.b, j.h, j.delay, j.substeps};
  return analysis::sampled_loop_stability(l).spectral_radius;
}

// The paper's experiment gains (configs/bullet_experiment.yaml) at 1 kHz, joint i.
Joint experiment(int i, double m, double b = 0.0, int delay = 0) {
  const double alpha[] = {11.0, 2.0, 6.0}, beta[] = {400.0, 100.0, 120.0};
  const double k_c[] = {30.0, 20.0, 200.0}, r_c[] = {1e-4, 1e-5, 0.45};
  const double k = alpha[i] * beta[i];
  // The controller's RK4 substeps: ceil(h R_c (k + K_c) / 0.2), at least one.
  const int substeps = std::max(1, static_cast<int>(std::ceil(1e-3 * r_c[i] * (k + k_c[i]) / 0.2)));
  return {k, m, k_c[i], r_c[i], b, 1e-3, substeps, delay};
}

// 1e-6: the figures and the two discretisations agree to round-off (~1e-12); 1e-6 is
// the printed precision of the figures measured when the issue was filed.
TEST(LoopAnalysis, RadiusIsTheIndependentDiscretisation) {
  // At the paper model's M_ii: the figures the issue reports.
  const double paper_m[] = {0.054, 0.42336, 0.02};
  const double expected[] = {1.019951, 1.000117, 0.950681};
  for (int i = 0; i < 3; ++i) {
    const Joint j = experiment(i, paper_m[i]);
    EXPECT_NEAR(independent_radius(j), expected[i], 1e-6) << "joint " << i + 1;
    EXPECT_NEAR(code_radius(j), independent_radius(j), 1e-9) << "joint " << i + 1;
  }
  // Friction, delay, several substeps, a stable and an unstable loop.
  for (const Joint& j :
       {experiment(0, 0.01, 0.1, 0), experiment(1, 0.005, 0.1, 3), experiment(2, 0.02, 0.0, 7),
        Joint{4400.0, 0.05, 30.0, 1e-2, 0.05, 1e-3, 4, 2},
        Joint{200.0, 2.0, 25.0, 0.01, 0.0, 2e-3, 1, 20}}) {
    EXPECT_NEAR(code_radius(j), independent_radius(j), 1e-9) << "k " << j.k << " m " << j.m;
  }
}

// The analysis of a scenario: its radii over the plant's M_ii along the trajectory, sampled as
// the test samples it (every 15 ms), equal the independent radii's extremes.
TEST(LoopAnalysis, PlantRadiiAlongTheTrajectoryAreTheIndependentOnes) {
  const auto setup = scenario::load_setup("configs/bullet_experiment.yaml",
                                          {{"plant.friction.viscous=[0, 0, 0]"}});
  const auto a = scenario::loop_analysis(*setup);
  ASSERT_TRUE(a);
  const auto plant = scenario::make_robot_model(setup->scenario().plant.model);
  const double duration = setup->scenario().duration;
  for (int i = 0; i < 3; ++i) {
    double lo = INFINITY, hi = 0.0;
    for (int s = 0; s <= 2000; ++s) {
      const Vector q = setup->trajectory()->sample(duration * s / 2000.0).q;
      const double rho = independent_radius(experiment(i, plant->mass_matrix(q)(i, i)));
      lo = std::min(lo, rho);
      hi = std::max(hi, rho);
    }
    const auto j = static_cast<std::size_t>(i);
    EXPECT_NEAR(a->plant[j].radius_min, lo, 1e-6) << "joint " << i + 1;
    EXPECT_NEAR(a->plant[j].radius_max, hi, 1e-6) << "joint " << i + 1;
  }
  // The figures measured when the issue was filed, to their printed digits (5e-5): frictionless
  // radii [1.0033-1.0064, 1.0009-1.0096, 0.984].
  EXPECT_NEAR(a->plant[0].radius_min, 1.0033, 5e-5);
  EXPECT_NEAR(a->plant[0].radius_max, 1.0064, 5e-5);
  EXPECT_NEAR(a->plant[1].radius_min, 1.0009, 5e-5);
  EXPECT_NEAR(a->plant[1].radius_max, 1.0096, 5e-5);
  EXPECT_NEAR(a->plant[2].radius_max, 0.984, 5e-4);
  // Unstable at the plant without delay: no margins.
  EXPECT_FALSE(a->delay_margin_ticks[0]);
  EXPECT_FALSE(a->inertia_factor_low[0]);
}

// Both physics engines simulate the same URDF with the same joint friction (as joint torques):
// the analysis at the plant is the same on either, viscous friction included (MuJoCo's plant
// was once analysed without its friction, as if it were a model plant).
TEST(LoopAnalysis, ThePlantIsTheSameOnBothEngines) {
  const auto bullet = scenario::load_setup("configs/bullet_experiment.yaml");
  const auto mujoco =
      scenario::load_setup("configs/bullet_experiment.yaml", {{"plant.type=mujoco"}});
  const auto a = scenario::loop_analysis(*bullet);
  const auto b = scenario::loop_analysis(*mujoco);
  ASSERT_TRUE(a && b);
  for (std::size_t j = 0; j < 3; ++j) {
    // The same inputs to the same function: the same doubles.
    EXPECT_EQ(a->plant[j].radius_min, b->plant[j].radius_min) << "joint " << j + 1;
    EXPECT_EQ(a->plant[j].radius_max, b->plant[j].radius_max) << "joint " << j + 1;
    EXPECT_EQ(a->delay_margin_ticks[j], b->delay_margin_ticks[j]) << "joint " << j + 1;
  }
  // The friction is in: joint 2 is held just inside the unit circle by b = 0.1 (1.0009 at
  // least without it, the test above).
  EXPECT_LT(b->plant[1].radius_max, 1.0);
}

// The margins hold their definition: stable at the margin (every delay up to it, every factor
// inside the range), unstable one tick or 0.5% past it.
TEST(LoopAnalysis, MarginsAreWhereTheLoopTurnsUnstable) {
  const auto setup = scenario::load_setup("configs/paper_simulation.yaml");
  const auto a = scenario::loop_analysis(*setup);
  ASSERT_TRUE(a);
  const scenario::Scenario& s = setup->scenario();
  const auto plant = setup->plant_model();
  for (int i = 0; i < s.dof(); ++i) {
    const auto j = static_cast<std::size_t>(i);
    ASSERT_TRUE(a->delay_margin_ticks[j]) << "joint " << i + 1;
    const control::PassivityGains& g = s.controller.gains;
    const double k = g.alpha(i) * g.beta(i);
    const int substeps = std::max(
        1, static_cast<int>(std::ceil(s.control_period * g.r_c(i) * (k + g.k_c(i)) / 0.2)));
    auto worst = [&](double factor, int delay) {
      double rho = 0.0;
      for (double m : {a->plant[j].inertia_min, a->plant[j].inertia_max}) {
        rho = std::max(rho, independent_radius({k, m * factor, g.k_c(i), g.r_c(i), 0.0,
                                                s.control_period, substeps, delay}));
      }
      return rho;
    };
    const int d = *a->delay_margin_ticks[j];
    EXPECT_LT(worst(1.0, d), 1.0);
    if (d < analysis::kMaxAnalysedDelayTicks) {
      EXPECT_GE(worst(1.0, d + 1), 1.0);
    }
    ASSERT_TRUE(a->inertia_factor_low[j] && a->inertia_factor_high[j]);
    const double lo = *a->inertia_factor_low[j], hi = *a->inertia_factor_high[j];
    EXPECT_LT(worst(lo, 0), 1.0);
    EXPECT_LT(worst(hi, 0), 1.0);
    if (lo > 0.0101) {
      EXPECT_GE(worst(lo * 0.995, 0), 1.0);
    }
    if (hi < 99.0) {
      EXPECT_GE(worst(hi * 1.005, 0), 1.0);
    }
  }
}

}  // namespace
}  // namespace pera::tests
