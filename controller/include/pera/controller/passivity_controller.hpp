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
// Sampling (DESIGN.md, "Sampling alignment"): at a tick the law knows q(t_k) only, so over the
// following period x_c is integrated with the error e_k = q(t_k) - q_d(t_k) held. Letting q_d
// move inside the period instead biases z by about q_d_dot h / 2, which the loop amplifies by
// alpha beta / K_c (0.025 rad instead of 1.8e-4 rad on the PERA's joint 3 at 1 kHz).
#pragma once

#include <memory>

#include "pera/controller/controller.hpp"
#include "pera/controller/trajectory.hpp"
#include "pera/model/robot_model.hpp"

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

class PassivityController final : public Controller {
 public:
  /// torque_limit: per-joint |u_i| bound [N m] (> 0; +inf for none); x_c0: initial x_c.
  /// Throws std::invalid_argument for missing or mis-sized gains, non-positive gains or limits,
  /// or a trajectory of another size than the model.
  PassivityController(std::shared_ptr<const model::RobotModel> model,
                      std::shared_ptr<const Trajectory> trajectory, const PassivityGains& gains,
                      const Vector& torque_limit, const Vector& x_c0);

  int dof() const override { return n_; }
  void reset() override;
  const ControlOutput& update(double t, const Vector& q_measured) override;
  Vector internal_state() const override { return x_c_; }
  std::optional<double> lyapunov(const Vector& q, const Vector& q_dot) const override;

  const PassivityGains& gains() const { return gains_; }
  const Vector& torque_limit() const { return torque_limit_; }

 private:
  double phi(int i, double z) const;
  void integrate_controller_state(double dt);

  std::shared_ptr<const model::RobotModel> model_;
  std::shared_ptr<const Trajectory> trajectory_;
  PassivityGains gains_;
  Vector torque_limit_;
  Vector x_c0_;
  int n_;
  Vector rate_bound_;  ///< per joint, an upper bound of |d x_c_dot / d x_c| [1/s]

  // State.
  Vector x_c_;
  bool has_previous_tick_ = false;
  double previous_t_ = 0.0;
  TrajectorySample desired_;  ///< q_d at the last tick
  Vector last_phi_;           ///< phi(z) at the last tick
  ControlOutput out_;
};

}  // namespace pera::control
