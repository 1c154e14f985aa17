// The torque-limit certificate of the saturated law (docs/torque_certificate.md). The law
// commands u = dV/dq(q_meas) - alpha .* tanh(beta .* z) + u_ff(t) with |tanh| < 1, so at every
// tick, for every joint,
//
//   |u_i| <= sup over Q of |dV/dq_i| + alpha_i + max over the ticks of |u_ff,i(t_k)|,
//
// Q the set of measured configurations the law may be evaluated at. dV/dq is the controller's
// model's and u_ff its feedforward on the desired trajectory, at the ticks t_k = k h of the run
// (approach included): those are the only times the sampled law evaluates it, so the maximum over
// them is exact, with no assumption on the trajectory between ticks. Two regions Q:
//   - global: all of joint space for revolute joints (the torus, [-pi, pi] per joint), or a
//     URDF robot's joint-limit box: a certificate that needs nothing of the run;
//   - the tube of radius delta around the trajectory at the ticks (trajectory_tube.hpp): a
//     certificate that holds as long as max over the ticks of max_j |q_meas,j - q_d,j| <= delta.
// Per joint, the largest delta that certifies it (bisection: the tube grows with delta, so its
// bound does), pi when the global bound holds; the certificate's radius is the smallest over
// the joints. Whether a bound holds is decided by decide_gravity_torque_bound (fast when the sup
// is not within round-off of the threshold); the sups themselves, to the tolerance, are the slow
// part (seconds for a rigid chain: docs/torque_certificate.md), computed only when asked for.
//
// Not real-time code: it allocates; it is computed before a run or after its loop. It can be
// stopped (settings.stop, read at every tick of the feedforward and before every split of the
// searches): it then returns soon after, marked interrupted, with no figures, and throws
// nothing on that path.
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "pera/analysis/gravity_torque_bound.hpp"
#include "pera/analysis/joint_region.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::analysis {

/// budget.certificate_boxes's default: every 3-joint config's certificate, with its bounds,
/// within it unchanged (docs/torque_certificate.md has the counts).
inline constexpr long kDefaultCertificateBoxes = 3'000'000;
/// The least budget: at least one box for each of the searches (19 per joint at most).
inline constexpr long kMinCertificateBoxes = 1000;

struct TorqueCertificateSettings {
  Vector alpha;                     ///< the saturated law's alpha [N m] (> 0)
  Vector torque_limit;              ///< [N m] (> 0)
  double control_period = 0.0;      ///< [s]: the ticks are at k control_period
  long periods = 0;                 ///< k = 0..periods
  double tolerance = 1e-6;          ///< of the gravity torque bounds [N m]
  double radius_resolution = 1e-4;  ///< of the tube radii [rad]
  /// The boxes all the branch and bounds together may evaluate (budget.certificate_boxes),
  /// shared out over the searches as they run (box_budget.hpp): a count, never a time, so the
  /// certificate is the same on any machine. At least kMinCertificateBoxes. A search its share
  /// cuts short gives a rigorous but looser result (`exact` false).
  long box_budget = kDefaultCertificateBoxes;
  long max_boxes = 5'000'000;  ///< per branch and bound, at most (its heap is held in memory)
  /// Also bound each sup to the tolerance (global_gravity, tube_gravity); without them the
  /// certificate holds the radii and the decisions only.
  bool bounds = true;
  /// Read (relaxed) at every tick of the feedforward and before every split of the branch and
  /// bounds: once true, the certificate ends with `interrupted`. The caller owns the flag (a
  /// signal handler sets it); null: never stopped.
  const std::atomic<bool>* stop = nullptr;
  /// Incremented (relaxed) at every box evaluated, for a progress display on another thread
  /// (against box_budget, the most there can be); null: not counted.
  std::atomic<long>* progress = nullptr;
};

struct JointTorqueCertificate {
  double limit = 0.0;             ///< [N m]
  double alpha = 0.0;             ///< [N m]
  double feedforward = 0.0;       ///< max over the ticks of |u_ff,i(t_k)| [N m]
  double feedforward_time = 0.0;  ///< the tick of that maximum [s]
  /// sup over the global region of |dV/dq_i| (with settings.bounds). When the decision proved
  /// the sup below limit - alpha - feedforward, upper is at most that (a bound too).
  std::optional<GravityTorqueBound> global_gravity;
  std::optional<double> global_bound;  ///< global_gravity.upper + alpha + feedforward [N m]
  /// Proved: sup over the global region of |dV/dq_i| + alpha + feedforward <= limit.
  bool global_certified = false;
  /// The largest tube radius (to the resolution, from below) whose bound is within the limit
  /// [rad]; pi when the global bound holds; 0 when not even the trajectory itself (radius 0)
  /// certifies (tube_certified false).
  double tube_radius = 0.0;
  bool tube_certified = false;
  /// With settings.bounds, at the certificate's radius (the smallest over the joints): sup over
  /// the tube of |dV/dq_i| and the bound it gives. The global ones when that radius is pi.
  std::optional<GravityTorqueBound> tube_gravity;
  std::optional<double> tube_bound;  ///< [N m]
  /// Every search of this joint finished within its share of the budget. False: a decision left
  /// open counts as not certified (the radius is still proved, but may be smaller than the
  /// largest) and a sup cut short reports the largest bound of its unsplit boxes (an upper bound
  /// still, looser than the tolerance).
  bool exact = true;
};

struct TorqueCertificate {
  std::vector<JointTorqueCertificate> joints;
  /// The largest radius that certifies every joint: min over the joints [rad]. pi when every
  /// global bound holds.
  double tube_radius = 0.0;
  bool tube_certified = false;        ///< every joint's tube_certified
  Vector global_lower, global_upper;  ///< the global region [rad]
  long ticks = 0;                     ///< the ticks the trajectory was evaluated at
  long box_budget = 0;                ///< settings.box_budget
  long boxes = 0;                     ///< boxes evaluated, all searches: <= box_budget
  bool exact = true;                  ///< every joint's exact: the budget was not reached
  /// settings.stop ended the computation: no certificate. Nothing else here is a figure (joints
  /// is empty, tube_certified false), and no caller may keep it in place of one.
  bool interrupted = false;
};

/// The certificate of `model` (the controller's) and `trajectory` over the run's ticks.
/// Throws std::invalid_argument for mis-sized or non-positive settings or a model without a
/// third-derivative bound, std::domain_error when M(q_d) is not positive definite at a tick.
/// A stop is not an error: it returns a certificate marked interrupted.
TorqueCertificate certify_torque_limits(const model::RobotModel& model,
                                        const planning::Trajectory& trajectory,
                                        const JointBox& global_region,
                                        const TorqueCertificateSettings& settings);

}  // namespace pera::analysis
