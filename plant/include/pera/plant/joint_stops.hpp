// Joint position limits as the plant enforces them: a stiff, damped end stop per joint, a torque
// the plant adds before every physics step (like the friction torque), never a solver
// constraint. Beyond a limit, with penetration p = q - limit,
//   tau = -k p - d q_dot, clamped so that it only ever pushes the joint out of the stop;
// zero inside the limits, so a motion that never reaches a limit is exactly the unlimited one.
//
// Why not Bullet's btMultiBodyJointLimitConstraint (measured, docs/joint_limits.md): without
// colliders (the plant's default) Bullet does not solve it at all; with them, under RK4 it acts
// only after the step's position update, as a velocity impulse, and the model plant cannot use
// it. The stops work the same in both plants, with or without colliders, with a known
// stiffness and damping.
//
// Stiffness and damping (for_inertia): the plant holds the torque over a step of h (Bullet
// cannot re-evaluate it inside its RK4 stages), so the stop is a sampled-data loop around a
// double integrator, x'' = (-k x_k - d v_k) / I between samples, integrated exactly. Its step
// matrix has trace 2 - w^2/2 - 2 zeta w and determinant 1 - 2 zeta w + w^2/2 (w = omega h,
// omega^2 = k / I, 2 zeta omega = d / I). Jury's test: stable iff zeta w < 1 and zeta > w / 4.
// With zeta = 1 and w = 0.5 the discrete poles are 0.70 and 0.18 (real: no ringing) and
//  - the stop is stable for every true inertia I >= I_eff / 2 (the true w and zeta scale with
//    sqrt(I_eff / I): zeta w < 1 needs I_eff / I < 2; zeta > w / 4 holds for any I),
//  - a larger true inertia only makes the stop softer (k fixed) and less damped
//    (zeta_true = sqrt(I_eff / I)), never unstable.
// So I_eff must be a lower bound of the inertia the joint's torque sees (within a factor 2),
// and w = 0.5 leaves that factor 2 while keeping the stop as stiff as the step allows:
// penetration under a torque F is F / k = F h^2 / (w^2 I_eff).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pera/model/types.hpp"
#include "pera/plant/plant.hpp"

namespace pera::urdf {
class RobotDescription;
}

namespace pera::plant {

struct JointStops {
  /// omega h of for_inertia (see the header comment).
  static constexpr double kOmegaStep = 0.5;
  /// zeta of for_inertia: critical damping at the design inertia.
  static constexpr double kDampingRatio = 1.0;

  Vector lower, upper;  ///< limits per joint [rad]; -inf / +inf: no stop on that side
  Vector stiffness;     ///< k per joint [N m/rad]
  Vector damping;       ///< d per joint [N m s/rad], acting only while beyond a limit

  /// k = I omega^2 and d = 2 zeta I omega with omega = kOmegaStep / step, zeta = kDampingRatio,
  /// per joint from a lower bound of its effective inertia [kg m^2]. Throws
  /// std::invalid_argument for sizes that disagree, lower > upper, a non-positive inertia or
  /// step.
  static JointStops for_inertia(const Vector& lower, const Vector& upper,
                                const Vector& inertia_lower_bound, double step);

  /// The stops of a URDF robot for a plant stepping at `step` [s]: its joints' <limit lower
  /// upper> (continuous joints: none), with for_inertia on effective_inertia_bound().
  static JointStops from_description(const urdf::RobotDescription& description, double step);

  /// Per joint, a lower bound of M_ii(q) valid for every configuration: the joint's own body
  /// about the joint axis (exact: that body is rigid on the axis) plus, for every body beyond
  /// it, its smallest principal moment about its COM (its inertia about any line is at least
  /// that; the parallel-axis term m d^2 >= 0 is dropped). [kg m^2] The stability argument needs
  /// it below twice 1 / (M^-1)_ii (the other joints free) where the joint meets its limits;
  /// that is not implied (docs/joint_limits.md): true for the PERA, checked by the tests.
  static Vector effective_inertia_bound(const urdf::RobotDescription& description);

  int dof() const { return static_cast<int>(lower.size()); }

  /// Throws std::invalid_argument unless every vector has `dof` entries, lower <= upper (not
  /// NaN), and stiffness and damping are finite and >= 0.
  void validate(int dof) const;

  /// Signed penetration per joint [rad]: q - upper beyond the upper limit (> 0), q - lower
  /// beyond the lower one (< 0), exactly 0 inside.
  Vector penetration(const Vector& q) const;
  /// The stop torque at (q, v) [N m]: exactly 0 inside the limits.
  Vector torque(const Vector& q, const Vector& v) const;
};

/// What a plant with stops counts for Plant::limit_contacts(): call begin_step() at the start of
/// step(u, dt), record() with the penetration at every physics step, end_step() at its end.
class LimitContactRecorder {
 public:
  void reset(int dof) {
    contacts_.steps.assign(static_cast<std::size_t>(dof), 0);
    contacts_.max_penetration = Vector::Zero(dof);
  }
  void begin_step() { touched_.fill(false); }
  void record(const Vector& penetration) {
    for (Eigen::Index i = 0; i < penetration.size(); ++i) {
      const double p = std::abs(penetration(i));
      if (p > 0.0) touched_[static_cast<std::size_t>(i)] = true;
      contacts_.max_penetration(i) = std::max(contacts_.max_penetration(i), p);
    }
  }
  void end_step() {
    for (std::size_t i = 0; i < contacts_.steps.size(); ++i) contacts_.steps[i] += touched_[i];
  }
  const LimitContacts& contacts() const { return contacts_; }

 private:
  LimitContacts contacts_;
  std::array<bool, kMaxDof> touched_{};
};

}  // namespace pera::plant
