#include "pera/planning/circle_trajectory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pera::planning {

CircleTrajectory::CircleTrajectory(double radius, double period, double forearm_length) {
  if (!(forearm_length > 0.0) || !std::isfinite(forearm_length)) {
    throw std::invalid_argument("circle trajectory: forearm length must be positive");
  }
  if (!(radius > 0.0 && radius < forearm_length)) {
    throw std::invalid_argument("circle trajectory: radius must be in (0, forearm length)");
  }
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("circle trajectory: period must be positive");
  }
  amplitude_ = std::asin(radius / forearm_length);
  omega_ = 2.0 * std::numbers::pi / period;
}

TrajectorySample CircleTrajectory::sample(double t) const {
  const double s = std::sin(omega_ * t);
  const double c = std::cos(omega_ * t);
  const double a = amplitude_, w = omega_;
  TrajectorySample x{Vector(3), Vector(3), Vector(3)};
  x.q << 0.0, a * s, std::numbers::pi / 2.0 - a * c;
  x.q_dot << 0.0, a * w * c, a * w * s;
  x.q_ddot << 0.0, -a * w * w * s, a * w * w * c;
  return x;
}

}  // namespace pera::planning
