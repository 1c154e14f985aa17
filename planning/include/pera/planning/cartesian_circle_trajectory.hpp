// A circle of the tool frame's position for any arm (trajectory type `cartesian_circle`,
// docs/trajectories.md): the circle is sampled at a fixed angle step, each sample is solved by
// inverse kinematics warm-started from the previous one (from the posture for the first), and
// the joint samples are splined (quintic Hermite, C2) into a periodic joint trajectory:
//   x(t) = c + r (cos th(t) u + sin th(t) v),  th(t) = start_angle + 2 pi t / T,
// u the reference direction in the plane (the world -z projected onto it, or +x when the
// normal is vertical), v = n x u: counter-clockwise seen from the normal's tip.
// All of it is done in the constructor; the result samples like any spline (real-time safe).
#pragma once

#include <memory>

#include "pera/model/tool_kinematics.hpp"
#include "pera/planning/cartesian_path_ik.hpp"
#include "pera/planning/quintic_spline_trajectory.hpp"

namespace pera::planning {

struct CartesianCircle {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   ///< [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< any length > 0
  double radius = 0.1;                                ///< [m]
  double period = 10.0;                               ///< [s]
  double start_angle = 0.0;                           ///< [rad] from u
};

/// The circle's in-plane unit vectors u (angle 0) and v (angle pi/2).
void circle_axes(const CartesianCircle& c, Eigen::Vector3d& u, Eigen::Vector3d& v);
/// The point of the circle at time t [m].
Eigen::Vector3d circle_point(const CartesianCircle& c, double t);

/// Samples per period: the angle step is 2 pi / this (0.5 degree; docs/trajectories.md has the
/// accuracy it gives).
inline constexpr int kCircleSamplesPerPeriod = 720;

/// Throws std::invalid_argument naming the angle and the time on the circle where inverse
/// kinematics fails: out of reach (the residual does not vanish), singular (J's smallest singular
/// value below min_sigma), a jump between samples (the arm changes branch), or not back at its
/// start after a full turn. Only the `axes` coordinates of the circle's points are solved (a
/// planar arm's circle in its plane: the plane's two axes).
std::shared_ptr<const QuinticSplineTrajectory> make_cartesian_circle_trajectory(
    const CartesianCircle& circle, const model::ToolKinematics& kinematics, const Vector& posture,
    int samples_per_period = kCircleSamplesPerPeriod, const TaskAxes& axes = {});

}  // namespace pera::planning
