// The sampled joint loop's spectral radius against the closed loop itself: the real
// PassivityController driving a ModelPlant of a one-joint arm whose inertia is constant and whose
// gravity torque is zero (a disc turning about the vertical), started a micro-radian off, so that
// tanh stays in its linear zone. The error's growth or decay per tick, read off the simulation,
// must be the eigenvalue analysis's spectral radius. And the starting-gains design against the
// polynomial it claims: a triple pole at -omega.
#include "pera/analysis/joint_loop_stability.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pera/analysis/starting_gains.hpp"
#include "pera/model/equations_of_motion.hpp"
#include "pera/model/rigid_chain_model.hpp"
#include "pera/planning/constant_trajectory.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/plant/sensed_plant.hpp"

namespace pera::analysis {
namespace {

// A disc of inertia `inertia` about the vertical axis z: gravity along -z exerts no torque.
std::shared_ptr<const model::RigidChainModel> disc(double inertia) {
  model::RigidChainParameters p;
  model::RigidBody b;
  b.mass = 1.0;
  b.inertia = Eigen::Vector3d(inertia, inertia, inertia).asDiagonal();
  p.bodies.push_back(b);
  return std::make_shared<model::RigidChainModel>(p);
}

// The per-tick factor of max |e| over the last of two windows of `window` ticks each, after
// `settle` ticks: (max over window 2 / max over window 1)^(1 / window).
double measured_factor(const JointLoop& l, double alpha, int settle, int window) {
  const double beta = l.stiffness / alpha;
  const auto model = disc(l.inertia);
  control::PassivityGains g;
  g.alpha = Vector::Constant(1, alpha);
  g.beta = Vector::Constant(1, beta);
  g.k_c = Vector::Constant(1, l.k_c);
  g.r_c = Vector::Constant(1, l.r_c);
  const auto hold = std::make_shared<planning::ConstantTrajectory>(Vector::Zero(1));
  control::PassivityController c(model, hold, g, Vector::Constant(1, 1e9), Vector::Zero(1));
  std::unique_ptr<plant::Plant> p = std::make_unique<plant::ModelPlant>(
      std::make_shared<model::EquationsOfMotion>(model), l.period / 4.0);
  plant::SensorOptions s;
  s.delay_ticks = l.delay_ticks;
  if (l.delay_ticks > 0) p = std::make_unique<plant::SensedPlant>(std::move(p), s);
  p->reset(Vector::Constant(1, 1e-9), Vector::Zero(1));
  double max1 = 0.0, max2 = 0.0;
  for (int k = 0; k < settle + 2 * window; ++k) {
    const control::ControlOutput& out = c.update(k * l.period, p->measured_positions());
    const double e = std::abs(p->positions()(0));
    if (k >= settle + window) {
      max2 = std::max(max2, e);
    } else if (k >= settle) {
      max1 = std::max(max1, e);
    }
    p->step(out.torque, l.period);
  }
  return std::pow(max2 / max1, 1.0 / window);
}

// The paper's experiment gains of joint 1 (alpha 11, beta 400, K_c 30, R_c 1e-4) on an inertia
// of 0.05 kg m^2: almost no x_c damping, so the sampled loop grows; the paper's simulation gains
// of joint 1 (alpha 11, beta 40, K_c 1, R_c 0.4) on 0.2 kg m^2: it decays; and the latter with
// 3 ticks of delay. The simulation integrates the plant with RK4 at h/4 and x_c with the
// controller's own RK4 substeps, so it is the same loop to about 1e-6 per tick; windows of whole
// oscillations leave the envelope's phase error (measured: 8e-5 a tick for the oscillating loop,
// 1e-8 for the two whose slowest mode is real).
TEST(JointLoopStability, SpectralRadiusIsTheSimulatedGrowthPerTick) {
  struct Case {
    JointLoop loop;
    double alpha;
    int settle, window;
  };
  // The growing loop: short windows, so that the error stays within tanh's linear zone (1e-9
  // rad times 1.02^400 is 4e-6 rad, beta z = 2e-3). The decaying ones: long enough a settling
  // for the second slowest mode (0.985 a tick) to fade below 1e-10 of the slowest.
  const Case cases[] = {
      {{4400.0, 0.05, 30.0, 1e-4, 0.0, 1e-3, 0}, 11.0, 100, 150},
      {{440.0, 0.2, 1.0, 0.4, 0.0, 1e-3, 0}, 11.0, 1500, 500},
      {{440.0, 0.2, 1.0, 0.4, 0.0, 1e-3, 3}, 11.0, 1500, 500},
  };
  for (const Case& c : cases) {
    const JointLoopStability s = sampled_loop_stability(c.loop);
    const double measured = measured_factor(c.loop, c.alpha, c.settle, c.window);
    EXPECT_NEAR(measured, s.spectral_radius, 2e-4)
        << "stiffness " << c.loop.stiffness << " delay " << c.loop.delay_ticks;
  }
  EXPECT_FALSE(sampled_loop_stability(cases[0].loop).stable());
  EXPECT_TRUE(sampled_loop_stability(cases[1].loop).stable());
}

TEST(JointLoopStability, ViscousFrictionDampsTheLoop) {
  JointLoop l{4400.0, 0.05, 30.0, 1e-4, 0.0, 1e-3, 0};
  const double without = sampled_loop_stability(l).spectral_radius;
  l.viscous = 5.0;
  EXPECT_LT(sampled_loop_stability(l).spectral_radius, without);
}

TEST(JointLoopStability, BadValuesAreRefused) {
  EXPECT_THROW(sampled_loop_stability({0.0, 1.0, 1.0, 1.0, 0.0, 1e-3, 0}), std::invalid_argument);
  EXPECT_THROW(sampled_loop_stability({1.0, 1.0, 1.0, 1.0, 0.0, 1e-3, 51}), std::invalid_argument);
}

// The design's continuous loop, M s^3 + M R_c (k + K_c) s^2 + k s + k R_c K_c over M, must be
// (s + omega)^3 where M_ii is largest: coefficients 3 omega, 3 omega^2, omega^3 (relative
// rounding only).
TEST(StartingGains, PlaceATriplePoleAtTheBandwidth) {
  const auto model = disc(0.3);
  const auto hold = std::make_shared<planning::ConstantTrajectory>(Vector::Zero(1));
  StartingGainsRequest r;
  r.torque_limits = Vector::Constant(1, 4.0);
  r.period = 1e-3;
  r.duration = 1.0;
  r.bandwidth = 30.0;
  const StartingGains s = starting_gains(*model, *hold, r);
  const double k = s.gains.alpha(0) * s.gains.beta(0), kc = s.gains.k_c(0), rc = s.gains.r_c(0);
  const double m = 0.3, w = 30.0;
  EXPECT_DOUBLE_EQ(s.bandwidth(0), w);
  EXPECT_NEAR(rc * (k + kc), 3.0 * w, 1e-12 * w);
  EXPECT_NEAR(k / m, 3.0 * w * w, 1e-12 * w * w);
  EXPECT_NEAR(k * rc * kc / m, w * w * w, 1e-12 * w * w * w);
  EXPECT_DOUBLE_EQ(s.gains.alpha(0), 2.0);  // half the 4 N m: no gravity, no feedforward here
  EXPECT_TRUE(s.spectral_radius(0) < 1.0);
}

// Asked for a bandwidth the period cannot carry, the design halves it until the sampled loop is
// stable (at 1 kHz, 2000 rad/s is omega h = 3.5).
TEST(StartingGains, HalveATooFastBandwidth) {
  const auto model = disc(0.3);
  const auto hold = std::make_shared<planning::ConstantTrajectory>(Vector::Zero(1));
  StartingGainsRequest r;
  r.torque_limits = Vector::Constant(1, 4.0);
  r.duration = 1.0;
  r.bandwidth = 2000.0;
  const StartingGains s = starting_gains(*model, *hold, r);
  EXPECT_LT(s.bandwidth(0), 2000.0);
  EXPECT_LT(s.spectral_radius(0), 1.0);
  JointLoop l{
      s.gains.alpha(0) * s.gains.beta(0), 0.3, s.gains.k_c(0), s.gains.r_c(0), 0.0, 1e-3, 0};
  EXPECT_TRUE(sampled_loop_stability(l).stable());
  l.stiffness *= 4.0;  // twice the bandwidth: what the halving rejected
  l.k_c *= 4.0;
  l.r_c /= 2.0;
  EXPECT_FALSE(sampled_loop_stability(l).stable());
}

}  // namespace
}  // namespace pera::analysis
