// The control law's discrete-time behaviour, clamping and interface.
#include "pera/control/passivity_controller.hpp"
#include "paper_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "coupled_test_model.hpp"
#include "pera/control/cholesky.hpp"
#include "pera/control/lyapunov.hpp"
#include "pera/control/port_hamiltonian.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/robot_dynamics.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/planning/constant_trajectory.hpp"

namespace pera::control {

using namespace pera::model;  // the robot models and their dynamics
namespace {

using testing::paper_gains;
using testing::pera_limits;
using testing::vec3;

// The signature is the guarantee that no velocity reaches the law: update(t, q) only.
static_assert(std::is_same_v<decltype(&Controller::update),
                             const ControlOutput& (Controller::*)(double, const Vector&)>);

// At the first tick x_c = x_c0 and u = dV/dq(q) - alpha tanh(beta (q - q_d + x_c0)) + u_ff(t),
// term by term from the paper's formula.
TEST(PassivityController, FirstTickIsThePaperFormula) {
  auto model = std::make_shared<PaperModel>();
  auto circle = std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
  const PassivityGains g = paper_gains();
  const Vector x_c0 = vec3(0.01, -0.02, 0.03);
  PassivityController c(model, circle, g, pera_limits(), x_c0);
  const Vector q = vec3(0.05, 0.1, 1.0);
  const double t = 1.3;
  const ControlOutput& out = c.update(t, q);
  const planning::TrajectorySample d = circle->sample(t);
  const Vector expected_ff =
      model->mass_matrix(d.q) * d.q_ddot + coriolis_forces(*model, d.q, d.q_dot);
  for (int i = 0; i < 3; ++i) {
    const double z = q(i) - d.q(i) + x_c0(i);
    const double expected =
        model->potential_gradient(q)(i) - g.alpha(i) * std::tanh(g.beta(i) * z) + expected_ff(i);
    EXPECT_NEAR(out.command(i), expected, 1e-12);
  }
  EXPECT_EQ(c.internal_state(), x_c0);
}

// Between ticks x_c follows x_c_dot = -R_c(alpha tanh(beta (e_k + x_c)) + K_c x_c) with the error
// e_k of the previous tick held (docs/control_law.md, "Sampling alignment"). Reference: the same
// scalar ODE integrated with 10^5 explicit midpoint steps (a different method, global error ~1e-9
// here).
TEST(PassivityController, ControllerStateIntegratesWithTheErrorHeld) {
  auto model = std::make_shared<PaperModel>();
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 1.0));
  const PassivityGains g = paper_gains();
  PassivityController c(model, hold, g, pera_limits(), Vector::Zero(3));
  const Vector q = vec3(0.02, -0.05, 1.1);
  c.update(0.0, q);
  const double period = 0.05;           // long, so that several RK4 substeps are taken
  c.update(period, q + vec3(1, 1, 1));  // the new q must not affect x_c over the last period
  const Vector e = q - vec3(0.0, 0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    double x = 0.0;
    const int steps = 100000;
    const double h = period / steps;
    auto f = [&](double xc) {
      return -g.r_c(i) * (g.alpha(i) * std::tanh(g.beta(i) * (e(i) + xc)) + g.k_c(i) * xc);
    };
    for (int s = 0; s < steps; ++s) x += h * f(x + 0.5 * h * f(x));
    // The controller's RK4 substeps keep h * rate <= 0.2, whose global error is about
    // (h rate)^4 / 120 * (rate T) ~ 1e-5 of x at most (measured: 1e-6 on joint 3). Using the new
    // q, or letting the error move inside the period, would be off by 100% of x.
    EXPECT_NEAR(c.internal_state()(i), x, 1e-5 * std::abs(x)) << "joint " << i;
    EXPECT_GT(std::abs(x), 1e-3);  // x_c did move, so the comparison means something
  }
}

// The command is clamped per joint to its limit, reported with a flag, and the unclamped value
// is kept.
TEST(PassivityController, ClampsToThePerJointLimitsAndReportsIt) {
  auto model = std::make_shared<PaperModel>();
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 0.0));
  PassivityGains g = paper_gains();
  g.alpha = vec3(100, 1.0, 1.0);  // joint 1's feedback alone exceeds its 18.77 N m
  const Vector limits = pera_limits();
  PassivityController c(model, hold, g, limits, Vector::Zero(3));
  const ControlOutput& out = c.update(0.0, vec3(0.5, 0.0, 0.0));
  EXPECT_LT(out.command(0), -limits(0));
  EXPECT_EQ(out.torque(0), -limits(0));
  EXPECT_EQ(out.clamped_joints, 1u);
  EXPECT_EQ(out.torque(1), out.command(1));
  EXPECT_EQ(out.torque(2), out.command(2));
}

// The saturated feedback can never exceed alpha, whatever the error: |u - dV/dq - u_ff| < alpha.
TEST(PassivityController, SaturatedFeedbackIsBoundedByAlpha) {
  auto model = std::make_shared<PaperModel>();
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 0.0));
  const PassivityGains g = paper_gains();
  const double inf = std::numeric_limits<double>::infinity();
  PassivityController c(model, hold, g, vec3(inf, inf, inf), Vector::Zero(3));
  const Vector q = vec3(3.0, -2.0, 2.5);
  const ControlOutput& out = c.update(0.0, q);
  const Vector feedback = out.command - model->potential_gradient(q);  // u_ff = 0 when holding
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(feedback(i)), g.alpha(i));
  EXPECT_EQ(out.clamped_joints, 0u);
}

