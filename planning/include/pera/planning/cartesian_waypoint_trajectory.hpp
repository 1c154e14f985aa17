// A Cartesian waypoint path of the tool frame for any arm (trajectory type
// `cartesian_waypoints`, docs/trajectories.md): the points are splined in Cartesian space as
// joint waypoints are (waypoint_trajectory.hpp: C2, at rest at the first and the last point,
// holding after it), the path is sampled every `step` seconds, each sample solved by inverse
// kinematics warm-started from the previous one (cartesian_path_ik.hpp), and the joint samples
// are splined (quintic Hermite, C2) with velocities and accelerations from central differences,
// zero at both ends where the path is at rest. Real-time safe to sample, like any spline.
#pragma once

#include <memory>
#include <vector>

#include "pera/planning/cartesian_path_ik.hpp"
#include "pera/planning/quintic_spline_trajectory.hpp"

namespace pera::planning {

/// The sample step of the path [s]. The splined joints' error is largest in the last segments,
/// where the differences are of second order, and falls as step^3: 2.5e-7 m at 10 ms, 4e-9 m
/// at 2.5 ms on the test paths (docs/trajectories.md).
inline constexpr double kCartesianPathStep = 0.0025;
/// The most samples of a path (4e5: 1000 s at the default step), so that building it stays
/// bounded: 4e5 samples took 4.4 s and 165 MB for the PERA (docs/trajectories.md).
inline constexpr int kMaxCartesianPathSamples = 400000;

/// The tool path through `points` [m] at `times` [s] (from 0, strictly increasing, at least 2).
std::shared_ptr<const Trajectory> make_cartesian_path(const std::vector<double>& times,
                                                      const std::vector<Eigen::Vector3d>& points);

/// Throws std::invalid_argument for bad times or points, a path of more than
/// kMaxCartesianPathSamples samples, or where inverse kinematics fails (naming the time). Only
/// the points' `axes` coordinates are solved (the others follow from the arm).
std::shared_ptr<const QuinticSplineTrajectory> make_cartesian_waypoint_trajectory(
    const std::vector<double>& times, const std::vector<Eigen::Vector3d>& points,
    const model::ToolKinematics& kinematics, const Vector& posture,
    double step = kCartesianPathStep, const TaskAxes& axes = {});

}  // namespace pera::planning
