#include "pera/sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace pera::sim {

MetricsAccumulator::MetricsAccumulator(int dof, double settle_time, const Vector& torque_limit)
    : n_(dof) {
  m_.settle_time = settle_time;
  m_.torque_limit = torque_limit;
  m_.max_abs_error = Vector::Zero(n_);
  m_.max_abs_error_after_settle = Vector::Zero(n_);
  m_.rms_error_after_settle = Vector::Zero(n_);
  m_.max_abs_command = Vector::Zero(n_);
  m_.max_abs_torque = Vector::Zero(n_);
  sum_sq_error_ = Vector::Zero(n_);
}

void MetricsAccumulator::measure_spectrum(long expected_ticks_after_settle, double period,
                                          double cut) {
  spectrum_.emplace(n_, expected_ticks_after_settle, period);
  cut_ = cut;
}

void MetricsAccumulator::add_tick(double t, const Vector& error, const Vector& command,
                                  const Vector& torque, std::uint32_t clamped_joints,
                                  std::optional<double> lyapunov) {
  ++m_.ticks;
  m_.simulated_time = t;
  // Tick times are k * h; the tolerance keeps a tick that lands on the settle time inside.
  const bool settled = t >= m_.settle_time - 1e-9;
  if (settled) {
    ++m_.ticks_after_settle;
    if (first_settled_t_ < 0.0) first_settled_t_ = t;
    if (spectrum_) spectrum_->add(error);
    count_sign_flips(command);
  }
  for (int i = 0; i < n_; ++i) {
    const double e = std::abs(error(i));
    m_.max_abs_error(i) = std::max(m_.max_abs_error(i), e);
    if (settled) {
      m_.max_abs_error_after_settle(i) = std::max(m_.max_abs_error_after_settle(i), e);
      sum_sq_error_(i) += e * e;
    }
    m_.max_abs_command(i) = std::max(m_.max_abs_command(i), std::abs(command(i)));
    m_.max_abs_torque(i) = std::max(m_.max_abs_torque(i), std::abs(torque(i)));
    if (clamped_joints & (1u << i)) {
      ++m_.clamp_count[static_cast<std::size_t>(i)];
      if (!m_.first_clamp_time) m_.first_clamp_time = t;
    }
  }
  if (lyapunov) {
    if (!m_.lyapunov_initial) m_.lyapunov_initial = lyapunov;
    if (last_lyapunov_) {
      const double rise = *lyapunov - *last_lyapunov_;
      if (first_rise_ || rise > m_.lyapunov_max_rise) {
        m_.lyapunov_max_rise = rise;
        m_.lyapunov_max_rise_time = t;
        first_rise_ = false;
      }
    }
    last_lyapunov_ = lyapunov;
    if (settled && !(m_.lyapunov_max_after_settle >= *lyapunov)) {
      m_.lyapunov_max_after_settle = lyapunov;
    }
    m_.lyapunov_final = lyapunov;
  }
}

void MetricsAccumulator::count_sign_flips(const Vector& command) {
  for (int i = 0; i < n_; ++i) {
    const double limit = m_.torque_limit(i);
    const double floor = std::isfinite(limit) ? 0.01 * limit : 0.0;
    if (!(std::abs(command(i)) > floor)) continue;
    const int sign = command(i) > 0.0 ? 1 : -1;
    int& last = last_sign_[static_cast<std::size_t>(i)];
    if (last != 0 && sign != last) ++sign_flips_[static_cast<std::size_t>(i)];
    last = sign;
  }
}

void MetricsAccumulator::add_measured_error(const Vector& error) {
  if (error.size() > 0) {
    m_.max_measured_error = std::max(m_.max_measured_error, error.cwiseAbs().maxCoeff());
  }
}

RunMetrics MetricsAccumulator::result() const {
  RunMetrics r = m_;
  for (int i = 0; i < n_; ++i) {
    r.rms_error_after_settle(i) =
        m_.ticks_after_settle > 0
            ? std::sqrt(sum_sq_error_(i) / static_cast<double>(m_.ticks_after_settle))
            : 0.0;
  }
  const double settled_time = m_.simulated_time - first_settled_t_;
  r.sign_flips_per_second = Vector::Zero(n_);
  for (int i = 0; i < n_; ++i) {
    if (settled_time > 0.0) {
      r.sign_flips_per_second(i) =
          static_cast<double>(sign_flips_[static_cast<std::size_t>(i)]) / settled_time;
    }
  }
  if (spectrum_) {
    r.oscillation = spectrum_->result(cut_);
    r.oscillation_cut = std::max(cut_, 4.0 * spectrum_->bin_width());
  }
  return r;
}

}  // namespace pera::sim
