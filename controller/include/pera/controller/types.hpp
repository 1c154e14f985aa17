// Vector and matrix types shared by the controller library.
//
// Sizes are known at run time (a URDF decides the number of joints) but bounded by kMaxDof, so
// every vector and matrix lives on the stack: no heap allocation in the control loop, also not
// for the AutoDiff scalars that give the exact derivatives of Psi(q).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace pera::control {

/// Largest number of joints a robot model may have (7-DoF arms are the common upper end).
inline constexpr int kMaxDof = 7;

template <typename Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
template <typename Scalar>
using MatrixX =
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;

using Vector = VectorX<double>;
using Matrix = MatrixX<double>;

/// Forward-mode AutoDiff scalar with up to kMaxDof directional derivatives (one per joint).
using AutoDiff = Eigen::AutoDiffScalar<Vector>;
using AutoDiffVector = VectorX<AutoDiff>;
using AutoDiffMatrix = MatrixX<AutoDiff>;

/// The plain value of a scalar, for comparisons and checks inside templated code.
inline double value_of(double x) { return x; }
template <typename Derivatives>
double value_of(const Eigen::AutoDiffScalar<Derivatives>& x) {
  return x.value();
}

/// q seeded as the independent variables: derivative of q_i is the i-th unit vector.
AutoDiffVector seed_autodiff(const Vector& q);

}  // namespace pera::control
