// Splines through waypoints: derivatives consistent with the positions, C2 at the knots, the
// clamped cubic spline checked against a cubic it must reproduce, holding after the end.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pera/planning/quintic_spline_trajectory.hpp"
#include "pera/planning/waypoint_trajectory.hpp"

namespace pera::planning {
namespace {

Vector vec(std::initializer_list<double> x) {
  Vector v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double e : x) v(i++) = e;
  return v;
}

// Central differences of q and q_dot against the analytic q_dot and q_ddot, away from the
// knots (the third derivative jumps there). h = 1e-5 s: truncation h^2 |q'''| / 6 with
// |q'''| < 1e3 rad/s^3 on these splines is < 2e-8, round-off 1e-16 / h ~ 1e-11.
void expect_consistent_derivatives(const Trajectory& traj, const std::vector<double>& knots,
                                   double t_end) {
  const double h = 1e-5;
  for (double t = h; t < t_end; t += t_end / 1013.0) {
    bool near_knot = false;
    for (double k : knots) near_knot = near_knot || std::abs(t - k) < 2 * h;
    if (near_knot) continue;
    const TrajectorySample a = traj.sample(t - h), b = traj.sample(t + h), x = traj.sample(t);
    EXPECT_LE(((b.q - a.q) / (2 * h) - x.q_dot).cwiseAbs().maxCoeff(), 2e-8) << "t = " << t;
    EXPECT_LE(((b.q_dot - a.q_dot) / (2 * h) - x.q_ddot).cwiseAbs().maxCoeff(), 2e-7)
        << "t = " << t;
  }
}

// Position, velocity and acceleration just before and after each knot: with eps = 1e-9 s the
// gap of a C2 function is eps |q'''| < 1e-6; a jump in the acceleration would show as itself.
void expect_c2_at_knots(const Trajectory& traj, const std::vector<double>& knots) {
  const double eps = 1e-9;
  for (double k : knots) {
    if (k == 0.0) continue;
    const TrajectorySample l = traj.sample(k - eps), r = traj.sample(k + eps);
    EXPECT_LE((l.q - r.q).cwiseAbs().maxCoeff(), 1e-8) << "knot " << k;
    EXPECT_LE((l.q_dot - r.q_dot).cwiseAbs().maxCoeff(), 1e-7) << "knot " << k;
    EXPECT_LE((l.q_ddot - r.q_ddot).cwiseAbs().maxCoeff(), 1e-5) << "knot " << k;
  }
}

TEST(WaypointTrajectory, PassesThroughTheWaypointsC2AndHoldsAtRest) {
  const std::vector<double> times = {0.0, 0.7, 1.5, 2.0, 3.6};
  const std::vector<Vector> q = {vec({0.0, 0.1, -0.3}), vec({0.5, -0.2, 0.4}), vec({0.2, 0.6, 0.9}),
                                 vec({-0.4, 0.3, 1.2}), vec({0.1, 0.0, 0.5})};
  const auto traj = make_waypoint_trajectory(times, q);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_LE((traj->sample(times[i]).q - q[i]).cwiseAbs().maxCoeff(), 1e-14) << i;
  }
  const TrajectorySample s0 = traj->sample(0.0);
  EXPECT_EQ(s0.q_dot.norm(), 0.0);
  EXPECT_EQ(s0.q_ddot.norm(), 0.0);
  // After the last waypoint: exactly there, at rest.
  for (double t : {3.6, 4.0, 100.0}) {
    const TrajectorySample s = traj->sample(t);
    EXPECT_EQ(s.q, q.back());
    EXPECT_EQ(s.q_dot.norm(), 0.0);
    EXPECT_EQ(s.q_ddot.norm(), 0.0);
  }
  expect_consistent_derivatives(*traj, times, 4.5);
  std::vector<double> knots = times;
  expect_c2_at_knots(*traj, knots);
}

