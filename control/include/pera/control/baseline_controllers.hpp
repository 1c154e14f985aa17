// The baselines the paper's law is compared with, each under the same torque limits (clamped,
// every clamp reported), each with the same trajectory and model as the law:
//   PdGravityController          u = dV/dq(q) + K_p (q_d - q) + K_d (q_d_dot - q_dot), with the
//                                true velocity (a tachometer)
//   FilteredPdGravityController  the same with q_dot estimated from q alone: the backward
//                                difference through a first-order low-pass (what a user without
//                                a tachometer would run); a q-only Controller
//   ComputedTorqueController     u = M(q) (q_d_ddot + K_d (q_d_dot - q_dot) + K_p (q_d - q))
//                                + C(q, q_dot) q_dot + dV/dq(q), with the true velocity
// Gains for the same closed-loop bandwidth as the paper's law: docs/baselines.md.
#pragma once

#include <memory>

#include "pera/control/controller.hpp"
#include "pera/control/state_feedback_controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::control {

struct PdGains {
  Vector k_p;  ///< PD: [N m/rad]; computed torque: [1/s^2] (omega^2)
  Vector k_d;  ///< PD: [N m s/rad]; computed torque: [1/s] (2 zeta omega)
  /// FilteredPdGravityController: the low-pass's cut-off [rad/s] (> 0).
  double velocity_cutoff = 0.0;
};

/// What the three share: the model, the trajectory, the gains, the limits, the clamping and the
/// latched input fault.
class BaselineCore {
 public:
  BaselineCore(std::shared_ptr<const model::RobotModel> model,
               std::shared_ptr<const planning::Trajectory> trajectory, const PdGains& gains,
               const Vector& torque_limit);
  int dof() const { return n_; }

 protected:
  /// False (and the output a latched fault with zero torque) for bad input.
  bool accept(double t, const Vector& q, const Vector* q_dot) noexcept;
  /// Clamps command into torque and sets the status.
  const ControlOutput& finish() noexcept;
  void reset_core();

  std::shared_ptr<const model::RobotModel> model_;
  std::shared_ptr<const planning::Trajectory> trajectory_;
  PdGains gains_;
  Vector limit_;
  int n_;
  ControlOutput out_;
  planning::TrajectorySample desired_;
  ControlStatus fault_ = ControlStatus::kOk;
};

class PdGravityController final : public StateFeedbackController, private BaselineCore {
 public:
  using BaselineCore::BaselineCore;
  int dof() const override { return n_; }
  void reset() override { reset_core(); }
  const ControlOutput& update(double t, const Vector& q, const Vector& q_dot) noexcept override;
};

class ComputedTorqueController final : public StateFeedbackController, private BaselineCore {
 public:
  using BaselineCore::BaselineCore;
  int dof() const override { return n_; }
  void reset() override { reset_core(); }
  const ControlOutput& update(double t, const Vector& q, const Vector& q_dot) noexcept override;
};

class FilteredPdGravityController final : public Controller, private BaselineCore {
 public:
  FilteredPdGravityController(std::shared_ptr<const model::RobotModel> model,
                              std::shared_ptr<const planning::Trajectory> trajectory,
                              const PdGains& gains, const Vector& torque_limit);
  int dof() const override { return n_; }
  void reset() override;
  const ControlOutput& update(double t, const Vector& q_measured) noexcept override;
  /// The velocity estimate [rad/s].
  Vector internal_state() const override { return v_hat_; }
  std::optional<double> lyapunov(const Vector&, const Vector&) const override {
    return std::nullopt;
  }

 private:
  Vector v_hat_, q_previous_;
  double t_previous_ = 0.0;
  bool first_ = true;
};

}  // namespace pera::control
