// The equations of motion a ModelPlant integrates:
//   M(q) q_ddot + n(q, q_dot) = u,   n = C(q, q_dot) q_dot + dV/dq(q).
// app/ adapts a controller robot model to this interface (plant/ does not see controller/).
#pragma once

#include "pera/plant/types.hpp"

namespace pera::plant {

class EquationsOfMotion {
 public:
  virtual ~EquationsOfMotion() = default;
  virtual int dof() const = 0;
  /// M(q), symmetric positive definite.
  virtual Matrix mass_matrix(const Vector& q) const = 0;
  /// C(q, v) v + dV/dq(q) [N m].
  virtual Vector nonlinear_effects(const Vector& q, const Vector& v) const = 0;
  /// Both of the above at once; models that can share work between them override this.
  virtual void evaluate(const Vector& q, const Vector& v, Matrix& m, Vector& n) const {
    m = mass_matrix(q);
    n = nonlinear_effects(q, v);
  }
  /// Kinetic plus potential energy [J], for conservation checks.
  virtual double energy(const Vector& q, const Vector& v) const = 0;
};

}  // namespace pera::plant
