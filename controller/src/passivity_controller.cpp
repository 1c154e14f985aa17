#include "pera/controller/passivity_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "pera/controller/lyapunov.hpp"
#include "pera/controller/port_hamiltonian.hpp"

namespace pera::control {

namespace {

void require_gain(const Vector& v, int n, const char* name, bool allow_infinite = false) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("passivity controller: ") + name + " has " +
                                std::to_string(v.size()) + " entries, expected " +
                                std::to_string(n));
  }
  for (int i = 0; i < n; ++i) {
    const bool finite_ok = allow_infinite || std::isfinite(v(i));
    if (!(v(i) > 0.0) || !finite_ok) {
      throw std::invalid_argument(std::string("passivity controller: ") + name + "[" +
                                  std::to_string(i) + "] must be positive (not " +
                                  std::to_string(v(i)) + ")");
    }
  }
}

// Accuracy of the x_c integration: RK4 steps with h * rate <= this. The local relative error of
// RK4 on a linear mode is about (h rate)^5 / 120, i.e. < 3e-6 here.
constexpr double kMaxStepTimesRate = 0.2;

}  // namespace

PassivityController::PassivityController(std::shared_ptr<const model::RobotModel> model,
                                         std::shared_ptr<const Trajectory> trajectory,
                                         const PassivityGains& gains, const Vector& torque_limit,
                                         const Vector& x_c0)
    : model_(std::move(model)),
      trajectory_(std::move(trajectory)),
      gains_(gains),
      torque_limit_(torque_limit),
      x_c0_(x_c0),
      n_(0) {
  if (!model_) throw std::invalid_argument("passivity controller: no robot model");
  if (!trajectory_) throw std::invalid_argument("passivity controller: no trajectory");
  n_ = model_->dof();
  if (trajectory_->dof() != n_) {
    throw std::invalid_argument("passivity controller: trajectory has " +
                                std::to_string(trajectory_->dof()) + " joints, the model " +
                                std::to_string(n_));
  }
  if (gains_.shaping == PotentialShaping::kSaturated) {
    require_gain(gains_.alpha, n_, "alpha");
    require_gain(gains_.beta, n_, "beta");
  } else {
    require_gain(gains_.k_i, n_, "K_I");
  }
  require_gain(gains_.k_c, n_, "K_c");
  require_gain(gains_.r_c, n_, "R_c");
  require_gain(torque_limit_, n_, "torque limit", /*allow_infinite=*/true);
  if (x_c0_.size() != n_ || !x_c0_.allFinite()) {
    throw std::invalid_argument("passivity controller: x_c0 must have " + std::to_string(n_) +
                                " finite entries");
  }
  // |d phi_i / d z_i| <= alpha_i beta_i (tanh' <= 1) or K_I,i, so the x_c dynamics of joint i
  // never has a rate above R_c,i (that + K_c,i).
  rate_bound_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const double slope = gains_.shaping == PotentialShaping::kSaturated
                             ? gains_.alpha(i) * gains_.beta(i)
                             : gains_.k_i(i);
    rate_bound_(i) = gains_.r_c(i) * (slope + gains_.k_c(i));
  }
  reset();
}

void PassivityController::reset() {
  x_c_ = x_c0_;
  has_previous_tick_ = false;
  previous_t_ = 0.0;
  out_.command = Vector::Zero(n_);
  out_.torque = Vector::Zero(n_);
  out_.error = Vector::Zero(n_);
  out_.clamped_joints = 0;
  last_phi_ = Vector::Zero(n_);
}

double PassivityController::phi(int i, double z) const {
  if (gains_.shaping == PotentialShaping::kSaturated) {
    return gains_.alpha(i) * std::tanh(gains_.beta(i) * z);
  }
  return gains_.k_i(i) * z;
}

void PassivityController::integrate_controller_state(double dt) {
  // The gains are diagonal, so x_c decouples into one scalar ODE per joint with the error of the
  // last tick held: x_dot = -r (phi(e + x) + k x).
  for (int i = 0; i < n_; ++i) {
    const double e = out_.error(i);
    const double r = gains_.r_c(i), k = gains_.k_c(i);
    const int steps =
        std::max(1, static_cast<int>(std::ceil(dt * rate_bound_(i) / kMaxStepTimesRate)));
    const double h = dt / steps;
    auto f = [&](double x) { return -r * (phi(i, e + x) + k * x); };
    double x = x_c_(i);
    for (int s = 0; s < steps; ++s) {
      // The first stage's phi(e + x_c) is the one the command of the last tick used.
      const double k1 = s == 0 ? -r * (last_phi_(i) + k * x) : f(x);
      const double k2 = f(x + 0.5 * h * k1);
      const double k3 = f(x + 0.5 * h * k2);
      const double k4 = f(x + h * k3);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    x_c_(i) = x;
  }
}

const ControlOutput& PassivityController::update(double t, const Vector& q_measured) {
  if (q_measured.size() != n_) {
    throw std::invalid_argument("passivity controller: q has " + std::to_string(q_measured.size()) +
                                " entries, expected " + std::to_string(n_));
  }
  if (has_previous_tick_) {
    if (!(t >= previous_t_)) {
      throw std::invalid_argument("passivity controller: time went backwards (" +
                                  std::to_string(t) + " after " + std::to_string(previous_t_) +
                                  ")");
    }
    integrate_controller_state(t - previous_t_);
  }
  has_previous_tick_ = true;
  previous_t_ = t;

  desired_ = trajectory_->sample(t);
  out_.error = q_measured - desired_.q;
  const Vector u_ff = feedforward_torque(*model_, desired_.q, desired_.q_dot, desired_.q_ddot);
  out_.command = model_->potential_gradient(q_measured) + u_ff;
  out_.clamped_joints = 0;
  for (int i = 0; i < n_; ++i) {
    last_phi_(i) = phi(i, out_.error(i) + x_c_(i));
    out_.command(i) -= last_phi_(i);
    const double limit = torque_limit_(i);
    const double u = out_.command(i);
    out_.torque(i) = std::clamp(u, -limit, limit);
    if (out_.torque(i) != u) out_.clamped_joints |= (1u << i);
  }
  return out_;
}

std::optional<double> PassivityController::lyapunov(const Vector& q, const Vector& q_dot) const {
  if (!has_previous_tick_) return std::nullopt;
  const Vector z = out_.error + x_c_;
  const Vector velocity_error = q_dot - desired_.q_dot;
  if (gains_.shaping == PotentialShaping::kSaturated) {
    return saturated_lyapunov(*model_, gains_.alpha, gains_.beta, gains_.k_c, z, x_c_, q,
                              velocity_error);
  }
  return linear_lyapunov(*model_, gains_.k_i, gains_.k_c, z, x_c_, q, velocity_error);
}

}  // namespace pera::control
