#include "pera/planning/cartesian_path_ik.hpp"

#include <cstdio>
#include <stdexcept>

namespace pera::planning {

namespace {

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

std::vector<Vector> solve_ik_along_path(const model::ToolKinematics& kin, const Vector& posture,
                                        int count, const std::function<Eigen::Vector3d(int)>& point,
                                        const std::function<std::string(int)>& where,
                                        const std::string& name) {
  std::vector<Vector> q(static_cast<std::size_t>(count));
  Vector guess = posture;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d x = point(k);
    const IkResult r = solve_position_ik(kin, x, guess, posture);
    if (!r.converged && r.sigma_min < kSingularSigma) {
      // At the edge of the workspace (stretched or folded) the solver creeps: singular, not
      // out of reach.
      throw std::invalid_argument(
          name + ": singular " + where(k) + ": inverse kinematics creeps (" +
          fmt("%.3g", r.residual) + " m left after " + std::to_string(r.iterations) +
          " iterations) where the position Jacobian's smallest singular value is " +
          fmt("%.3g", r.sigma_min) + " m/rad (the arm stretched or folded)");
    }
    if (!r.converged) {
      throw std::invalid_argument(
          name + ": out of reach " + where(k) + ": inverse kinematics stays " +
          fmt("%.3g", r.residual) + " m from the point [" + fmt("%.4g", x.x()) + ", " +
          fmt("%.4g", x.y()) + ", " + fmt("%.4g", x.z()) + "] after " +
          std::to_string(r.iterations) + " iterations" +
          (k == 0 ? " from the posture (another posture may reach it)" : ""));
    }
    if (r.sigma_min < kSingularSigma) {
      throw std::invalid_argument(name + ": singular " + where(k) +
                                  ": the position Jacobian's smallest singular value is " +
                                  fmt("%.3g", r.sigma_min) + " m/rad (below " +
                                  fmt("%g", kSingularSigma) + ")");
    }
    // Continuity: neighbouring samples move the joints by about |dx| / sigma_min.
    if (k > 0 &&
        (r.q - q[static_cast<std::size_t>(k) - 1]).cwiseAbs().maxCoeff() > kMaxSampleJump) {
      throw std::invalid_argument(name + ": the joints jump " + where(k) +
                                  " (inverse kinematics changed branch; choose another "
                                  "trajectory.posture or move the path away from the "
                                  "workspace's edge)");
    }
    q[static_cast<std::size_t>(k)] = r.q;
    guess = r.q;
  }
  return q;
}

}  // namespace pera::planning
