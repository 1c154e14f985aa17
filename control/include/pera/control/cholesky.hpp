// Small dense factorizations written over the scalar type, so that they run unchanged on
// AutoDiff scalars (Eigen's own decompositions pivot and compare, which AutoDiff does not need
// and which cost time at these sizes: n <= kMaxDof).
#pragma once

#include <cmath>
#include <stdexcept>

#include "pera/model/types.hpp"

namespace pera::control {

/// Lower-triangular W with positive diagonal and W^T W = A: the "reversed" Cholesky factor
/// (the ordinary one of A with rows and columns in reverse order, transposed back), computed
/// directly from the last column to the first. For A = M(q) this is exactly Psi(q)^-1, since
/// Psi^-T Psi^-1 = M (docs/control_law.md): one factorization gives Psi^-1 and, on AutoDiff
/// scalars, all its derivatives, with no matrix inverse on the way. Returns false (w then
/// unspecified) when A is not positive definite: the form the control path uses, which must not
/// throw.
template <typename Scalar>
bool try_reversed_cholesky_lower(const MatrixX<Scalar>& a, MatrixX<Scalar>& w) {
  using std::sqrt;
  const Eigen::Index n = a.rows();
  w.setZero(n, n);
  // (W^T W)_ij = sum_{k >= j} W_ki W_kj for i <= j, so column j of W only needs rows k > j.
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    Scalar d = a(j, j);
    for (Eigen::Index k = j + 1; k < n; ++k) d -= w(k, j) * w(k, j);
    if (!(value_of(d) > 0.0)) return false;
    w(j, j) = sqrt(d);
    for (Eigen::Index i = 0; i < j; ++i) {
      Scalar s = a(i, j);
      for (Eigen::Index k = j + 1; k < n; ++k) s -= w(k, i) * w(k, j);
      w(j, i) = s / w(j, j);
    }
  }
  return true;
}

/// try_reversed_cholesky_lower for callers outside the control path.
/// Throws std::domain_error when A is not positive definite.
template <typename Scalar>
MatrixX<Scalar> reversed_cholesky_lower(const MatrixX<Scalar>& a) {
  MatrixX<Scalar> w;
  if (!try_reversed_cholesky_lower(a, w))
    throw std::domain_error("matrix is not positive definite");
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