TEST(WaypointTrajectory, ClampedCubicSplineReproducesACubicAtRestAtBothEnds) {
  // q(t) = 3 t^2 - 2 t^3 has q'(0) = q'(1) = 0: the clamped cubic spline through its samples is
  // q itself (the spline is unique), so the knot velocities must be q'(t) = 6 t - 6 t^2, an
  // independent formula. Uneven knots, so that the system's coefficients differ row by row.
  const std::vector<double> times = {0.0, 0.1, 0.25, 0.5, 0.55, 0.8, 1.0};
  std::vector<Vector> q;
  for (double t : times) q.push_back(vec({3 * t * t - 2 * t * t * t}));
  const std::vector<Vector> v = clamped_cubic_spline_velocities(times, q);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    EXPECT_NEAR(v[i](0), 6 * t - 6 * t * t, 1e-13) << "t = " << t;  // round-off of a 5x5 solve
  }
  // Inner segments are the cubic itself (the knots' accelerations are its own, 6 - 12 t).
  const auto traj = make_waypoint_trajectory(times, q);
  for (double t = 0.1; t <= 0.8; t += 0.013) {
    const TrajectorySample s = traj->sample(t);
    EXPECT_NEAR(s.q(0), 3 * t * t - 2 * t * t * t, 1e-13);
    EXPECT_NEAR(s.q_dot(0), 6 * t - 6 * t * t, 1e-12);
    EXPECT_NEAR(s.q_ddot(0), 6 - 12 * t, 1e-10);
  }
}

TEST(WaypointTrajectory, GivenVelocitiesAreMetExactly) {
  const std::vector<double> times = {0.0, 1.0, 2.5, 3.0};
  const std::vector<Vector> q = {vec({0.0, 1.0}), vec({0.4, 0.8}), vec({1.0, -0.2}),
                                 vec({1.1, 0.0})};
  const std::vector<Vector> v = {vec({0.3, 0.0}), vec({0.5, -0.6}), vec({0.2, -0.4}),
                                 vec({0.0, 0.0})};
  const auto traj = make_waypoint_trajectory(times, q, v);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const TrajectorySample s = traj->sample(times[i]);
    EXPECT_LE((s.q - q[i]).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((s.q_dot - v[i]).cwiseAbs().maxCoeff(), 1e-13);
  }
  expect_consistent_derivatives(*traj, times, 3.5);
  expect_c2_at_knots(*traj, times);
}

TEST(WaypointTrajectory, TwoWaypointsAreTheMinimumJerkMove) {
  // With v = a = 0 at both ends the quintic is q0 + (q1 - q0)(10 s^3 - 15 s^4 + 6 s^5).
  const auto traj = make_waypoint_trajectory({0.0, 2.0}, {vec({1.0}), vec({3.0})});
  for (double t = 0.0; t <= 2.0; t += 0.1) {
    const double s = t / 2.0;
    EXPECT_NEAR(traj->sample(t).q(0), 1.0 + 2.0 * s * s * s * (10 - 15 * s + 6 * s * s), 1e-14);
  }
}

TEST(WaypointTrajectory, RejectsBadInput) {
  const std::vector<Vector> q = {vec({0.0}), vec({1.0})};
  EXPECT_THROW(make_waypoint_trajectory({0.0}, {vec({0.0})}), std::invalid_argument);
  EXPECT_THROW(make_waypoint_trajectory({0.0, 0.0}, q), std::invalid_argument);
  EXPECT_THROW(make_waypoint_trajectory({0.5, 1.0}, q), std::invalid_argument);  // not from 0
  EXPECT_THROW(make_waypoint_trajectory({0.0, 1.0}, q, std::vector<Vector>{vec({0}), vec({1})}),
               std::invalid_argument);  // moving at the last waypoint
  EXPECT_THROW(make_waypoint_trajectory({0.0, 1.0}, {vec({0.0}), vec({NAN})}),
               std::invalid_argument);
}

TEST(QuinticSplineTrajectory, RepeatsAPeriodicSpline) {
  // A closed loop of knots: sampled a period later it is the same.
  SplineKnots k;
  k.times = {0.0, 1.0, 2.0};
  k.q = {vec({0.0}), vec({1.0}), vec({0.0})};
  k.q_dot = {vec({0.5}), vec({0.0}), vec({0.5})};
  k.q_ddot = {vec({0.0}), vec({-1.0}), vec({0.0})};
  const QuinticSplineTrajectory traj(k, AfterLastKnot::kRepeat);
  for (double t = 0.0; t < 2.0; t += 0.07) {
    const TrajectorySample a = traj.sample(t), b = traj.sample(t + 6.0);
    EXPECT_NEAR(a.q(0), b.q(0), 1e-12);
    EXPECT_NEAR(a.q_dot(0), b.q_dot(0), 1e-11);
  }
  expect_c2_at_knots(traj, {1.0, 2.0, 4.0});
  k.q.back() = vec({0.1});
  EXPECT_THROW(QuinticSplineTrajectory(k, AfterLastKnot::kRepeat), std::invalid_argument);
}

}  // namespace
}  // namespace pera::planning
