// Working saturated-law gains for a new arm, without trial and error: from the controller's
// model along the desired trajectory (M_ii, gravity, feedforward), the motor limits, the control
// period and a closed-loop bandwidth omega_b. Per joint (docs/starting_gains.md):
//
//   alpha_i = (limit_i - max_t |dV/dq_i(q_d)| - max_t |u_ff,i|) / 2
//             half the torque the trajectory leaves: the other half is for the gravity change
//             when q strays from q_d (the torque certificate's tube);
//   k_i     = 3 M_ii,max omega_i^2,  K_c,i = k_i / 8,  R_c,i = 8 omega_i / (3 k_i),
//   beta_i  = k_i / alpha_i,
//
// which puts the three poles of the linearised joint loop (joint_loop_stability.hpp) at
// -omega_i, a triple real pole (critically damped), where M_ii is largest. Where M_ii is smaller
// the loop is faster; omega_i starts at omega_b and is halved until the sampled loop is stable
// at the smallest and the largest M_ii along the trajectory.
#pragma once

#include <string>

#include "pera/control/passivity_controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::analysis {

struct StartingGainsRequest {
  Vector torque_limits;    ///< per joint [N m], > 0
  double period = 1e-3;    ///< control period h [s]
  double duration = 0.0;   ///< the trajectory is sampled over [0, duration] [s]
  double bandwidth = 0.0;  ///< omega_b [rad/s]; <= 0: the default 0.05 / h
  int samples = 2001;      ///< points of the trajectory looked at (>= 2), ends included
};

/// What the trajectory asks of each joint, from the controller's model at `samples` evenly
/// spaced times of [0, duration] (ends included): M_ii's range, the largest |dV/dq_i(q_d)| and
/// |u_ff,i|. Throws std::invalid_argument for samples < 2 or a negative duration, and what
/// feedforward_torque throws.
struct TrajectoryLoads {
  Vector inertia_min, inertia_max;      ///< M_ii [kg m^2]
  Vector gravity_max, feedforward_max;  ///< [N m]
};
TrajectoryLoads trajectory_loads(const model::RobotModel& model,
                                 const planning::Trajectory& trajectory, double duration,
                                 int samples = 2001);

struct StartingGains {
  control::PassivityGains gains;  ///< saturated: alpha, beta, K_c, R_c
  Vector bandwidth;               ///< omega_i per joint after any halving [rad/s]
  TrajectoryLoads loads;          ///< what the design was computed from
  Vector spectral_radius;         ///< of the sampled loop, the larger of its two ends of M_ii
};

/// beta for a given alpha that keeps the design's stiffness alpha beta (what `gains: auto`
/// does when the file gives alpha and not beta).
Vector beta_keeping_stiffness(const StartingGains& design, const Vector& alpha);

/// Default omega_b for a control period: 0.05 / h (50 rad/s at 1 kHz). The sampled loop of the
/// design then contracts by 0.975 a tick where M_ii is largest.
double default_bandwidth(double period);

/// Throws std::invalid_argument naming the joint (1-based, as the user counts) when the
/// trajectory leaves it no torque (its gravity and feedforward reach the limit), or for bad
/// requests (sizes, non-positive period or limits).
StartingGains starting_gains(const model::RobotModel& model, const planning::Trajectory& trajectory,
                             const StartingGainsRequest& request);

}  // namespace pera::analysis
