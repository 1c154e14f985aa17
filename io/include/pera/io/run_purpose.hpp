// Whether a run did what it was for, beyond running: a run whose every tick worked can still
// fail its purpose (it tracks worse than metrics.error_threshold, or its Lyapunov function
// climbs past what such an error would give it, or a joint limit-cycles). summary.yaml's
// `purpose` section and the warnings `pera run` prints come from here; the exit code stays 0
// (the run itself worked). docs/loop_analysis.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pera/scenario/scenario.hpp"
#include "pera/sim/runner.hpp"

namespace pera::io {

struct RunPurpose {
  /// max |error| after the settle time > metrics.error_threshold, per joint (empty: no tick
  /// after the settle time)
  std::vector<bool> error_above_threshold;
  /// The stated bound on H after the settle time [J]: the larger of H's initial value and its
  /// value at an error of metrics.error_threshold on every joint (no velocity error, x_c = 0):
  /// sum_i alpha_i / beta_i ln cosh(beta_i threshold), or 1/2 K_I threshold^2 for the linear
  /// law. None without a recorded H (a baseline, output.lyapunov: false).
  std::optional<double> lyapunov_bound;
  std::optional<bool> lyapunov_above_bound;  ///< max H after the settle time > the bound
  bool met = true;                           ///< no error above the threshold, H within bound
  /// One line each: the errors above the threshold, H past its bound, an oscillating joint.
  std::vector<std::string> warnings;
};

/// The RMS [rad] below which an error's band is not named an oscillation: what the sensors
/// cannot resolve (an encoder's count, 2 pi / counts_per_revolution; the largest noise_std),
/// and 1e-6 rad at least (round-off, not motion).
double oscillation_floor(const scenario::Scenario& scenario);

/// Per joint: its band holds more than sim::kOscillationShare of the error's variance with an
/// RMS at or above oscillation_floor. Empty when the run has no spectrum.
std::vector<bool> oscillating_joints(const scenario::Scenario& scenario, const sim::RunMetrics& m);

RunPurpose run_purpose(const scenario::Scenario& scenario, const sim::Result& result);

}  // namespace pera::io
