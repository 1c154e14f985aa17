#include "pera/planning/cartesian_waypoint_trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "pera/planning/waypoint_trajectory.hpp"

namespace pera::planning {

std::shared_ptr<const Trajectory> make_cartesian_path(const std::vector<double>& times,
                                                      const std::vector<Eigen::Vector3d>& points) {
  std::vector<Vector> p;
  for (const Eigen::Vector3d& x : points) p.push_back(Vector(x));
  return make_waypoint_trajectory(times, p);
}

std::shared_ptr<const QuinticSplineTrajectory> make_cartesian_waypoint_trajectory(
    const std::vector<double>& times, const std::vector<Eigen::Vector3d>& points,
    const model::ToolKinematics& kin, const Vector& posture, double step, const TaskAxes& axes) {
  if (posture.size() != kin.dof() || !(step > 0.0)) {
    throw std::invalid_argument("cartesian waypoints: bad posture or step");
  }
  const auto path = make_cartesian_path(times, points);
  const double end = times.back();
  const double count = std::ceil(end / step);
  if (!(count <= kMaxCartesianPathSamples)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "cartesian_waypoints: a path of %g s takes %.6g samples of %g s, more than %d",
                  end, count, step, kMaxCartesianPathSamples);
    throw std::invalid_argument(buf);
  }
  const int samples = std::max(2, static_cast<int>(count));
  const double h = end / samples;
  auto point = [&](int k) -> Eigen::Vector3d { return path->sample(k * h).q.head<3>(); };
  auto where = [&](int k) {
    const Eigen::Vector3d x = point(k);
    char buf[160];
    std::snprintf(buf, sizeof buf, "at t = %.4g s on the path (the point [%.4g, %.4g, %.4g])",
                  k * h, x.x(), x.y(), x.z());
    return std::string(buf);
  };
  const std::vector<Vector> q =
      solve_ik_along_path(kin, posture, samples + 1, point, where, "cartesian_waypoints", axes);
  // Velocities and accelerations from central differences: fourth order inside, second order
  // next to the ends, zero at the ends (the path is at rest there, and so are the joints:
  // q_dot = dq/dx x_dot and q_ddot = dq/dx x_ddot + d2q/dx2 (x_dot, x_dot) both vanish).
  const int n = kin.dof();
  SplineKnots k;
  k.q = q;
  k.q_dot.assign(q.size(), Vector::Zero(n));
  k.q_ddot.assign(q.size(), Vector::Zero(n));
  k.times.resize(q.size());
  for (int i = 0; i <= samples; ++i) {
    k.times[static_cast<std::size_t>(i)] = i * h;
    if (i == 0 || i == samples) continue;
    const auto at = [&](int j) -> const Vector& { return q[static_cast<std::size_t>(j)]; };
    if (i == 1 || i == samples - 1) {
      k.q_dot[static_cast<std::size_t>(i)] = (at(i + 1) - at(i - 1)) / (2.0 * h);
      k.q_ddot[static_cast<std::size_t>(i)] = (at(i + 1) - 2.0 * at(i) + at(i - 1)) / (h * h);
    } else {
      k.q_dot[static_cast<std::size_t>(i)] =
          (at(i - 2) - 8.0 * at(i - 1) + 8.0 * at(i + 1) - at(i + 2)) / (12.0 * h);
      k.q_ddot[static_cast<std::size_t>(i)] =
          (-at(i - 2) + 16.0 * at(i - 1) - 30.0 * at(i) + 16.0 * at(i + 1) - at(i + 2)) /
          (12.0 * h * h);
    }
  }
  k.times.back() = end;
  return std::make_shared<const QuinticSplineTrajectory>(k, AfterLastKnot::kHold);
}

}  // namespace pera::planning
