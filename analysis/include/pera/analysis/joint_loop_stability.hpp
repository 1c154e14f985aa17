// Is a joint's loop too fast for the control period? The saturated law, linearised about zero
// error (alpha tanh(beta z) ~ k z with k = alpha beta) and decoupled (joint i sees M_ii), is
//
//   M e_dd = -b e_d - k (e + x_c),      x_c_dot = -R_c ((k + K_c) x_c + k e),
//
// sampled as the controller runs it: at tick k it reads e_k (d ticks old with sensor delay),
// advances x_c over the period with the previous tick's error held (exactly for this linear ODE,
// a = exp(-R_c (k + K_c) h), or as the controller does, by its RK4 substeps), commands u_k = -k
// (e_k + x_c,k) and holds it over the period (zero-order hold on the plant: exact for the damped
// double integrator). The loop is stable when every eigenvalue of the one-tick map is inside the
// unit circle. In continuous time this loop is stable for every positive gain (its cubic s^3 + R_c
// (k+K_c) s^2 + (k/M) s + (k/M) R_c K_c passes Hurwitz whenever R_c k > 0); sampling is what can
// break it: docs/starting_gains.md has the derivation and the figures.
//
// What it leaves out: the coupling between joints, the tanh beyond its linear zone (which caps an
// unstable loop's growth into a bounded oscillation), Coulomb friction, quantisation.
#pragma once

namespace pera::analysis {

struct JointLoop {
  double stiffness = 0.0;  ///< k = alpha beta (saturated law) or K_I [N m/rad], > 0
  double inertia = 0.0;    ///< M_ii [kg m^2], > 0
  double k_c = 0.0;        ///< [N m/rad], > 0
  double r_c = 0.0;        ///< [rad^2/(N m s)], > 0
  double viscous = 0.0;    ///< the plant's b [N m s/rad], >= 0 (the controller does not rely on it)
  double period = 0.0;     ///< control period h [s], > 0
  int delay_ticks = 0;     ///< the measured angle is this many ticks old, 0..kMaxDelayTicks
  /// How x_c is advanced over a period: 0, exactly (the matrix exponential); s > 0, by s RK4
  /// substeps, as control::PassivityController::x_c_substeps says the controller does.
  int x_c_substeps = 0;
};

inline constexpr int kMaxAnalysedDelayTicks = 50;

struct JointLoopStability {
  double spectral_radius = 0.0;  ///< of the one-tick map: < 1 stable
  double omega_h = 0.0;          ///< sqrt(k / M_ii) h, the loop's natural frequency per tick
  bool stable() const { return spectral_radius < 1.0; }
};

/// Throws std::invalid_argument for values outside the ranges above.
JointLoopStability sampled_loop_stability(const JointLoop& loop);

}  // namespace pera::analysis
