// The deterministic figures of a run, accumulated at every control tick (not only at the
// recorded ones): tracking errors after the settle time, torques against their limits, clamp
// events, and the Lyapunov function's course.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "pera/model/types.hpp"
#include "pera/sim/error_spectrum.hpp"

namespace pera::sim {

struct RunMetrics {
  long ticks = 0;               ///< control ticks taken
  double simulated_time = 0.0;  ///< time of the last tick [s]
  double settle_time = 0.0;     ///< [s]
  long ticks_after_settle = 0;
  Vector max_abs_error;  ///< over the whole run [rad]
  /// max over the ticks of max_j |q_meas,j - q_d,j|: the law's own error (sensor model applied),
  /// what the torque certificate's tube is about [rad]
  double max_measured_error = 0.0;
  Vector max_abs_error_after_settle;        ///< [rad]
  Vector rms_error_after_settle;            ///< [rad]
  Vector max_abs_command;                   ///< unclamped [N m]
  Vector max_abs_torque;                    ///< applied [N m]
  Vector torque_limit;                      ///< [N m]
  std::array<long, kMaxDof> clamp_count{};  ///< ticks at which each joint was clamped
  std::optional<double> first_clamp_time;   ///< [s]
  std::optional<double> lyapunov_initial;   ///< H at the first tick [J]
  std::optional<double> lyapunov_final;     ///< H at the last tick [J]
  double lyapunov_max_rise = 0.0;       ///< largest H(t_k+1) - H(t_k) [J] (<= 0 when H never rose)
  double lyapunov_max_rise_time = 0.0;  ///< t_k+1 of that rise [s]
  std::optional<double> lyapunov_max_after_settle;  ///< largest H at or after the settle time [J]
  /// False when the run did not evaluate H (output.lyapunov: false): the lyapunov figures above
  /// are then not measurements, and the summary says null.
  bool lyapunov_recorded = true;
  /// Per joint after the settle time, the error's oscillation above oscillation_cut
  /// (error_spectrum.hpp); empty when too few ticks came after the settle time.
  std::vector<JointOscillation> oscillation;
  double oscillation_cut = 0.0;  ///< [Hz], the band's lower edge (four bins at least)
  /// Per joint after the settle time: the command's sign changes per second, counted between
  /// ticks whose |command| exceeds 1% of the limit (encoder dither below it is not chatter).
  Vector sign_flips_per_second;
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(int dof, double settle_time, const Vector& torque_limit);
  /// The error's spectrum after the settle time, for a run expected to take that many ticks
  /// after it, its band starting above `cut` [Hz].
  void measure_spectrum(long expected_ticks_after_settle, double period, double cut);
  void add_tick(double t, const Vector& error, const Vector& command, const Vector& torque,
                std::uint32_t clamped_joints, std::optional<double> lyapunov);
  /// The law's error q_meas - q_d at the tick.
  void add_measured_error(const Vector& error);
  /// The figures so far (RMS computed from the running sums).
  RunMetrics result() const;

 private:
  void count_sign_flips(const Vector& command);
  int n_;
  RunMetrics m_;
  Vector sum_sq_error_;
  std::optional<double> last_lyapunov_;
  bool first_rise_ = true;
  std::optional<ErrorSpectrum> spectrum_;
  double cut_ = 0.0;
  std::array<long, kMaxDof> sign_flips_{};
  std::array<int, kMaxDof> last_sign_{};  ///< of the last command beyond 1% of the limit
  double first_settled_t_ = -1.0;
};

}  // namespace pera::sim
