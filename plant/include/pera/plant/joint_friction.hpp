// Joint friction as the plant's actuators and gears produce it: viscous plus Coulomb, the
// Coulomb part regularised so that it is smooth through zero velocity,
//   tau_f = -(b .* q_dot + F_c .* tanh(q_dot / v_s)).
// A torque added by the plant, never a solver constraint (btMultiBody ignores a URDF's joint
// friction and damping; docs/bullet.md).
#pragma once

#include "pera/model/types.hpp"

namespace pera::plant {

struct JointFriction {
  Vector viscous;  ///< b per joint [N m s/rad]; empty: none
  Vector coulomb;  ///< F_c per joint [N m]; empty: none
  /// v_s [rad/s]: below it the Coulomb torque fades linearly to zero. Small against the motion
  /// (the circle moves joints at ~0.1-0.3 rad/s) but wide enough to keep the ODE non-stiff at
  /// the physics step: the slope F_c / v_s over the joint inertia must stay below ~1/h.
  double coulomb_velocity = 0.01;

  bool active() const { return viscous.size() > 0 || coulomb.size() > 0; }

  /// Throws std::invalid_argument for sizes other than 0 or dof, negative or non-finite
  /// coefficients, or v_s <= 0.
  void validate(int dof) const;

  /// The friction torque at joint velocities v [N m]: it opposes v.
  Vector torque(const Vector& v) const;
};

}  // namespace pera::plant
