#include "pera/controller/port_hamiltonian.hpp"

#include "pera/controller/cholesky.hpp"

namespace pera::control {

Matrix psi(const RobotModel& model, const Vector& q) {
  return lower_triangular_inverse<double>(reversed_cholesky_lower<double>(model.mass_matrix(q)));
}

PsiDerivatives psi_derivatives(const RobotModel& model, const Vector& q) {
  const int n = model.dof();
  // Psi^-1 is the reversed Cholesky factor of M (see cholesky.hpp): one factorization on
  // AutoDiff scalars gives Psi^-1 and all of its partial derivatives exactly.
  const AutoDiffMatrix w = reversed_cholesky_lower<AutoDiff>(model.mass_matrix_autodiff(seed_autodiff(q)));
  PsiDerivatives d;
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
    // d(Psi) = -Psi d(Psi^-1) Psi.
    d.dpsi[static_cast<std::size_t>(k)] = -d.psi * dw * d.psi;
  }
  return d;
}

namespace {
// Column j of G_i is (dPsi_j/dq) Psi_i: the derivative of column j along the vector field Psi_i.
Matrix directional_derivative_of_columns(const PsiDerivatives& d, int i) {
  const Eigen::Index n = d.psi.rows();
  Matrix g = Matrix::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) g += d.dpsi[static_cast<std::size_t>(k)] * d.psi(k, i);
  return g;
}
}  // namespace

Vector psi_lie_bracket(const PsiDerivatives& d, int i, int j) {
  // [f, g] = (dg/dq) f - (df/dq) g with f = Psi_i, g = Psi_j.
  return directional_derivative_of_columns(d, i).col(j) -
         directional_derivative_of_columns(d, j).col(i);
}

Matrix gyroscopic_matrix(const PsiDerivatives& d, const Vector& momentum) {
  const Eigen::Index n = d.psi.rows();
  // J_ij = -P^T Psi^-1 [Psi_i, Psi_j] = -w^T (G_i.col(j) - G_j.col(i)), w = Psi^-T P.
  // With A_ij = w^T G_i.col(j), J = -(A - A^T): skew-symmetric by construction.
  const Vector w = d.psi_inverse.transpose() * momentum;
  Matrix a(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.row(i) = w.transpose() * directional_derivative_of_columns(d, static_cast<int>(i));
  }
  return -(a - a.transpose());
}

Vector feedforward_torque(const RobotModel& model, const Vector& q_d, const Vector& q_d_dot,
                          const Vector& q_d_ddot) {
  const PsiDerivatives d = psi_derivatives(model, q_d);
  const Eigen::Index n = q_d.size();
  const Vector momentum = d.psi_inverse * q_d_dot;
  // d/dt (Psi^-1(q_d) q_d_dot) = (sum_k d(Psi^-1)/dq_k q_d_dot_k) q_d_dot + Psi^-1 q_d_ddot.
  Matrix dpsi_inverse_dt = Matrix::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    dpsi_inverse_dt += d.dpsi_inverse[static_cast<std::size_t>(k)] * q_d_dot(k);
  }
  const Vector momentum_dot = dpsi_inverse_dt * q_d_dot + d.psi_inverse * q_d_ddot;
  const Matrix j = gyroscopic_matrix(d, momentum);
  return d.psi_inverse.transpose() * (momentum_dot - j * momentum);
}

}  // namespace pera::control
