#include "pera/planning/inverse_kinematics.hpp"

#include <Eigen/SVD>
#include <algorithm>

namespace pera::planning {

IkResult solve_position_ik(const model::ToolKinematics& kin, const Eigen::Vector3d& target,
                           const Vector& q_start, const Vector& posture, const IkOptions& o) {
  IkResult r;
  r.q = q_start;
  const Eigen::Index n = q_start.size();
  const int m = o.axes.count();
  const int rank_max = static_cast<int>(std::min<Eigen::Index>(m, n));
  for (r.iterations = 0;; ++r.iterations) {
    Eigen::Vector3d e = target - kin.position(r.q);
    model::PositionJacobian j = kin.jacobian(r.q);
    // A coordinate outside the task: its rows zeroed rather than removed, so that the task of
    // all three axes does exactly the arithmetic it did before task axes existed (the same
    // bytes out). A zero row adds a zero singular value, sorted after the task's m.
    for (int a = 0; a < 3; ++a) {
      if (o.axes.named[static_cast<std::size_t>(a)]) continue;
      e(a) = 0.0;
      j.row(a).setZero();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd sigma = svd.singularValues();
    r.residual = e.norm();
    r.sigma_min = sigma(rank_max - 1);
    // The posture error in the null space: I - J^+ J = the right singular vectors beyond the
    // rank. A singular value below 1e-12 m/rad counts as zero (J's entries are ~1 m/rad).
    Vector null_error = Vector::Zero(n);
    if (n > m) {
      int rank = 0;
      while (rank < rank_max && sigma(rank) > 1e-12) ++rank;
      const Eigen::MatrixXd v = svd.matrixV().rightCols(n - rank);
      null_error = v * (v.transpose() * (posture - r.q));
    }
    if (r.residual <= o.tolerance && null_error.norm() <= o.posture_tolerance) {
      r.converged = true;
      return r;
    }
    if (r.iterations >= o.max_iterations) return r;
    // Damped least squares on the SVD: J^T (J J^T + l^2)^-1 = sum s_i / (s_i^2 + l^2) v_i u_i^T.
    Vector dq = Vector::Zero(n);
    const Eigen::MatrixXd& u = svd.matrixU();
    const Eigen::MatrixXd& v = svd.matrixV();
    for (int i = 0; i < rank_max; ++i) {
      const double s = sigma(i);
      dq += (s / (s * s + o.damping * o.damping) * u.col(i).dot(e)) * v.col(i);
    }
    dq += o.posture_gain * null_error;
    const double step = dq.norm();
    if (step > o.max_step) dq *= o.max_step / step;
    r.q += dq;
  }
}

}  // namespace pera::planning
