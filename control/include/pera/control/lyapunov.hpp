// The Lyapunov functions of the paper's closed loops, as diagnostics. They need the true joint
// velocity, which the control laws never see, so they live outside the control path.
//
//   H_sat = sum_i alpha_i / beta_i ln cosh(beta_i z_i) + 1/2 Pt^T Pt + 1/2 x_c^T K_c x_c,
//   H_d   = 1/2 z^T K_I z                           + 1/2 Pt^T Pt + 1/2 x_c^T K_c x_c,
//   Pt = Psi^-1(q) (q_dot - q_d_dot).
//
// Observed, not guaranteed (docs/control_law.md, "Lyapunov functions"): with the plant equal to the
// model and no clamping, H_sat does not increase in continuous time; sampled, it may rise slightly
// per tick.
#pragma once

#include "pera/model/robot_model.hpp"

namespace pera::control {

/// ln cosh(x), without overflow for large |x|.
double log_cosh(double x);

/// 1/2 Pt^T Pt with Pt = Psi^-1(q) velocity_error, computed as 1/2 velocity_error^T M(q)
/// velocity_error (the same number: Psi^-T Psi^-1 = M), without factoring M.
double momentum_error_energy(const model::RobotModel& model, const Vector& q,
                             const Vector& velocity_error);

/// H_sat (Proposition 3); alpha, beta, k_c are the diagonals.
double saturated_lyapunov(const model::RobotModel& model, const Vector& alpha, const Vector& beta,
                          const Vector& k_c, const Vector& z, const Vector& x_c, const Vector& q,
                          const Vector& velocity_error);

/// H_d (Proposition 1); k_i, k_c are the diagonals.
double linear_lyapunov(const model::RobotModel& model, const Vector& k_i, const Vector& k_c,
                       const Vector& z, const Vector& x_c, const Vector& q,
                       const Vector& velocity_error);

}  // namespace pera::control
