// Joint samples along a sampled Cartesian path of the tool frame: inverse kinematics at every
// sample, the first from the posture, each next one warm-started from the previous solution
// (continuity along the path), with the checks that make the path usable: reachable,
// non-singular, no jump between neighbouring samples (docs/trajectories.md). Shared by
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

/// q for the points point(0) .. point(count - 1). `where(k)` says in words where sample k is
/// (e.g. "at 90.0 deg on the circle (t = 2.5 s)"). Throws std::invalid_argument naming it,
/// its message starting with `name` (the trajectory type).
std::vector<Vector> solve_ik_along_path(const model::ToolKinematics& kinematics,
                                        const Vector& posture, int count,
                                        const std::function<Eigen::Vector3d(int)>& point,
                                        const std::function<std::string(int)>& where,
                                        const std::string& name);

}  // namespace pera::planning
