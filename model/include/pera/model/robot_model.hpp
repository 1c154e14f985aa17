// The robot-model interface: what a controller (and a model plant) needs to know about an arm.
//
// A model gives the mass matrix M(q) and the gradient of the potential energy dV/dq(q) of a
// fully actuated chain M(q) q_ddot + C(q, q_dot) q_dot + dV/dq(q) = u. M(q) is also evaluable
// on AutoDiff scalars, so that the derivatives of Psi(q) (and of M itself) are exact.
//
// Models are immutable after construction (MuJoCo's mjModel idea): they hold parameters, no
// state, and are safe to share between threads.
#pragma once

#include <string>

#include "pera/model/types.hpp"

namespace pera::model {

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  /// Number of joints (1..kMaxDof).
  virtual int dof() const = 0;
  /// A short name for messages and summaries ("paper", "urdf:pera", ...).
  virtual std::string name() const = 0;

  /// Joint-space inertia matrix M(q), symmetric positive definite.
  virtual Matrix mass_matrix(const Vector& q) const = 0;
  /// M(q) with AutoDiff scalars: entry derivatives are dM/dq along the seeds of q. (A name of
  /// its own: an overload of mass_matrix would make calls with Eigen expressions ambiguous.)
  virtual AutoDiffMatrix mass_matrix_autodiff(const AutoDiffVector& q) const = 0;
  /// Potential energy V(q) [J].
  virtual double potential_energy(const Vector& q) const = 0;
  /// Gradient of the potential energy dV/dq(q) [N m]: the gravity torque to compensate.
  virtual Vector potential_gradient(const Vector& q) const = 0;
};

/// Implements mass_matrix and mass_matrix_autodiff of RobotModel from one template
/// `template <class S> MatrixX<S> Derived::mass_matrix_impl(const VectorX<S>&) const`, so a model
/// writes its mass matrix once, over a scalar type (as Pinocchio does).
template <typename Derived>
class RobotModelBase : public RobotModel {
 public:
  Matrix mass_matrix(const Vector& q) const final { return derived().mass_matrix_impl(q); }
  AutoDiffMatrix mass_matrix_autodiff(const AutoDiffVector& q) const final {
    return derived().mass_matrix_impl(q);
  }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

}  // namespace pera::model