TEST(PassivityController, RejectsBadConfigurationAndTimeGoingBack) {
  auto model = std::make_shared<PaperModel>();
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 0.0));
  PassivityGains g = paper_gains();
  g.k_c = vec3(1, 0, 1);
  EXPECT_THROW(PassivityController(model, hold, g, pera_limits(), Vector::Zero(3)),
               std::invalid_argument);
  g = paper_gains();
  g.alpha = Vector::Ones(2);
  EXPECT_THROW(PassivityController(model, hold, g, pera_limits(), Vector::Zero(3)),
               std::invalid_argument);
  PassivityController c(model, hold, paper_gains(), pera_limits(), Vector::Zero(3));
  // update never throws (real-time contract): bad input is a latched fault in the status, the
  // fault tests (controller_faults_test.cpp) check its torque and state.
  c.update(1.0, Vector::Zero(3));
  EXPECT_EQ(c.update(0.5, Vector::Zero(3)).status, ControlStatus::kFaultTimeReversed);
  c.reset();
  c.update(1.0, Vector::Zero(3));
  EXPECT_EQ(c.update(2.0, Vector::Zero(2)).status, ControlStatus::kFaultWrongSize);
}

// Reset brings back the first-tick behaviour exactly (sweeps reuse controllers).
TEST(PassivityController, ResetRestoresTheInitialState) {
  auto model = std::make_shared<PaperModel>();
  auto circle = std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
  PassivityController c(model, circle, paper_gains(), pera_limits(), Vector::Zero(3));
  const Vector first = c.update(0.0, vec3(0.1, 0.2, 0.3)).command;
  c.update(0.001, vec3(0.1, 0.2, 0.3));
  c.reset();
  EXPECT_EQ(c.update(0.0, vec3(0.1, 0.2, 0.3)).command, first);
  EXPECT_EQ(c.internal_state(), Vector::Zero(3));
}

// The law hands out the q_d(t) it sampled, for its own trajectory at that tick's t only: the
// runner records it instead of sampling again, so anything else must get none.
TEST(PassivityController, HandsOutTheDesiredSampleOfItsLastGoodTick) {
  const auto model = std::make_shared<PaperModel>();
  auto circle = std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
  const planning::CircleTrajectory same_circle(0.2, 10.0, 0.48);  // equal, another object
  PassivityController c(model, circle, paper_gains(), pera_limits(), Vector::Zero(3));
  EXPECT_EQ(c.desired_sample(*circle, 0.0), nullptr);  // no tick yet
  c.update(0.0, vec3(0.1, 0.2, 0.3));
  c.update(0.25, vec3(0.1, 0.2, 0.3));
  const planning::TrajectorySample* s = c.desired_sample(*circle, 0.25);
  ASSERT_NE(s, nullptr);
  const planning::TrajectorySample expected = circle->sample(0.25);
  EXPECT_EQ(s->q, expected.q);
  EXPECT_EQ(s->q_dot, expected.q_dot);
  EXPECT_EQ(s->q_ddot, expected.q_ddot);
  EXPECT_EQ(c.desired_sample(*circle, 0.0), nullptr);  // an earlier tick's time
  EXPECT_EQ(c.desired_sample(same_circle, 0.25), nullptr);
  // A faulting tick keeps no sample of its own time.
  const Vector nan = Vector::Constant(3, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(is_fault(c.update(0.5, nan).status));
  EXPECT_EQ(c.desired_sample(*circle, 0.5), nullptr);
  c.reset();
  EXPECT_EQ(c.desired_sample(*circle, 0.25), nullptr);
}

// H_sat's kinetic part is 1/2 Pt^T Pt with Pt = Psi^-1 e_dot; momentum_error_energy computes
// it as 1/2 e_dot^T M e_dot. The reference is the definition: Pt from the reversed Cholesky
// factor of M (which is Psi^-1, as H_J was computed before), on random states of the paper's
// model and of a 5-joint coupled model. Both sum a few products of O(1) terms, so they agree to
// a few ulps of the energy: 1e-14 relative.
TEST(Lyapunov, MomentumErrorEnergyIsHalfTheSquaredNormOfPt) {
  const std::vector<std::shared_ptr<const model::RobotModel>> models = {
      std::make_shared<PaperModel>(), std::make_shared<testing::CoupledTestModel>(5)};
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), speed(-4.0, 4.0);
  for (const auto& model : models) {
    const int n = model->dof();
    for (int trial = 0; trial < 200; ++trial) {
      Vector q(n), e_dot(n);
      for (int i = 0; i < n; ++i) {
        q(i) = angle(rng);
        e_dot(i) = speed(rng);
      }
      const Vector pt =
          reversed_cholesky_lower<double>(model->mass_matrix(q)).triangularView<Eigen::Lower>() *
          e_dot;
      const double reference = 0.5 * pt.squaredNorm();
      EXPECT_NEAR(momentum_error_energy(*model, q, e_dot), reference, 1e-14 * reference)
          << model->name() << " trial " << trial;
    }
  }
}

TEST(Lyapunov, LogCoshIsExactAndDoesNotOverflow) {
  for (double x : {-3.0, -0.5, 0.0, 1e-8, 0.7, 12.0}) {
    EXPECT_NEAR(log_cosh(x), std::log(std::cosh(x)), 1e-15 * (1.0 + std::abs(x)));
  }
  EXPECT_NEAR(log_cosh(1000.0), 1000.0 - std::log(2.0), 1e-12);
}

}  // namespace
}  // namespace pera::control
