#include "pera/planning/cartesian_circle_trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pera::planning {

namespace {

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

void circle_axes(const CartesianCircle& c, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d n = c.normal.normalized();
  Eigen::Vector3d ref = -Eigen::Vector3d::UnitZ();
  if (std::abs(n.dot(ref)) > 1.0 - 1e-9) ref = Eigen::Vector3d::UnitX();
  u = (ref - n.dot(ref) * n).normalized();
  v = n.cross(u);
}

Eigen::Vector3d circle_point(const CartesianCircle& c, double t) {
  Eigen::Vector3d u, v;
  circle_axes(c, u, v);
  const double th = c.start_angle + 2.0 * std::numbers::pi * t / c.period;
  return c.center + c.radius * (std::cos(th) * u + std::sin(th) * v);
}

std::shared_ptr<const QuinticSplineTrajectory> make_cartesian_circle_trajectory(
    const CartesianCircle& circle, const model::ToolKinematics& kin, const Vector& posture,
    int samples, const TaskAxes& axes) {
  if (!(circle.radius > 0.0) || !(circle.period > 0.0) || !(circle.normal.norm() > 0.0) ||
      samples < 8 || posture.size() != kin.dof()) {
    throw std::invalid_argument("cartesian circle: bad radius, period, normal or posture");
  }
  const int n = kin.dof();
  const double h = circle.period / samples;
  auto where = [&](int k) {
    const double deg =
        std::fmod(circle.start_angle * 180.0 / std::numbers::pi + 360.0 * k / samples, 360.0);
    return "at " + fmt("%.1f", deg < 0 ? deg + 360.0 : deg) +
           " deg on the circle (t = " + fmt("%.4g", k * h) + " s)";
  };
  std::vector<Vector> q = solve_ik_along_path(
      kin, posture, samples + 1, [&](int k) { return circle_point(circle, k * h); }, where,
      "cartesian_circle", axes);
  // After a full turn the solution must be the first one again (the posture task makes it a
  // function of the point; without it an arm could drift along its self-motion).
  const double gap = (q.back() - q.front()).cwiseAbs().maxCoeff();
  if (gap > 1e-6) {
    throw std::invalid_argument("cartesian_circle: after a full turn the joints are " +
                                fmt("%.3g", gap) +
                                " rad away from where they started: the path is not periodic "
                                "in joint space; choose another trajectory.posture");
  }
  q.back() = q.front();
  // Velocities and accelerations at the samples: fourth-order central differences on the
  // closed loop of samples (errors h^4 |q^(5)| / 30 and h^4 |q^(6)| / 90).
  SplineKnots knots;
  knots.q = q;
  knots.q_dot.assign(q.size(), Vector::Zero(n));
  knots.q_ddot.assign(q.size(), Vector::Zero(n));
  knots.times.resize(q.size());
  auto at = [&](int k) -> const Vector& {
    return q[static_cast<std::size_t>(((k % samples) + samples) % samples)];
  };
  for (int k = 0; k <= samples; ++k) {
    knots.times[static_cast<std::size_t>(k)] = k * h;
    const Vector &a = at(k - 2), &b = at(k - 1), &c = at(k), &d = at(k + 1), &e = at(k + 2);
    knots.q_dot[static_cast<std::size_t>(k)] = (a - 8.0 * b + 8.0 * d - e) / (12.0 * h);
    knots.q_ddot[static_cast<std::size_t>(k)] =
        (-a + 16.0 * b - 30.0 * c + 16.0 * d - e) / (12.0 * h * h);
  }
  knots.times.back() = circle.period;
  return std::make_shared<const QuinticSplineTrajectory>(knots, AfterLastKnot::kRepeat);
}

}  // namespace pera::planning
