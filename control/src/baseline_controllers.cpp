#include "pera/control/baseline_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "pera/model/robot_dynamics.hpp"

namespace pera::control {

BaselineCore::BaselineCore(std::shared_ptr<const model::RobotModel> model,
                           std::shared_ptr<const planning::Trajectory> trajectory,
                           const PdGains& gains, const Vector& torque_limit)
    : model_(std::move(model)),
      trajectory_(std::move(trajectory)),
      gains_(gains),
      limit_(torque_limit),
      n_(model_ ? model_->dof() : 0) {
  if (!model_ || !trajectory_) throw std::invalid_argument("baseline: no model or trajectory");
  if (trajectory_->dof() != n_) throw std::invalid_argument("baseline: trajectory size");
  if (gains_.k_p.size() != n_ || gains_.k_d.size() != n_ || limit_.size() != n_) {
    throw std::invalid_argument("baseline: K_p, K_d and the limits need one entry per joint");
  }
  if (!(gains_.k_p.array() > 0.0).all() || !(gains_.k_d.array() >= 0.0).all() ||
      !gains_.k_p.allFinite() || !gains_.k_d.allFinite() || !(limit_.array() > 0.0).all()) {
    throw std::invalid_argument("baseline: K_p and the limits positive, K_d not negative");
  }
  reset_core();
}

void BaselineCore::reset_core() {
  out_.command = Vector::Zero(n_);
  out_.torque = Vector::Zero(n_);
  out_.error = Vector::Zero(n_);
  out_.clamped_joints = 0;
  out_.status = ControlStatus::kOk;
  fault_ = ControlStatus::kOk;
}

bool BaselineCore::accept(double t, const Vector& q, const Vector* q_dot) noexcept {
  if (fault_ == ControlStatus::kOk) {
    if (q.size() != n_ || (q_dot && q_dot->size() != n_)) {
      fault_ = ControlStatus::kFaultWrongSize;
    } else if (!std::isfinite(t)) {
      fault_ = ControlStatus::kFaultNonFiniteTime;
    } else if (!q.allFinite() || (q_dot && !q_dot->allFinite())) {
      fault_ = ControlStatus::kFaultNonFiniteInput;
    }
  }
  if (fault_ != ControlStatus::kOk) {
    out_.command.setZero();
    out_.torque.setZero();
    out_.clamped_joints = 0;
    out_.status = fault_;
    return false;
  }
  desired_ = trajectory_->sample(t);
  out_.error = q - desired_.q;
  return true;
}

const ControlOutput& BaselineCore::finish() noexcept {
  if (!out_.command.allFinite()) {
    fault_ = ControlStatus::kFaultNonFiniteCommand;
    out_.command.setZero();
    out_.torque.setZero();
    out_.clamped_joints = 0;
    out_.status = fault_;
    return out_;
  }
  out_.clamped_joints = 0;
  for (int i = 0; i < n_; ++i) {
    out_.torque(i) = std::clamp(out_.command(i), -limit_(i), limit_(i));
    if (out_.torque(i) != out_.command(i)) out_.clamped_joints |= 1u << i;
  }
  out_.status = out_.clamped_joints ? ControlStatus::kClamped : ControlStatus::kOk;
  return out_;
}

const ControlOutput& PdGravityController::update(double t, const Vector& q,
                                                 const Vector& q_dot) noexcept {
  if (!accept(t, q, &q_dot)) return out_;
  out_.command = model_->potential_gradient(q) - gains_.k_p.cwiseProduct(out_.error) +
                 gains_.k_d.cwiseProduct(desired_.q_dot - q_dot);
  return finish();
}

const ControlOutput& ComputedTorqueController::update(double t, const Vector& q,
                                                      const Vector& q_dot) noexcept {
  if (!accept(t, q, &q_dot)) return out_;
  const Vector a = desired_.q_ddot + gains_.k_d.cwiseProduct(desired_.q_dot - q_dot) -
                   gains_.k_p.cwiseProduct(out_.error);
  out_.command = model::inverse_dynamics(*model_, q, q_dot, a);
  return finish();
}

FilteredPdGravityController::FilteredPdGravityController(
    std::shared_ptr<const model::RobotModel> model,
    std::shared_ptr<const planning::Trajectory> trajectory, const PdGains& gains,
    const Vector& torque_limit)
    : BaselineCore(std::move(model), std::move(trajectory), gains, torque_limit) {
  if (!(gains_.velocity_cutoff > 0.0) || !std::isfinite(gains_.velocity_cutoff)) {
    throw std::invalid_argument("pd_gravity_filtered: the velocity cut-off must be positive");
  }
  reset();
}

void FilteredPdGravityController::reset() {
  reset_core();
  v_hat_ = Vector::Zero(n_);
  q_previous_ = Vector::Zero(n_);
  first_ = true;
}

// The estimate: v_hat += (1 - exp(-w dt)) ((q - q_prev) / dt - v_hat), the exact discretisation
// of a first-order low-pass of cut-off w driven by the backward difference held over the tick.
// The first tick has no difference: the estimate starts at zero (the arm starts at rest).
const ControlOutput& FilteredPdGravityController::update(double t,
                                                         const Vector& q_measured) noexcept {
  if (!accept(t, q_measured, nullptr)) return out_;
  if (!first_) {
    const double dt = t - t_previous_;
    if (dt > 0.0) {
      const double blend = -std::expm1(-gains_.velocity_cutoff * dt);
      v_hat_ += blend * ((q_measured - q_previous_) / dt - v_hat_);
    }
  }
  first_ = false;
  q_previous_ = q_measured;
  t_previous_ = t;
  out_.command = model_->potential_gradient(q_measured) - gains_.k_p.cwiseProduct(out_.error) +
                 gains_.k_d.cwiseProduct(desired_.q_dot - v_hat_);
  return finish();
}

}  // namespace pera::control
