#include "pera/control/passivity_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "pera/control/lyapunov.hpp"
#include "pera/control/port_hamiltonian.hpp"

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

// kMaxRk4Substeps (the header): a 1 kHz period needs one substep (the paper's gains: h rate <=
// 0.18); 64 keep a 50 ms period of those gains (45 substeps on joint 1) on the accurate path.
// 64 substeps of 3 joints cost 768 tanh.

// Backward-Euler steps of the stiff path's coarse solution (its fine one takes twice as many).
constexpr int kImplicitSteps = 16;

// Iterations of each safeguarded Newton solve. A step that leaves the bracket is replaced by a
// bisection, so 64 iterations always end within the bracket; Newton on these smooth increasing
// functions normally converges in under 10.
constexpr int kMaxSolverIterations = 64;

}  // namespace

PassivityController::PassivityController(std::shared_ptr<const model::RobotModel> model,
                                         std::shared_ptr<const planning::Trajectory> trajectory,
                                         const PassivityGains& gains, const Vector& torque_limit,
                                         const Vector& x_c0, const PassivityOptions& options)
    : model_(std::move(model)),
      trajectory_(std::move(trajectory)),
      gains_(gains),
      torque_limit_(torque_limit),
      options_(options),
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
  if (options_.nominal_period &&
      !(*options_.nominal_period > 0.0 && std::isfinite(*options_.nominal_period))) {
    throw std::invalid_argument("passivity controller: the nominal period must be positive");
  }
  if (!(options_.late_tolerance >= 1.0 && std::isfinite(options_.late_tolerance))) {
    throw std::invalid_argument("passivity controller: the late-tick tolerance must be >= 1");
  }
  // |d phi_i / d z_i| <= alpha_i beta_i (tanh' <= 1) or K_I,i, so the x_c dynamics of joint i
  // never has a rate above R_c,i (that + K_c,i). (It may overflow to +inf for absurd gains: the
  // stiff path then handles every step.)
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
  out_.status = ControlStatus::kOk;
  last_phi_ = Vector::Zero(n_);
  fault_ = ControlStatus::kOk;
  has_finite_q_ = false;
  last_finite_q_ = Vector::Zero(n_);
}

double PassivityController::phi(int i, double z) const noexcept {
  if (gains_.shaping == PotentialShaping::kSaturated) {
    return gains_.alpha(i) * std::tanh(gains_.beta(i) * z);
  }
  return gains_.k_i(i) * z;
}

double PassivityController::phi_slope(int i, double z) const noexcept {
  if (gains_.shaping == PotentialShaping::kSaturated) {
    const double th = std::tanh(gains_.beta(i) * z);
    return gains_.alpha(i) * gains_.beta(i) * (1.0 - th * th);
  }
  return gains_.k_i(i);
}

