// A C2 trajectory through joint-space waypoints (trajectory types `waypoints` and `csv`): the
// quintic Hermite spline of quintic_spline_trajectory.hpp with knot velocities and
// accelerations chosen here (docs/trajectories.md, "Waypoints"):
//  - velocities: the given ones, or those of the cubic spline through the waypoints with zero
//    velocity at both ends (clamped: the arm starts and ends at rest), a tridiagonal system;
//  - accelerations: at an inner knot the mean of the two cubic Hermite segments' accelerations
//    there (for the cubic spline they are equal, so its inner segments are reproduced exactly);
//    zero at the first and the last knot.
// After the last waypoint it holds still, so that the last velocity must be zero.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "pera/planning/quintic_spline_trajectory.hpp"

namespace pera::planning {

/// Throws std::invalid_argument as QuinticSplineTrajectory does, and for a non-zero last
/// velocity.
std::shared_ptr<const QuinticSplineTrajectory> make_waypoint_trajectory(
    const std::vector<double>& times, const std::vector<Vector>& q,
    const std::optional<std::vector<Vector>>& velocities = std::nullopt);

/// The knot velocities of the clamped cubic spline through (times, q): zero at both ends.
std::vector<Vector> clamped_cubic_spline_velocities(const std::vector<double>& times,
                                                    const std::vector<Vector>& q);

}  // namespace pera::planning
