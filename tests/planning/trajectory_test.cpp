// Trajectories: derivatives consistent with the positions, and the approach's smoothness.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "pera/planning/approach_trajectory.hpp"
#include "pera/planning/circle_trajectory.hpp"

namespace pera::planning {
namespace {

// Central differences of q and q_dot against the analytic q_dot and q_ddot. h = 1e-5 on
// motions of frequency <= 1 Hz: truncation ~h^2 q''' ~ 1e-10, round-off ~1e-11.
void expect_consistent_derivatives(const Trajectory& traj, double t0, double t1) {
  const double h = 1e-5;
  for (double t = t0 + h; t < t1 - h; t += (t1 - t0) / 97.0) {
    const TrajectorySample a = traj.sample(t - h), b = traj.sample(t + h), x = traj.sample(t);
    EXPECT_LE(((b.q - a.q) / (2 * h) - x.q_dot).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t;
    EXPECT_LE(((b.q_dot - a.q_dot) / (2 * h) - x.q_ddot).cwiseAbs().maxCoeff(), 1e-7)
        << "t = " << t;
  }
}

TEST(CircleTrajectory, MatchesThePaperFormula) {
  const CircleTrajectory c(0.2, 10.0, 0.48);
  const double a = std::asin(0.2 / 0.48);
  EXPECT_DOUBLE_EQ(c.amplitude(), a);
  const TrajectorySample s0 = c.sample(0.0);
  EXPECT_DOUBLE_EQ(s0.q(0), 0.0);
  EXPECT_DOUBLE_EQ(s0.q(1), 0.0);
  EXPECT_DOUBLE_EQ(s0.q(2), std::numbers::pi / 2 - a);
  const TrajectorySample s = c.sample(2.5);  // a quarter period
  EXPECT_NEAR(s.q(1), a, 1e-15);
  EXPECT_NEAR(s.q(2), std::numbers::pi / 2, 1e-15);
  expect_consistent_derivatives(c, 0.0, 10.0);
}

TEST(CircleTrajectory, RejectsImpossibleCircles) {
  EXPECT_THROW(CircleTrajectory(0.5, 10.0, 0.48), std::invalid_argument);
  EXPECT_THROW(CircleTrajectory(0.0, 10.0, 0.48), std::invalid_argument);
  EXPECT_THROW(CircleTrajectory(0.2, 0.0, 0.48), std::invalid_argument);
}

TEST(ApproachTrajectory, StartsAtRestAndJoinsTheTargetC2) {
  auto circle = std::make_shared<CircleTrajectory>(0.2, 10.0, 0.48);
  Vector q0(3);
  q0 << 0.1, -0.2, 0.3;
  const double ta = 3.0;
  const ApproachTrajectory approach(q0, circle, ta);
  const TrajectorySample s0 = approach.sample(0.0);
  EXPECT_EQ(s0.q, q0);
  EXPECT_EQ(s0.q_dot.norm(), 0.0);
  EXPECT_EQ(s0.q_ddot.norm(), 0.0);
  // Just before and at the junction, position, velocity and acceleration meet the target's:
  // the blend's s, s', s'' are continuous at x = 1, so the gap is O(dt) with dt = 1e-9.
  const TrajectorySample before = approach.sample(ta - 1e-9), target = circle->sample(ta);
  EXPECT_LE((before.q - target.q).norm(), 1e-8);
  EXPECT_LE((before.q_dot - target.q_dot).norm(), 1e-8);
  EXPECT_LE((before.q_ddot - target.q_ddot).norm(), 1e-6);
  EXPECT_EQ(approach.sample(ta + 1.0).q, circle->sample(ta + 1.0).q);
  expect_consistent_derivatives(approach, 0.0, ta);
}

TEST(ApproachTrajectory, RejectsBadArguments) {
  auto circle = std::make_shared<CircleTrajectory>(0.2, 10.0, 0.48);
  EXPECT_THROW(ApproachTrajectory(Vector::Zero(2), circle, 1.0), std::invalid_argument);
  EXPECT_THROW(ApproachTrajectory(Vector::Zero(3), circle, 0.0), std::invalid_argument);
  EXPECT_THROW(ApproachTrajectory(Vector::Zero(3), nullptr, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pera::planning