double PassivityController::rk4_step(int i, double x, double e, double h,
                                     double k1_phi) const noexcept {
  const double r = gains_.r_c(i), k = gains_.k_c(i);
  auto f = [&](double xc) { return -r * (phi(i, e + xc) + k * xc); };
  const double k1 = -r * (k1_phi + k * x);
  const double k2 = f(x + 0.5 * h * k1);
  const double k3 = f(x + 0.5 * h * k2);
  const double k4 = f(x + h * k3);
  return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// The gains are diagonal, so x_c decouples into one scalar ODE per joint with the error of the
// last tick held: x' = f(x) = -r (phi(e + x) + k x). f is strictly decreasing (phi increasing,
// k > 0) with a single root x*, so the exact solution moves monotonically from x towards x*
// without reaching it. Both paths below keep that: the result lies between x and x*.
//
// Normal path: RK4 substeps with h * rate <= 0.2, at most kMaxRk4Substeps of them. No overshoot:
// with L = rate >= |f'| and f(x*) = 0, |f(y)| <= L |x* - y|, so for x < x* every stage point
// stays below x + h L (x* - x) < x* (h L <= 1), every stage slope lies in (0, L (x* - x)], and the
// step ends in (x, x + 0.2 (x* - x)] (mirrored for x > x*).
int PassivityController::x_c_substeps(int i, double dt) const noexcept {
  // In double: dt * rate may be +inf (a huge gap or gain) or NaN (inf * 0); neither converts to
  // int below, since both fail the comparison.
  const double substeps = std::ceil(dt * rate_bound_(i) / kMaxStepTimesRate);
  if (!(substeps <= kMaxRk4Substeps)) return 0;
  return std::max(1, static_cast<int>(substeps));
}

double PassivityController::advance_joint(int i, double x, double e, double phi0,
                                          double dt) const noexcept {
  if (!(dt > 0.0)) return x;
  const int steps = x_c_substeps(i, dt);
  if (steps == 0) return stiff_advance(i, x, e, dt);
  const double h = dt / steps;
  for (int s = 0; s < steps; ++s) {
    // The first stage's phi(e + x_c) is the one the command of the last tick used.
    x = rk4_step(i, x, e, h, s == 0 ? phi0 : phi(i, e + x));
  }
  return x;
}

// Stiff path, for gaps the normal path would need more than kMaxRk4Substeps for (a late tick,
// or a large R_c): bounded cost whatever dt (+inf included) and the gains.
//  1. x* by a safeguarded Newton solve of F(x) = phi(e + x) + k x = 0, bracketed by 0 and -e
//     (F(0) = phi(e) and F(-e) = -k e have opposite signs).
//  2. Backward Euler over the whole gap, n = kImplicitSteps and 2 n steps, extrapolated
//     (Richardson: 2 x_2n - x_n cancels the first-order error). Backward Euler is L-stable and,
//     on a decreasing f, monotone for any h: its y solves G(y) = (y - x_n) / (h r) + F(y) = 0,
//     G increasing with G(x_n) = F(x_n) and G(x*) = (x* - x_n) / (h r) of opposite signs, so y
//     lies between x_n and x* (the bracket of its Newton solve); h = +inf gives y = x*. The
//     extrapolation may step past that interval, so the result is clamped back into it.
// Measured against a fine RK4 reference (paper gains, gaps 0.07-10 s, errors up to 5 rad): at
// most 1.6e-4 relative error in x_c, where 16 plain steps were off by 1.9e-2 and RK4 substeps
// resolving the first 64 h of the gap did not help (2.2e-2, at 15 times the cost).
// Cost: 1 + 3 kImplicitSteps solves of at most kMaxSolverIterations iterations (one tanh each);
// measured: 1-2 iterations per solve.
double PassivityController::stiff_advance(int i, double x, double e, double dt) const noexcept {
  const double r = gains_.r_c(i), k = gains_.k_c(i);
  const double slope0 = phi_slope(i, 0.0);
  // Linearized about z = 0 (exact for the linear law): x* ~ -slope e / (slope + k).
  const double x_star = solve_increasing(i, e, 0.0, 0.0, std::min(0.0, -e), std::max(0.0, -e),
                                         -e * (slope0 / (slope0 + k)));
  const double slope_star = phi_slope(i, e + x_star) + k;
  // n backward-Euler steps of dt / n from x.
  auto backward_euler = [&](int n) {
    const double hr = dt / n * r;
    // c = 1 / (h r); a product h r that underflows to 0 means no motion at all.
    if (!(hr > 0.0)) return x;
    const double c = std::isfinite(hr) ? 1.0 / hr : 0.0;
    double y = x;
    for (int s = 0; s < n; ++s) {
      // Linearized about x* (exact for the linear law).
      const double guess = (c * y + slope_star * x_star) / (c + slope_star);
      y = solve_increasing(i, e, c, y, std::min(y, x_star), std::max(y, x_star), guess);
    }
    return y;
  };
  const double coarse = backward_euler(kImplicitSteps);
  const double fine = backward_euler(2 * kImplicitSteps);
  // Between the old x and x*.
  return std::clamp(2.0 * fine - coarse, std::min(x, x_star), std::max(x, x_star));
}

double PassivityController::solve_increasing(int i, double e, double c, double anchor, double lo,
                                             double hi, double guess) const noexcept {
  const double k = gains_.k_c(i);
  const bool saturated = gains_.shaping == PotentialShaping::kSaturated;
  // Halves first: hi - lo could overflow.
  auto midpoint = [&] { return 0.5 * lo + 0.5 * hi; };
  // NaN fails every comparison, so a NaN guess or Newton step becomes a bisection.
  double y = guess >= lo && guess <= hi ? guess : midpoint();
  for (int it = 0; it < kMaxSolverIterations && lo < hi; ++it) {
    // phi and its slope from one tanh: the tanh is the cost of an iteration.
    double phi_y, slope;
    if (saturated) {
      const double th = std::tanh(gains_.beta(i) * (e + y));
      phi_y = gains_.alpha(i) * th;
      slope = gains_.alpha(i) * gains_.beta(i) * (1.0 - th * th);
    } else {
      phi_y = gains_.k_i(i) * (e + y);
      slope = gains_.k_i(i);
    }
    const double g = c * (y - anchor) + phi_y + k * y;
    if (g == 0.0) return y;
    if (g < 0.0) {
      lo = y;
    } else if (g > 0.0) {
      hi = y;
    } else {
      break;  // NaN (overflowing gains): the bracket's midpoint is as good as any point in it
    }
    const double next = y - g / (c + slope + k);
    // A Newton step this small means the previous one already converged quadratically: y is
    // the root to round-off.
    if (std::abs(next - y) <= 1e-15 * std::abs(y)) return next >= lo && next <= hi ? next : y;
    y = next > lo && next < hi ? next : midpoint();
    if (y == lo || y == hi) return y;  // the bracket is two adjacent doubles
  }
  return midpoint();
}

const ControlOutput& PassivityController::enter_fault(ControlStatus kind) noexcept {
  fault_ = kind;
  return safe_output();
}

const ControlOutput& PassivityController::safe_output() noexcept {
  Vector u = Vector::Zero(n_);
  if (has_finite_q_) {
    try {
      u = model_->potential_gradient(last_finite_q_);
    } catch (...) {
      u.setZero();
    }
    if (u.size() != n_ || !u.allFinite()) u = Vector::Zero(n_);
  }
  out_.command = u;
  out_.clamped_joints = 0;
  for (int i = 0; i < n_; ++i) {
    const double limit = torque_limit_(i);
    out_.torque(i) = std::clamp(u(i), -limit, limit);
    if (out_.torque(i) != u(i)) out_.clamped_joints |= (1u << i);
  }
  out_.status = fault_;
  return out_;
}

const ControlOutput& PassivityController::update(double t, const Vector& q_measured) noexcept {
  const bool right_size = q_measured.size() == n_;
  const bool finite_q = right_size && q_measured.allFinite();
  if (finite_q) {
    last_finite_q_ = q_measured;
    has_finite_q_ = true;
  }
  if (fault_ != ControlStatus::kOk) return safe_output();
  if (!right_size) return enter_fault(ControlStatus::kFaultWrongSize);
  if (!finite_q) return enter_fault(ControlStatus::kFaultNonFiniteInput);
  if (!std::isfinite(t)) return enter_fault(ControlStatus::kFaultNonFiniteTime);
  if (has_previous_tick_ && !(t >= previous_t_)) {
    return enter_fault(ControlStatus::kFaultTimeReversed);
  }

  // Everything is computed into locals and committed only when the tick is good, so a faulting
  // tick leaves the law's state as the last good tick left it.
  try {
    Vector x_c = x_c_;
    bool late = false;
    if (has_previous_tick_) {
      const double dt = t - previous_t_;  // >= 0; +inf if the difference overflows
      for (int i = 0; i < n_; ++i) {
        x_c(i) = advance_joint(i, x_c_(i), out_.error(i), last_phi_(i), dt);
      }
      if (!x_c.allFinite()) return enter_fault(ControlStatus::kFaultNonFiniteState);
      late = options_.nominal_period && dt > options_.late_tolerance * *options_.nominal_period;
    }

    const planning::TrajectorySample desired = trajectory_->sample(t);
    if (desired.q.size() != n_ || desired.q_dot.size() != n_ || desired.q_ddot.size() != n_) {
      return enter_fault(ControlStatus::kFaultModel);
    }
    const Vector error = q_measured - desired.q;
    if (!error.allFinite()) return enter_fault(ControlStatus::kFaultModel);
    const std::optional<Vector> u_ff =
        try_feedforward_torque(*model_, desired.q, desired.q_dot, desired.q_ddot);
    const Vector gravity = model_->potential_gradient(q_measured);
    if (!u_ff || u_ff->size() != n_ || gravity.size() != n_) {
      return enter_fault(ControlStatus::kFaultModel);
    }
    Vector command = gravity + *u_ff;
    Vector phi_now(n_);
    for (int i = 0; i < n_; ++i) {
      phi_now(i) = phi(i, error(i) + x_c(i));
      command(i) -= phi_now(i);
    }
    if (!command.allFinite()) return enter_fault(ControlStatus::kFaultNonFiniteCommand);

    x_c_ = x_c;
    has_previous_tick_ = true;
    previous_t_ = t;
    desired_ = desired;
    out_.error = error;
    last_phi_ = phi_now;
    out_.command = command;
    out_.clamped_joints = 0;
    for (int i = 0; i < n_; ++i) {
      const double limit = torque_limit_(i);
      const double u = out_.command(i);
      out_.torque(i) = std::clamp(u, -limit, limit);
      if (out_.torque(i) != u) out_.clamped_joints |= (1u << i);
    }
    out_.status = late                       ? ControlStatus::kLate
                  : out_.clamped_joints != 0 ? ControlStatus::kClamped
                                             : ControlStatus::kOk;
  } catch (...) {
    // The model and the trajectory are user-supplied virtuals: one that throws must not take
    // the loop down (std::terminate in a noexcept function), it faults.
    return enter_fault(ControlStatus::kFaultModel);
  }
  return out_;
}

const planning::TrajectorySample* PassivityController::desired_sample(
    const planning::Trajectory& trajectory, double t) const noexcept {
  // desired_ and previous_t_ are only written by a good tick, together.
  const bool same = has_previous_tick_ && previous_t_ == t && &trajectory == trajectory_.get();
  return same ? &desired_ : nullptr;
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
