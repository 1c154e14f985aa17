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

void MetricsAccumulator::add_tick(double t, const Vector& error, const Vector& command,
                                  const Vector& torque, std::uint32_t clamped_joints,
                                  std::optional<double> lyapunov) {
  ++m_.ticks;
  m_.simulated_time = t;
  // Tick times are k * h; the tolerance keeps a tick that lands on the settle time inside.
  const bool settled = t >= m_.settle_time - 1e-9;
  if (settled) ++m_.ticks_after_settle;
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
    m_.lyapunov_final = lyapunov;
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
  return r;
}

}  // namespace pera::sim
