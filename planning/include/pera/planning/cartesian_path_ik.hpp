// Joint samples along a sampled Cartesian path of the tool frame: inverse kinematics at every
// sample, the first from the posture, each next one warm-started from the previous solution
// (continuity along the path), with the checks that make the path usable: reachable,
// non-singular, no jump between neighbouring samples (docs/trajectories.md); only the task's
// axes of each point are solved (task_axes.hpp). Shared by
// cartesian_circle_trajectory.hpp and cartesian_waypoint_trajectory.hpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pera/model/tool_kinematics.hpp"
#include "pera/planning/inverse_kinematics.hpp"

namespace pera::planning {

/// Below this smallest singular value of the position Jacobian [m/rad] a path point counts as
/// singular: the joint speed it needs is |x_dot| / sigma_min, 1000 times the tool's speed here.
inline constexpr double kSingularSigma = 1e-3;

/// Largest change of a joint between neighbouring samples [rad]: more is the solver changing
/// branch (the samples are ~0.5 degree or 10 ms apart, where joints move by milliradians).
inline constexpr double kMaxSampleJump = 0.2;

/// q for the points point(0) .. point(count - 1), their `axes` solved. `where(k)` says in
/// words where sample k is (e.g. "at 90.0 deg on the circle (t = 2.5 s)"). Throws
/// std::invalid_argument naming it, its message starting with `name` (the trajectory type);
/// where the arm cannot move the tool in as many directions as the task has axes anywhere
/// (a planar arm and a task in x, y and z), the message names the axes and says how many
/// directions the arm has, rather than calling each point singular.
std::vector<Vector> solve_ik_along_path(const model::ToolKinematics& kinematics,
                                        const Vector& posture, int count,
                                        const std::function<Eigen::Vector3d(int)>& point,
                                        const std::function<std::string(int)>& where,
                                        const std::string& name, const TaskAxes& axes = {});

/// The number of independent directions in which the arm moves the task's coordinates of
/// the tool: the largest rank of their Jacobian at the given configurations and at a few
/// fixed offsets from the first (a configuration of lower rank than the arm's is a
/// singularity of the path, not of the arm), singular values below 1e-12 m/rad counted zero.
int task_directions(const model::ToolKinematics& kinematics, const TaskAxes& axes,
                    const std::vector<Vector>& configurations);

}  // namespace pera::planning
