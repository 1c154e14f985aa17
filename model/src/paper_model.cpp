#include "pera/model/paper_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pera::model {

namespace {
void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("paper model: ") + name +
                                " must be positive and finite (not " + std::to_string(value) + ")");
  }
}
}  // namespace

PaperModel::PaperModel(const PaperModelParameters& parameters) : p_(parameters) {
  if (!(p_.g >= 0.0) || !std::isfinite(p_.g)) {
    throw std::invalid_argument("paper model: g must be >= 0 and finite");
  }
  require_positive(p_.L1, "L1");
  require_positive(p_.L2, "L2");
  require_positive(p_.m1, "m1");
  require_positive(p_.m2, "m2");
  require_positive(p_.I1, "I1");
  require_positive(p_.I2, "I2");
  require_positive(p_.I3, "I3");
}

double PaperModel::potential_energy(const Vector& q) const {
  const double b =
      std::cos(q(1)) * std::sin(q(0)) * std::sin(q(2)) - std::cos(q(0)) * std::cos(q(2));
  return -(p_.m1 / 3.0 + p_.m2) * p_.g * p_.L1 * std::cos(q(0)) + p_.m2 * p_.g * p_.L2 * b / 3.0;
}

double PaperModel::potential_derivative_bound(std::span<const int> joints) const {
  // The header derives it: k2 for the arm's b(q) term, k1 more when only q1 is differentiated.
  const double k1 = (p_.m1 / 3.0 + p_.m2) * p_.g * p_.L1;
  const double k2 = p_.m2 * p_.g * p_.L2 / 3.0;
  return std::all_of(joints.begin(), joints.end(), [](int j) { return j == 0; }) ? k1 + k2 : k2;
}

}  // namespace pera::model
