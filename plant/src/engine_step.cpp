#include "engine_step.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pera::plant {

int whole_physics_steps(double dt, double physics_step, const std::string& plant) {
  const double ratio = dt / physics_step;
  const double whole = std::round(ratio);
  if (!(whole >= 1.0) || std::abs(ratio - whole) > 1e-9 * whole) {
    throw std::invalid_argument(plant + ": step " + std::to_string(dt) +
                                " s is not a whole number of physics steps of " +
                                std::to_string(physics_step) + " s");
  }
  return static_cast<int>(whole);
}

bool clamp_torque(const Vector& u, const Vector& limits, Vector& applied) {
  bool clamped = false;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    applied(i) = std::clamp(u(i), -limits(i), limits(i));
    clamped = clamped || applied(i) != u(i);
  }
  return clamped;
}

}  // namespace pera::plant
