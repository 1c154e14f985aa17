#include "pera/planning/waypoint_trajectory.hpp"

#include <stdexcept>

namespace pera::planning {

std::vector<Vector> clamped_cubic_spline_velocities(const std::vector<double>& times,
                                                    const std::vector<Vector>& q) {
  const std::size_t count = times.size();
  const Eigen::Index n = q.empty() ? 0 : q.front().size();
  std::vector<Vector> v(count, Vector::Zero(n));
  if (count < 3) return v;
  // C2 at inner knot k of the cubic Hermite segments, h_k = t_k+1 - t_k, d_k = q_k+1 - q_k:
  //   v_k-1 / h_k-1 + 2 (1/h_k-1 + 1/h_k) v_k + v_k+1 / h_k = 3 (d_k-1 / h_k-1^2 + d_k / h_k^2),
  // v_0 = v_N = 0. Strictly diagonally dominant: the Thomas algorithm needs no pivoting.
  const std::size_t inner = count - 2;
  std::vector<double> diag(inner), upper(inner);
  std::vector<Vector> rhs(inner);
  for (std::size_t i = 0; i < inner; ++i) {
    const std::size_t k = i + 1;
    const double hl = times[k] - times[k - 1], hr = times[k + 1] - times[k];
    diag[i] = 2.0 * (1.0 / hl + 1.0 / hr);
    upper[i] = 1.0 / hr;  // coefficient of v_k+1; the lower one of row i+1 is the same 1/h_k
    rhs[i] = 3.0 * ((q[k] - q[k - 1]) / (hl * hl) + (q[k + 1] - q[k]) / (hr * hr));
  }
  for (std::size_t i = 1; i < inner; ++i) {
    const double lower = upper[i - 1];
    const double m = lower / diag[i - 1];
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  v[inner] = rhs[inner - 1] / diag[inner - 1];
  for (std::size_t i = inner - 1; i-- > 0;) {
    v[i + 1] = (rhs[i] - upper[i] * v[i + 2]) / diag[i];
  }
  return v;
}

std::shared_ptr<const QuinticSplineTrajectory> make_waypoint_trajectory(
    const std::vector<double>& times, const std::vector<Vector>& q,
    const std::optional<std::vector<Vector>>& velocities) {
  if (times.size() < 2 || q.size() != times.size()) {
    throw std::invalid_argument("waypoints: need at least 2 times and one position per time");
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("waypoints: times must be strictly increasing");
    }
  }
  SplineKnots k;
  k.times = times;
  k.q = q;
  if (velocities) {
    if (velocities->size() != times.size()) {
      throw std::invalid_argument("waypoints: one velocity per time");
    }
    if (!velocities->back().isZero(0.0)) {
      throw std::invalid_argument("waypoints: the last velocity must be zero (it holds there)");
    }
    k.q_dot = *velocities;
  } else {
    k.q_dot = clamped_cubic_spline_velocities(times, q);
  }
  const Eigen::Index n = q.front().size();
  k.q_ddot.assign(times.size(), Vector::Zero(n));
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    // The cubic Hermite accelerations at knot i: at the end of the left segment and at the
    // start of the right one.
    const double hl = times[i] - times[i - 1], hr = times[i + 1] - times[i];
    const Vector left =
        (-6.0 * (q[i] - q[i - 1]) / hl + 2.0 * k.q_dot[i - 1] + 4.0 * k.q_dot[i]) / hl;
    const Vector right =
        (6.0 * (q[i + 1] - q[i]) / hr - 4.0 * k.q_dot[i] - 2.0 * k.q_dot[i + 1]) / hr;
    k.q_ddot[i] = 0.5 * (left + right);
  }
  return std::make_shared<const QuinticSplineTrajectory>(k, AfterLastKnot::kHold);
}

}  // namespace pera::planning
