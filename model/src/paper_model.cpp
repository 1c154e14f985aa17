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

bool PaperModel::fast_inverse_dynamics(const Vector& q, const Vector& v, const Vector& a,
                                       WithGravity gravity, Vector& torque) const noexcept {
  if (q.size() != 3 || v.size() != 3 || a.size() != 3) return false;
  // The header's closed form; ma = (m1 + m2) L1^2 is mass_matrix_impl's a.
  const double ma = (p_.m1 + p_.m2) * p_.L1 * p_.L1;
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double m11 = p_.I1 + p_.I2 + p_.I3 + ma * s1 * s1;
  const double m13 = p_.I3 * c1;
  const double v1v1 = v(0) * v(0);
  torque.resize(3);  // within kMaxDof: no allocation
  torque(0) = m11 * a(0) + m13 * a(2) + ma * s1 * c1 * v1v1;
  torque(1) = (p_.I2 + p_.I3 + ma) * a(1);
  torque(2) = m13 * a(0) + p_.I3 * a(2) - p_.I3 * s1 * v1v1;
  if (gravity == WithGravity::kYes) torque += potential_gradient_impl(q);
  return true;
}

bool PaperModel::fast_mass_matrix_and_bias(const Vector& q, const Vector& v, Matrix& mass_matrix,
                                           Vector& bias) const noexcept {
  if (q.size() != 3 || v.size() != 3) return false;
  // mass_matrix_impl, potential_gradient_impl and fast_inverse_dynamics's C v (the header),
  // sharing the sines and cosines.
  const double ma = (p_.m1 + p_.m2) * p_.L1 * p_.L1;
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double s3 = std::sin(q(2)), c3 = std::cos(q(2));
  const double k1 = (p_.m1 / 3.0 + p_.m2) * p_.g * p_.L1;
  const double k2 = p_.m2 * p_.g * p_.L2 / 3.0;
  mass_matrix.setZero(3, 3);  // within kMaxDof: no allocation
  mass_matrix(0, 0) = p_.I1 + p_.I2 + p_.I3 + ma * s1 * s1;
  mass_matrix(1, 1) = p_.I2 + p_.I3 + ma;
  mass_matrix(2, 2) = p_.I3;
  mass_matrix(0, 2) = p_.I3 * c1;
  mass_matrix(2, 0) = mass_matrix(0, 2);
  const double v1v1 = v(0) * v(0);
  bias.resize(3);
  bias(0) = ma * s1 * c1 * v1v1 + (k1 * s1 + k2 * (c2 * c1 * s3 + s1 * c3));
  bias(1) = -k2 * s2 * s1 * s3;
  bias(2) = -p_.I3 * s1 * v1v1 + k2 * (c2 * s1 * c3 + c1 * s3);
  return true;
}

}  // namespace pera::model
