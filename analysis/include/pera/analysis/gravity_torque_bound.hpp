// A rigorous bound of the gravity torque |dV/dq_i(q)| of one joint over a region of joint space,
// by branch and bound (docs/torque_certificate.md). On a box with centre c and half-widths r,
// Taylor's theorem with the remainder in Lagrange form gives, for every q of the box, with
// f = dV/dq_i, h its gradient (row i of the Hessian of V: exact, AutoDiff of the model's dV/dq)
// and K the model's global bounds of V's partial derivatives (RobotModel::
// potential_derivative_bound):
//
//   first order:  |f(q)| <= |f(c)| + sum_j |h_j| r_j + 1/2 sum_jk K_ijk r_j r_k;
//   second order: f(c + d) = f(c) + h.d + 1/2 d^T T d + R, |R| <= 1/6 sum_jkl K_ijkl r_j r_k r_l,
//                 T the third derivatives of V at c (forward differences of the exact Hessian,
//                 with their error bounded from K_ijkk and round-off); the quadratic's largest
//                 value over the box is bounded either term by term or, tight near a maximum,
//                 by its concave part's unconstrained maximum.
//
// The smaller bound is kept. The search splits the box whose bound is largest along the joint
// that contributes most to its excess over |f(c)|, and keeps the largest |f| it has evaluated at
// a point of the region; it stops when the largest bound of a box left is within the tolerance
// of that value. The bounds carry a rounding allowance of 1e-12 relative, far above the
// round-off of these few-dozen-flop evaluations (they are not done in interval arithmetic).
//
// Not real-time code: it allocates (a heap of boxes) and may take seconds. It can be stopped: a
// stop flag is read before each split (two boxes, each a few AutoDiff evaluations of dV/dq and
// a small eigenproblem), so the search ends within a split of the flag being set and says it
// was stopped (the certificate stops within milliseconds on a 7-joint chain:
// docs/torque_certificate.md); it throws only for its arguments, never on the stop.
#pragma once

#include <atomic>

#include "pera/analysis/joint_region.hpp"
#include "pera/model/robot_model.hpp"

namespace pera::analysis {

struct GravityTorqueBoundOptions {
  double tolerance = 1e-6;  ///< stop when upper - best <= this [N m]
  /// Evaluations allowed before giving up on the tolerance (the heap of boxes can then hold a
  /// few hundred MB; the configs need 250 000 at most).
  long max_boxes = 5'000'000;
  /// Read (relaxed) before each split: once true, the search ends with `stopped`. The caller owns
  /// the flag (a signal handler sets it); null: never stopped.
  const std::atomic<bool>* stop = nullptr;
  /// Incremented (relaxed) at every box evaluated, for a progress display on another thread;
  /// null: not counted. Only read for display: nothing computed depends on it.
  std::atomic<long>* progress = nullptr;
};

struct GravityTorqueBound {
  double upper = 0.0;  ///< >= sup over the region of |dV/dq_i| [N m] (rigorous)
  double best = 0.0;   ///< |dV/dq_i(best_q)|, best_q a point of the region: <= the sup [N m]
  Vector best_q;       ///< [rad]
  long boxes = 0;      ///< boxes evaluated
  /// upper - best <= tolerance. Else max_boxes ran out (or a box narrowed to round-off): upper
  /// is then the largest bound of the boxes left unsplit, rigorous but not tight.
  bool converged = false;
  /// The stop flag ended the search: upper is then no bound (nothing here is a result).
  bool stopped = false;
};

/// sup over `region` of |dV/dq_joint| (joint 0-based), bounded from above and below.
/// Throws std::invalid_argument for a joint out of range, a region of another size than the
/// model, or a model without a finite third-derivative bound.
GravityTorqueBound gravity_torque_bound(const model::RobotModel& model, int joint,
                                        const JointRegion& region,
                                        const GravityTorqueBoundOptions& options = {});

enum class BoundDecision {
  kBelow,          ///< proved: |dV/dq_joint| <= threshold everywhere in the region
  kAbove,          ///< a point of the region has |dV/dq_joint| > threshold
  kUndecided,      ///< the sup equals the threshold to round-off (a box too narrow to split)
  kBudgetReached,  ///< max_boxes ran out first: nothing was decided
  kStopped,        ///< the stop flag ended the search first: nothing was decided
};

/// Whether sup over `region` of |dV/dq_joint| <= threshold: the same search, which stops as soon
/// as every box is below the threshold or a point is above it (much faster than the sup when
/// the two are apart). options.max_boxes, stop and progress as for gravity_torque_bound (the
/// tolerance is not used); `boxes`, when given, receives the boxes evaluated. Throws as
/// gravity_torque_bound.
BoundDecision decide_gravity_torque_bound(const model::RobotModel& model, int joint,
                                          const JointRegion& region, double threshold,
                                          const GravityTorqueBoundOptions& options,
                                          long* boxes = nullptr);

/// The same with a box budget and a stop flag only.
BoundDecision decide_gravity_torque_bound(const model::RobotModel& model, int joint,
                                          const JointRegion& region, double threshold,
                                          long max_boxes = 5'000'000,
                                          const std::atomic<bool>* stop = nullptr);

}  // namespace pera::analysis
