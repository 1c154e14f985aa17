// The baselines: each law's formula at a state, computed torque's exact error dynamics on its own
// model, the filtered velocity estimate, clamping and faults.
#include "pera/control/baseline_controllers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>

#include "paper_setup.hpp"
#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/planning/constant_trajectory.hpp"
#include "pera/plant/model_plant.hpp"

namespace pera::control {
namespace {

using testing::pera_limits;
using testing::vec3;

// The paper's law stays q-only; the baselines that read velocity have their own interface.
static_assert(
    std::is_same_v<decltype(&StateFeedbackController::update),
                   const ControlOutput& (StateFeedbackController::*)(double, const Vector&,
                                                                     const Vector&) noexcept>);
static_assert(std::is_base_of_v<Controller, FilteredPdGravityController>);
static_assert(!std::is_base_of_v<Controller, PdGravityController>);

PdGains gains(const Vector& k_p, const Vector& k_d, double cutoff = 0.0) {
  PdGains g;
  g.k_p = k_p;
  g.k_d = k_d;
  g.velocity_cutoff = cutoff;
  return g;
}

// Gravity by central differences of the potential energy: a second path to dV/dq (step 1e-6
// rad, error ~1e-10 N m for this smooth V).
Vector gravity_by_differences(const model::RobotModel& m, const Vector& q) {
  Vector g(q.size());
  for (int i = 0; i < q.size(); ++i) {
    Vector a = q, b = q;
    a(i) += 1e-6;
    b(i) -= 1e-6;
    g(i) = (m.potential_energy(a) - m.potential_energy(b)) / 2e-6;
  }
  return g;
}

TEST(Baselines, PdGravityIsItsFormula) {
  auto model = std::make_shared<model::PaperModel>();
  auto circle = std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
  const Vector k_p = vec3(50, 20, 30), k_d = vec3(3, 2, 1);
  PdGravityController c(model, circle, gains(k_p, k_d), Vector::Constant(3, 1e6));
  const Vector q = vec3(0.05, 0.1, 1.0), v = vec3(0.2, -0.1, 0.3);
  const double t = 2.7;
  const ControlOutput& out = c.update(t, q, v);
  const planning::TrajectorySample d = circle->sample(t);
  const Vector g = gravity_by_differences(*model, q);
  for (int i = 0; i < 3; ++i) {
    const double expected = g(i) + k_p(i) * (d.q(i) - q(i)) + k_d(i) * (d.q_dot(i) - v(i));
    EXPECT_NEAR(out.command(i), expected, 1e-8);  // the differences' error, not the law's
  }
  EXPECT_EQ(out.status, ControlStatus::kOk);
}

// On its own model, with limits it never reaches, computed torque makes every joint's error a
// critically damped second-order system: e(t) = (e0 + (e0_dot + w e0) t) exp(-w t). Sampled at
// 1 kHz with the torque held (w h = 0.01), the discrete loop follows that within 1.5% of e0.
TEST(Baselines, ComputedTorqueGivesTheDesignedErrorDynamics) {
  auto model = std::make_shared<model::PaperModel>();
  const Vector q_d = vec3(0.3, 0.2, 1.2);
  auto hold = std::make_shared<planning::ConstantTrajectory>(q_d);
  const double w = 10.0;
  const Vector e0 = vec3(0.05, -0.04, 0.03);
  const Vector limits = Vector::Constant(3, 1e6);
  ComputedTorqueController c(model, hold,
                             gains(Vector::Constant(3, w * w), Vector::Constant(3, 2 * w)), limits);
  plant::ModelPlant plant(std::make_shared<model::EquationsOfMotion>(model), 1e-4);
  plant.reset(q_d + e0, Vector::Zero(3));
  const double h = 1e-3;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * h;
    const ControlOutput& out = c.update(t, plant.positions(), plant.velocities());
    for (int i = 0; i < 3; ++i) {
      const double expected = (e0(i) + w * e0(i) * t) * std::exp(-w * t);
      ASSERT_NEAR(out.error(i), expected, 0.015 * std::abs(e0(i))) << "joint " << i << " t " << t;
    }
    plant.step(out.torque, h);
  }
}

// A ramp q = v t: the backward difference is exactly v, so the low-pass estimate after k ticks is
// v (1 - exp(-w h)^k) (the first tick has no difference and estimates zero).
TEST(Baselines, FilteredVelocityFollowsTheLowPass) {
  auto model = std::make_shared<model::PaperModel>();
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0, 0, 0));
  const double w = 200.0, h = 1e-3;
  FilteredPdGravityController c(model, hold, gains(vec3(1, 1, 1), vec3(0, 0, 0), w),
                                Vector::Constant(3, 1e6));
  const Vector v = vec3(0.3, -0.2, 0.1);
  for (int k = 0; k <= 30; ++k) {
    c.update(k * h, v * (k * h));
    const double expected = 1.0 - std::pow(std::exp(-w * h), k);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(c.internal_state()(i), v(i) * expected, 1e-12) << k;
  }
}

TEST(Baselines, ClampsAndLatchesFaults) {
  auto model = std::make_shared<model::PaperModel>();
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0, 0, 0));
  PdGravityController c(model, hold, gains(vec3(1000, 1000, 1000), vec3(0, 0, 0)), pera_limits());
  const ControlOutput& big = c.update(0.0, vec3(1, 1, 1), vec3(0, 0, 0));
  EXPECT_EQ(big.status, ControlStatus::kClamped);
  EXPECT_EQ(big.clamped_joints, 0b111u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(std::abs(big.torque(i)), pera_limits()(i));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.update(0.001, vec3(nan, 0, 0), vec3(0, 0, 0)).status,
            ControlStatus::kFaultNonFiniteInput);
  const ControlOutput& after = c.update(0.002, vec3(0, 0, 0), vec3(0, 0, 0));
  EXPECT_EQ(after.status, ControlStatus::kFaultNonFiniteInput);  // latched
  EXPECT_EQ(after.torque, Vector::Zero(3));
  c.reset();
  EXPECT_EQ(c.update(0.003, vec3(0, 0, 0), vec3(0, 0, 0)).status, ControlStatus::kOk);
  EXPECT_THROW(PdGravityController(model, hold, gains(vec3(0, 1, 1), vec3(0, 0, 0)), pera_limits()),
               std::invalid_argument);
}

}  // namespace
}  // namespace pera::control
