// Port-Hamiltonian machinery of the seed paper: Psi(q), momentum coordinates P, the gyroscopic
// matrix J(q, P) from Lie brackets of the columns of Psi, and the feedforward u_ff on a desired
// trajectory.
//
// Conventions (docs/control_law.md):
//   Psi(q): lower Cholesky factor of M(q)^-1, so Psi Psi^T = M^-1;
//   P = Psi^-1 q_dot (= Psi^T p, p = M q_dot);
//   J_ij(q, P) = -P^T Psi^-1 [Psi_i, Psi_j],  [f, g] = (dg/dq) f - (df/dq) g,
//     where Psi_i is column i of Psi seen as a vector field in q;
//   u_ff = Psi^-T(q_d) [ d/dt(Psi^-1(q_d) q_d_dot) - J_d Psi^-1(q_d) q_d_dot ].
// The feedforward equals M(q_d) q_d_ddot + C(q_d, q_d_dot) q_d_dot (tests check it against
// Christoffel symbols); with the opposite bracket sign it would be off by 50% on a rigid chain.
// That identity is also why a rigid chain's feedforward may be computed by recursive
// Newton-Euler instead (feedforward_torque), in O(n) and without AutoDiff, and the paper's model's
// in closed form: the tests keep the port-Hamiltonian formula as their reference.
#pragma once

#include <array>
#include <optional>

#include "pera/model/robot_model.hpp"

namespace pera::control {

/// Psi(q), its inverse and the exact partial derivatives of the inverse, from one AutoDiff
/// evaluation of M(q) and one factorization (Psi^-1 is the reversed Cholesky factor of M).
struct PsiDerivatives {
  Matrix psi;                                ///< Psi(q), lower triangular
  Matrix psi_inverse;                        ///< Psi(q)^-1, lower triangular
  std::array<Matrix, kMaxDof> dpsi_inverse;  ///< d(Psi^-1)/dq_k, k < dof
};

/// Psi(q) alone.
Matrix psi(const model::RobotModel& model, const Vector& q);

/// The momentum coordinates P = Psi^-1(q) q_dot (= Psi^T p with p = M q_dot).
Vector momentum(const model::RobotModel& model, const Vector& q, const Vector& q_dot);

/// Psi(q), Psi(q)^-1 and the derivatives of Psi^-1 with respect to every joint (exact: AutoDiff).
/// Throws std::domain_error when M(q) is not positive definite.
PsiDerivatives psi_derivatives(const model::RobotModel& model, const Vector& q);

/// psi_derivatives without the exception, for the control path: false (d then unspecified) when
/// M(q) is not positive definite.
bool try_psi_derivatives(const model::RobotModel& model, const Vector& q, PsiDerivatives& d);

/// dPsi/dq_k = -Psi d(Psi^-1)/dq_k Psi.
Matrix psi_partial(const PsiDerivatives& d, int k);

/// The Lie bracket [Psi_i, Psi_j] of columns i and j of Psi, as vector fields in q.
Vector psi_lie_bracket(const PsiDerivatives& d, int i, int j);

/// The gyroscopic matrix J(q, P), skew-symmetric.
Matrix gyroscopic_matrix(const PsiDerivatives& d, const Vector& momentum);

/// The feedforward torque u_ff of eq. (ud) on the desired trajectory (q_d, q_d_dot, q_d_ddot),
/// by the port-Hamiltonian formula above (AutoDiff derivatives of M, Cholesky, Lie brackets): any
/// model. Throws std::domain_error when M(q_d) is not positive definite.
Vector port_hamiltonian_feedforward_torque(const model::RobotModel& model, const Vector& q_d,
                                           const Vector& q_d_dot, const Vector& q_d_ddot);

/// port_hamiltonian_feedforward_torque without the exception: empty when M(q_d) is not positive
/// definite.
std::optional<Vector> try_port_hamiltonian_feedforward_torque(const model::RobotModel& model,
                                                              const Vector& q_d,
                                                              const Vector& q_d_dot,
                                                              const Vector& q_d_ddot);

/// u_ff as the law uses it: the model's fast inverse dynamics without gravity,
/// M(q_d) q_d_ddot + C(q_d, q_d_dot) q_d_dot (recursive Newton-Euler on a rigid chain, a closed
/// form on the paper's model), when the
/// model provides one (RobotModel::fast_inverse_dynamics), since the identity above makes it the
/// same torque; else port_hamiltonian_feedforward_torque. Throws std::domain_error when M(q_d) is
/// not positive definite (port-Hamiltonian path only).
Vector feedforward_torque(const model::RobotModel& model, const Vector& q_d, const Vector& q_d_dot,
                          const Vector& q_d_ddot);

/// feedforward_torque without the exception, for the control path (no allocation): empty when
/// M(q_d) is not positive definite.
std::optional<Vector> try_feedforward_torque(const model::RobotModel& model, const Vector& q_d,
                                             const Vector& q_d_dot, const Vector& q_d_ddot);

}  // namespace pera::control
