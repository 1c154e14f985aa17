// Small dense factorizations written over the scalar type, so that they run unchanged on
// AutoDiff scalars (Eigen's own decompositions pivot and compare, which AutoDiff does not need
// and which cost time at these sizes: n <= kMaxDof).
#pragma once

#include <cmath>
#include <stdexcept>

#include "pera/controller/types.hpp"

namespace pera::control {

/// Lower-triangular L with positive diagonal and L L^T = A (A symmetric positive definite).
/// Throws std::domain_error when A is not positive definite.
template <typename Scalar>
MatrixX<Scalar> cholesky_lower(const MatrixX<Scalar>& a) {
  using std::sqrt;
  const Eigen::Index n = a.rows();
  MatrixX<Scalar> l = MatrixX<Scalar>::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Scalar d = a(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(value_of(d) > 0.0)) throw std::domain_error("matrix is not positive definite");
    l(j, j) = sqrt(d);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      Scalar s = a(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s / l(j, j);
    }
  }
  return l;
}

/// Lower-triangular W with positive diagonal and W^T W = A: the "reversed" Cholesky factor,
/// obtained from the ordinary one of A with its rows and columns in reverse order.
/// For A = M(q) this is exactly Psi(q)^-1, since Psi^-T Psi^-1 = M (DESIGN.md), with no matrix
/// inverse on the way: one factorization gives Psi^-1 and, on AutoDiff scalars, its derivatives.
template <typename Scalar>
MatrixX<Scalar> reversed_cholesky_lower(const MatrixX<Scalar>& a) {
  const Eigen::Index n = a.rows();
  MatrixX<Scalar> reversed(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) reversed(i, j) = a(n - 1 - i, n - 1 - j);
  // reversed = L L^T, so a = (E L E)(E L E)^T with E the exchange matrix; U = E L E is upper
  // triangular and W = U^T is lower triangular with W^T W = a.
  const MatrixX<Scalar> l = cholesky_lower(reversed);
  MatrixX<Scalar> w(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) w(i, j) = l(n - 1 - j, n - 1 - i);
  return w;
}

/// Inverse of a lower-triangular matrix with non-zero diagonal, by forward substitution.
template <typename Scalar>
MatrixX<Scalar> lower_triangular_inverse(const MatrixX<Scalar>& l) {
  const Eigen::Index n = l.rows();
  MatrixX<Scalar> inv = MatrixX<Scalar>::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    inv(j, j) = Scalar(1.0) / l(j, j);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      Scalar s = Scalar(0.0);
      for (Eigen::Index k = j; k < i; ++k) s -= l(i, k) * inv(k, j);
      inv(i, j) = s / l(i, i);
    }
  }
  return inv;
}

}  // namespace pera::control
