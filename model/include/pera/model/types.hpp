// The vector and matrix types and the constants shared by every library of the project (model,
// controller, plant, app): defined once, here.
//
// Sizes are known at run time (a URDF decides the number of joints) but bounded by kMaxDof, so
// every vector and matrix lives on the stack: no heap allocation in the control loop, also not
// for the AutoDiff scalars that give the exact derivatives of Psi(q).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace pera {

/// Largest number of joints a robot model may have (7-DoF arms are the common upper end).
inline constexpr int kMaxDof = 7;

/// Standard gravity [m/s^2] (the paper's g); a URDF does not carry one.
inline constexpr double kStandardGravity = 9.81;

template <typename Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
template <typename Scalar>
using MatrixX =
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;

using Vector = VectorX<double>;
using Matrix = MatrixX<double>;

/// Forward-mode AutoDiff scalar with kMaxDof directional derivatives (one per joint; those past
/// the model's dof stay zero). A fixed size, rather than a run-time one bounded by kMaxDof: Eigen's
/// AutoDiff then needs no size checks or resizing per operation, which made it 2-3x slower.
using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, kMaxDof, 1>>;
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

}  // namespace pera
