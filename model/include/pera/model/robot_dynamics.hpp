// Classical rigid-body quantities of a RobotModel, computed the textbook way from exact
// (AutoDiff) derivatives of M(q): Christoffel symbols of the first kind. This is the
// independent reference for the port-Hamiltonian feedforward, and what the model plant
// integrates.
#pragma once

#include "pera/model/robot_model.hpp"

namespace pera::model {

/// C(q, v) v, with C from the Christoffel symbols
/// c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i).
Vector coriolis_forces(const RobotModel& model, const Vector& q, const Vector& v);

/// M(q) and C(q, v) v from a single AutoDiff evaluation of M (a simulation needs both at every
/// stage of an integrator step).
void mass_matrix_and_coriolis_forces(const RobotModel& model, const Vector& q, const Vector& v,
                                     Matrix& mass_matrix, Vector& coriolis);

/// M(q) a + C(q, v) v + dV/dq(q): the torque that produces acceleration a.
Vector inverse_dynamics(const RobotModel& model, const Vector& q, const Vector& v, const Vector& a);

/// 1/2 v^T M(q) v.
double kinetic_energy(const RobotModel& model, const Vector& q, const Vector& v);

}  // namespace pera::model
