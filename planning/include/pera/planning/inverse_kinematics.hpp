// Position inverse kinematics of a tool frame (docs/trajectories.md, "Inverse kinematics"):
// damped least squares on the position error of the task's axes (task_axes.hpp: the rows of e
// and J of the other coordinates are zero, so the solver neither sees nor moves them), with a
// posture task in the null space of that Jacobian for an arm redundant to the task (n > m, the
// task's m axes),
//   dq = J^T (J J^T + lambda^2 I)^-1 e + (I - J^+ J) k_p (q_posture - q),   e = x* - p(q),
// the step's length limited, until |e| and the null-space posture error are below tolerance.
// The damping keeps the step bounded near a singularity; the null-space projector is the exact
// one (from the SVD), so that at the solution the posture term vanishes on its own and the
// position error is zero: the converged q minimises |q - q_posture| locally among the
// configurations that reach x*. Not real-time code: it runs before a run.
#pragma once

#include <Eigen/Core>

#include "pera/model/tool_kinematics.hpp"
#include "pera/planning/task_axes.hpp"

namespace pera::planning {

struct IkOptions {
  double damping = 1e-3;             ///< lambda [m]
  double posture_gain = 1.0;         ///< k_p, per iteration (0..1]
  double max_step = 0.2;             ///< largest |dq| per iteration [rad]
  double tolerance = 1e-13;          ///< on |e| [m]
  double posture_tolerance = 1e-11;  ///< on |(I - J^+ J)(q_posture - q)| [rad]
  int max_iterations = 500;
  TaskAxes axes;  ///< the coordinates of the target solved for (default: all three)
};

struct IkResult {
  Vector q;
  double residual = 0.0;  ///< |e| at the end [m]
  /// The task Jacobian's min(m, n)-th singular value at the end [m/rad] (m: the task's axes).
  double sigma_min = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// Solves p(q) = target (its task axes) starting from q_start. Never throws; see `converged`.
IkResult solve_position_ik(const model::ToolKinematics& kinematics, const Eigen::Vector3d& target,
                           const Vector& q_start, const Vector& posture,
                           const IkOptions& options = {});

}  // namespace pera::planning
