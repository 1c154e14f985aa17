#include "pera/control/port_hamiltonian.hpp"

#include <stdexcept>

#include "pera/control/cholesky.hpp"

namespace pera::control {

Matrix psi(const model::RobotModel& model, const Vector& q) {
  return lower_triangular_inverse<double>(reversed_cholesky_lower<double>(model.mass_matrix(q)));
}

Vector momentum(const model::RobotModel& model, const Vector& q, const Vector& q_dot) {
  return reversed_cholesky_lower<double>(model.mass_matrix(q)).triangularView<Eigen::Lower>() *
         q_dot;
}

bool try_psi_derivatives(const model::RobotModel& model, const Vector& q, PsiDerivatives& d) {
  const int n = model.dof();
  AutoDiffMatrix w;
  if (!try_reversed_cholesky_lower<AutoDiff>(model.mass_matrix_autodiff(seed_autodiff(q)), w)) {
    return false;
  }
  d.psi_inverse.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d.psi_inverse(i, j) = w(i, j).value();
  d.psi = lower_triangular_inverse<double>(d.psi_inverse);
  for (int k = 0; k < n; ++k) {
    Matrix& dw = d.dpsi_inverse[static_cast<std::size_t>(k)];
    dw.resize(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        // Entries that never met a seeded variable (structural zeros, constants) carry no
        // derivative vector at all.
        const auto& der = w(i, j).derivatives();
        dw(i, j) = der.size() > 0 ? der(k) : 0.0;
      }
  }
  return true;
}

PsiDerivatives psi_derivatives(const model::RobotModel& model, const Vector& q) {
  PsiDerivatives d;
  if (!try_psi_derivatives(model, q, d)) throw std::domain_error("matrix is not positive definite");
  return d;
}

Matrix psi_partial(const PsiDerivatives& d, int k) {
  return -d.psi * d.dpsi_inverse[static_cast<std::size_t>(k)] * d.psi;
}

namespace {

// H_i = sum_k d(Psi^-1)/dq_k Psi_ki: the derivative of Psi^-1 along the vector field Psi_i.
// Since dPsi = -Psi d(Psi^-1) Psi, the matrix whose column j is (dPsi_j/dq) Psi_i is
// G_i = -Psi H_i Psi; working with H_i avoids forming the n derivatives of Psi.
Matrix derivative_of_psi_inverse_along_column(const PsiDerivatives& d, int i) {
  const Eigen::Index n = d.psi.rows();
  Matrix h = Matrix::Zero(n, n);
  for (Eigen::Index k = i; k < n; ++k) {  // Psi is lower triangular: Psi_ki = 0 for k < i
    h += d.dpsi_inverse[static_cast<std::size_t>(k)] * d.psi(k, i);
  }
  return h;
}

}  // namespace

Vector psi_lie_bracket(const PsiDerivatives& d, int i, int j) {
  // [f, g] = (dg/dq) f - (df/dq) g with f = Psi_i, g = Psi_j; (dPsi_j/dq) Psi_i = G_i.col(j).
  const Matrix gi = -d.psi * derivative_of_psi_inverse_along_column(d, i) * d.psi;
  const Matrix gj = -d.psi * derivative_of_psi_inverse_along_column(d, j) * d.psi;
  return gi.col(j) - gj.col(i);
}

Matrix gyroscopic_matrix(const PsiDerivatives& d, const Vector& momentum) {
  const Eigen::Index n = d.psi.rows();
  // J_ij = -P^T Psi^-1 [Psi_i, Psi_j] = -(A_ij - A_ji) with A_ij = P^T Psi^-1 G_i.col(j).
  // With G_i = -Psi H_i Psi this is A_ij = -P^T H_i Psi_j, so row i of A is -(P^T H_i) Psi.
  Matrix b(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    b.row(i) =
        momentum.transpose() * derivative_of_psi_inverse_along_column(d, static_cast<int>(i));
  }
  const Matrix a = -b * d.psi;
  return a.transpose() - a;
}

std::optional<Vector> try_port_hamiltonian_feedforward_torque(const model::RobotModel& model,
                                                              const Vector& q_d,
                                                              const Vector& q_d_dot,
                                                              const Vector& q_d_ddot) {
  PsiDerivatives d;
  if (!try_psi_derivatives(model, q_d, d)) return std::nullopt;
  const Eigen::Index n = q_d.size();
  const Vector momentum = d.psi_inverse * q_d_dot;
  // d/dt (Psi^-1(q_d) q_d_dot) = (sum_k d(Psi^-1)/dq_k q_d_dot_k) q_d_dot + Psi^-1 q_d_ddot.
  Matrix dpsi_inverse_dt = Matrix::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    dpsi_inverse_dt += d.dpsi_inverse[static_cast<std::size_t>(k)] * q_d_dot(k);
  }
  const Vector momentum_dot = dpsi_inverse_dt * q_d_dot + d.psi_inverse * q_d_ddot;
  const Matrix j = gyroscopic_matrix(d, momentum);
  return Vector(d.psi_inverse.transpose() * (momentum_dot - j * momentum));
}

Vector port_hamiltonian_feedforward_torque(const model::RobotModel& model, const Vector& q_d,
                                           const Vector& q_d_dot, const Vector& q_d_ddot) {
  std::optional<Vector> u = try_port_hamiltonian_feedforward_torque(model, q_d, q_d_dot, q_d_ddot);
  if (!u) throw std::domain_error("matrix is not positive definite");
  return *u;
}

std::optional<Vector> try_feedforward_torque(const model::RobotModel& model, const Vector& q_d,
                                             const Vector& q_d_dot, const Vector& q_d_ddot) {
  Vector u;
  if (model.fast_inverse_dynamics(q_d, q_d_dot, q_d_ddot, model::WithGravity::kNo, u)) return u;
  return try_port_hamiltonian_feedforward_torque(model, q_d, q_d_dot, q_d_ddot);
}

Vector feedforward_torque(const model::RobotModel& model, const Vector& q_d, const Vector& q_d_dot,
                          const Vector& q_d_ddot) {
  Vector u;
  if (model.fast_inverse_dynamics(q_d, q_d_dot, q_d_ddot, model::WithGravity::kNo, u)) return u;
  return port_hamiltonian_feedforward_torque(model, q_d, q_d_dot, q_d_ddot);
}

}  // namespace pera::control
