// The seed paper's passivity-based tracking laws, which read joint angles only:
//
//   z = (q - q_d) + x_c,
//   x_c_dot = -R_c ( phi(z) + K_c x_c ),
//   u = dV/dq(q) - phi(z) + u_ff(t),
//
// with phi(z) = alpha .* tanh(beta .* z) (Proposition 3, saturated: |phi_i| < alpha_i, so
// alpha bounds the feedback part of each torque) or phi(z) = K_I z (Proposition 1). K_c, R_c,
// K_I, alpha and beta are diagonal and given as vectors of their diagonals.
//
// Sampling (docs/control_law.md, "Sampling alignment"): at a tick the law knows q(t_k) only, so
// over the following period x_c is integrated with the error e_k = q(t_k) - q_d(t_k) held. Letting
// q_d move inside the period instead biases z by about q_d_dot h / 2, which the loop amplifies by
// alpha beta / K_c (0.025 rad instead of 1.8e-4 rad on the PERA's joint 3 at 1 kHz).
//
// Real-time contract of update(): noexcept, no allocation, bounded time whatever the gains and
// the time since the last tick (the x_c step: advance_joint and stiff_advance in the .cpp; the
// measured costs: docs/controller_realtime.md), and the torque is always finite and within the
// limits. Bad input (wrong size, NaN/inf in q or t, t going back) or a
// non-finite result of the law latches a fault: from then on every tick reports the fault kind
// and applies the safe torque, gravity compensation dV/dq at the latest finite q_measured of the
// right size (zero torque if there has been none since the last reset), clamped to the limits.
// The faulting tick leaves the law's state (x_c, last tick time, error) as the last good tick
// left it. Only reset() clears a fault.
#pragma once

#include <memory>
#include <optional>

#include "pera/control/controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::control {

enum class PotentialShaping {
  kSaturated,  ///< phi(z) = alpha .* tanh(beta .* z), Proposition 3
  kLinear,     ///< phi(z) = K_I z, Proposition 1
};

struct PassivityGains {
  PotentialShaping shaping = PotentialShaping::kSaturated;
  Vector alpha;  ///< [N m], saturated law
  Vector beta;   ///< [1/rad], saturated law
  Vector k_i;    ///< [N m/rad], linear law
  Vector k_c;    ///< [N m/rad]
  Vector r_c;    ///< [rad^2/(N m s)]: x_c_dot = -R_c (...)
};

struct PassivityOptions {
  /// The loop's nominal control period [s] (> 0, finite). Unset (the default): no late-tick
  /// detection. It is not learnt from the first ticks, since the first gap of a loop that is
  /// starting up is the one least likely to be nominal; whoever runs the loop knows its period.
  std::optional<double> nominal_period;
  /// A tick whose time since the last tick exceeds late_tolerance * nominal_period is reported
  /// as ControlStatus::kLate (>= 1, finite). The law itself still integrates x_c over the whole
  /// gap.
  double late_tolerance = 1.5;
};

class PassivityController final : public Controller {
 public:
  /// torque_limit: per-joint |u_i| bound [N m] (> 0; +inf for none); x_c0: initial x_c.
  /// Throws std::invalid_argument for missing or mis-sized gains, non-positive gains or limits,
  /// a trajectory of another size than the model, or invalid options.
  PassivityController(std::shared_ptr<const model::RobotModel> model,
                      std::shared_ptr<const planning::Trajectory> trajectory,
                      const PassivityGains& gains, const Vector& torque_limit, const Vector& x_c0,
                      const PassivityOptions& options = {});

  int dof() const override { return n_; }
  void reset() override;
  /// Never throws, never allocates; see the real-time contract above.
  const ControlOutput& update(double t, const Vector& q_measured) noexcept override;
  Vector internal_state() const override { return x_c_; }
  /// q_d(t) as the last good tick sampled it, when that tick was at t and sampled `trajectory`.
  const planning::TrajectorySample* desired_sample(const planning::Trajectory& trajectory,
                                                   double t) const noexcept override;
  std::optional<double> lyapunov(const Vector& q, const Vector& q_dot) const override;

  const PassivityGains& gains() const { return gains_; }
  const Vector& torque_limit() const { return torque_limit_; }
  const PassivityOptions& options() const { return options_; }
  /// The latched fault, or ControlStatus::kOk when there is none.
  ControlStatus fault() const { return fault_; }
  /// What integrating joint i's x_c over a gap dt costs: the RK4 substeps it takes (1 to
  /// kMaxRk4Substeps), or 0 when the bounded implicit path takes over (see advance_joint).
  int x_c_substeps(int i, double dt) const noexcept;
  /// The most RK4 substeps a period may take before the implicit path takes over.
  static constexpr int kMaxRk4Substeps = 64;

 private:
  double phi(int i, double z) const noexcept;
  double phi_slope(int i, double z) const noexcept;
  /// x_c of joint i after dt with the error e held; phi0 = phi(e + x).
  double advance_joint(int i, double x, double e, double phi0, double dt) const noexcept;
  double rk4_step(int i, double x, double e, double h, double k1_phi) const noexcept;
  double stiff_advance(int i, double x, double e, double dt) const noexcept;
  /// The root in [lo, hi] of the increasing G(y) = c (y - anchor) + phi(e + y) + K_c y.
  double solve_increasing(int i, double e, double c, double anchor, double lo, double hi,
                          double guess) const noexcept;
  const ControlOutput& enter_fault(ControlStatus kind) noexcept;
  const ControlOutput& safe_output() noexcept;

  std::shared_ptr<const model::RobotModel> model_;
  std::shared_ptr<const planning::Trajectory> trajectory_;
  PassivityGains gains_;
  Vector torque_limit_;
  PassivityOptions options_;
  Vector x_c0_;
  int n_;
  Vector rate_bound_;  ///< per joint, an upper bound of |d x_c_dot / d x_c| [1/s]

  // State.
  Vector x_c_;
  bool has_previous_tick_ = false;
  double previous_t_ = 0.0;
  planning::TrajectorySample desired_;  ///< q_d at the last tick
  Vector last_phi_;                     ///< phi(z) at the last tick
  ControlStatus fault_ = ControlStatus::kOk;
  bool has_finite_q_ = false;  ///< a finite q of the right size was seen since the last reset
  Vector last_finite_q_;       ///< the latest one: where the safe torque compensates gravity
  ControlOutput out_;
};

}  // namespace pera::control
