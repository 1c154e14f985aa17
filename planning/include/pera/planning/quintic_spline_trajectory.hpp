// A piecewise quintic Hermite trajectory: on each segment [t_k, t_k+1] every joint follows the
// quintic that takes the knots' positions, velocities and accelerations at both ends, so q_d,
// q_d_dot and q_d_ddot are continuous at every knot (C2) whatever the knot values are. The
// knot velocities and accelerations are chosen by the builders (waypoint_trajectory.hpp,
// cartesian_circle.hpp; docs/trajectories.md has the maths).
//
// The coefficients are computed once in the constructor; sample() finds the segment by binary
// search and evaluates the polynomials: no allocation, real-time safe.
#pragma once

#include <vector>

#include "pera/planning/trajectory.hpp"

namespace pera::planning {

/// What the trajectory does after its last knot.
enum class AfterLastKnot {
  kHold,    ///< stays at the last position (the last velocity and acceleration must be zero)
  kRepeat,  ///< starts over: periodic, the last knot must equal the first (position,
            ///< velocity, acceleration)
};

/// The knots of a spline: times [s] and per time the joint positions, velocities and
/// accelerations (all of the same size).
struct SplineKnots {
  std::vector<double> times;
  std::vector<Vector> q, q_dot, q_ddot;
};

class QuinticSplineTrajectory final : public Trajectory {
 public:
  /// Throws std::invalid_argument for fewer than 2 knots, times not starting at 0 or not
  /// strictly increasing, non-finite values, sizes that differ, or knot values that contradict
  /// `after` (kHold: a moving last knot; kRepeat: a last knot that is not the first).
  QuinticSplineTrajectory(const SplineKnots& knots, AfterLastKnot after);

  int dof() const override { return dof_; }
  TrajectorySample sample(double t) const override;

  /// The time of the last knot [s].
  double end_time() const { return times_.back(); }
  int segments() const { return static_cast<int>(times_.size()) - 1; }

 private:
  int dof_ = 0;
  AfterLastKnot after_;
  std::vector<double> times_;
  /// Per segment and joint the six coefficients c_0..c_5 of p(s) = sum c_i s^i, s in [0, 1]
  /// the segment's normalised time: index (segment * dof + joint) * 6 + i.
  std::vector<double> coefficients_;
  Vector last_q_;
};

}  // namespace pera::planning
