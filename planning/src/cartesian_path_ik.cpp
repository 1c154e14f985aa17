#include "pera/planning/cartesian_path_ik.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace pera::planning {

namespace {

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// The singular values of the task's rows of the position Jacobian at q (largest first).
Eigen::VectorXd task_singular_values(const model::ToolKinematics& kin, const TaskAxes& axes,
                                     const Vector& q) {
  Eigen::MatrixXd j = kin.jacobian(q);
  for (int a = 0; a < 3; ++a) {
    if (!axes.named[static_cast<std::size_t>(a)]) j.row(a).setZero();
  }
  return Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues();
}

// The first subset of `size` axes (in x, y, z order) that the arm moves in `size` directions
// at the configurations: a suggestion for trajectory.task_axes; empty when none is.
std::string axes_the_arm_follows(const model::ToolKinematics& kin, int size,
                                 const std::vector<Vector>& configurations) {
  for (int mask = 1; mask < 8; ++mask) {
    TaskAxes t;
    for (int a = 0; a < 3; ++a) t.named[static_cast<std::size_t>(a)] = ((mask >> a) & 1) != 0;
    if (t.count() == size && task_directions(kin, t, configurations) == size) return t.text();
  }
  return "";
}

// The task has more axes than the arm has directions: say so, with the axes that would do.
[[noreturn]] void throw_too_many_axes(const model::ToolKinematics& kin, const TaskAxes& axes,
                                      int directions, const std::vector<Vector>& configurations,
                                      const std::string& at, const std::string& name) {
  const int m = axes.count();
  const Eigen::VectorXd sigma = task_singular_values(kin, axes, configurations.back());
  const double sigma_m = m <= sigma.size() ? sigma(m - 1) : 0.0;
  const std::string hint = axes_the_arm_follows(kin, directions, configurations);
  throw std::invalid_argument(
      name + ": the task's axes " + axes.text() + " need " + std::to_string(m) +
      " independent directions of the tool point; the arm moves it in " +
      std::to_string(directions) + " " + at + " (smallest singular value " + fmt("%.3g", sigma_m) +
      " m/rad): name the axes it can follow with trajectory.task_axes" +
      (hint.empty() ? "" : " (" + hint + ")"));
}

}  // namespace

int task_directions(const model::ToolKinematics& kin, const TaskAxes& axes,
                    const std::vector<Vector>& configurations) {
  int best = 0;
  auto rank_at = [&](const Vector& q) {
    const Eigen::VectorXd sigma = task_singular_values(kin, axes, q);
    int rank = 0;
    while (rank < sigma.size() && sigma(rank) > 1e-12) ++rank;
    best = std::max(best, rank);
  };
  for (const Vector& q : configurations) rank_at(q);
  // Offsets of no special angle (not multiples of pi / 2, different per joint), so that a
  // configuration list of singular points (a stretched arm's posture) still finds the arm's
  // generic rank.
  if (!configurations.empty()) {
    for (int k = 1; k <= 3; ++k) {
      Vector q = configurations.front();
      for (Eigen::Index i = 0; i < q.size(); ++i) q(i) += 0.7 * k + 0.31 * static_cast<double>(i);
      rank_at(q);
    }
  }
  return best;
}

std::vector<Vector> solve_ik_along_path(const model::ToolKinematics& kin, const Vector& posture,
                                        int count, const std::function<Eigen::Vector3d(int)>& point,
                                        const std::function<std::string(int)>& where,
                                        const std::string& name, const TaskAxes& axes) {
  std::vector<Vector> q(static_cast<std::size_t>(count));
  Vector guess = posture;
  IkOptions options;
  options.axes = axes;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d x = point(k);
    const IkResult r = solve_position_ik(kin, x, guess, posture, options);
    if (!r.converged || r.sigma_min < kSingularSigma) {
      // Failing everywhere, not here: the arm has fewer directions than the task has axes (a
      // 2-joint arm converges on a path in its plane, and fails only off it).
      const int directions = task_directions(kin, axes, {posture, r.q});
      if (directions < axes.count()) {
        throw_too_many_axes(kin, axes, directions, {posture, r.q}, where(k), name);
      }
    }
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
