#include "pera/control/lyapunov.hpp"

#include <cmath>
#include <numbers>

namespace pera::control {

double log_cosh(double x) {
  // ln cosh x = |x| + ln(1 + e^{-2|x|}) - ln 2: no overflow, exact to round-off.
  const double a = std::abs(x);
  return a + std::log1p(std::exp(-2.0 * a)) - std::numbers::ln2;
}

double momentum_error_energy(const model::RobotModel& model, const Vector& q,
                             const Vector& velocity_error) {
  // Pt = Psi^-1 e_dot with Psi^-T Psi^-1 = M, so Pt^T Pt = e_dot^T M e_dot exactly: the kinetic
  // energy of the velocity error, from M alone (no Cholesky factor, which cost as much again).
  const Matrix m = model.mass_matrix(q);
  return 0.5 * velocity_error.dot(m * velocity_error);
}

namespace {
double controller_state_energy(const Vector& k_c, const Vector& x_c) {
  return 0.5 * x_c.dot(k_c.cwiseProduct(x_c));
}
}  // namespace

double saturated_lyapunov(const model::RobotModel& model, const Vector& alpha, const Vector& beta,
                          const Vector& k_c, const Vector& z, const Vector& x_c, const Vector& q,
                          const Vector& velocity_error) {
  double potential = 0.0;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    potential += alpha(i) / beta(i) * log_cosh(beta(i) * z(i));
  }
  return potential + momentum_error_energy(model, q, velocity_error) +
         controller_state_energy(k_c, x_c);
}

double linear_lyapunov(const model::RobotModel& model, const Vector& k_i, const Vector& k_c,
                       const Vector& z, const Vector& x_c, const Vector& q,
                       const Vector& velocity_error) {
  return 0.5 * z.dot(k_i.cwiseProduct(z)) + momentum_error_energy(model, q, velocity_error) +
         controller_state_energy(k_c, x_c);
}

}  // namespace pera::control
