#include "pera/plant/joint_friction.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pera::plant {

namespace {
void check(const Vector& c, int dof, const char* name) {
  if (c.size() != 0 && c.size() != dof) {
    throw std::invalid_argument(std::string("joint friction: ") + name + " has " +
                                std::to_string(c.size()) + " entries, expected " +
                                std::to_string(dof));
  }
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    if (!(c(i) >= 0.0) || !std::isfinite(c(i))) {
      throw std::invalid_argument(std::string("joint friction: ") + name + "[" + std::to_string(i) +
                                  "] must be >= 0 and finite");
    }
  }
}
}  // namespace

void JointFriction::validate(int dof) const {
  check(viscous, dof, "viscous");
  check(coulomb, dof, "coulomb");
  if (!(coulomb_velocity > 0.0) || !std::isfinite(coulomb_velocity)) {
    throw std::invalid_argument("joint friction: coulomb_velocity must be positive");
  }
}

Vector JointFriction::torque(const Vector& v) const {
  Vector tau = Vector::Zero(v.size());
  if (viscous.size() > 0) tau -= viscous.cwiseProduct(v);
  if (coulomb.size() > 0) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      tau(i) -= coulomb(i) * std::tanh(v(i) / coulomb_velocity);
    }
  }
  return tau;
}

}  // namespace pera::plant
