#include "pera/io/run_purpose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "pera/control/lyapunov.hpp"

namespace pera::io {
namespace {

std::string num(double x, const char* format = "%.3g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// H at an error of `e` on every joint, nothing else: the level the bound states.
std::optional<double> lyapunov_at_error(const scenario::Scenario& s, double e) {
  const control::PassivityGains& g = s.controller.gains;
  if (s.controller.is_baseline()) return std::nullopt;
  double h = 0.0;
  for (int i = 0; i < s.dof(); ++i) {
    if (g.shaping == control::PotentialShaping::kSaturated) {
      h += g.alpha(i) / g.beta(i) * control::log_cosh(g.beta(i) * e);
    } else {
      h += 0.5 * g.k_i(i) * e * e;
    }
  }
  return h;
}

void check_error(const scenario::Scenario& s, const sim::RunMetrics& m, RunPurpose& p) {
  if (m.ticks_after_settle == 0) return;
  std::string joints;
  for (int i = 0; i < m.max_abs_error_after_settle.size(); ++i) {
    const bool above = m.max_abs_error_after_settle(i) > s.error_threshold;
    p.error_above_threshold.push_back(above);
    if (!above) continue;
    p.met = false;
    joints += (joints.empty() ? "" : ", ") + std::to_string(i + 1) + " (" +
              num(m.max_abs_error_after_settle(i)) + " rad)";
  }
  if (!joints.empty()) {
    std::string w = "the error after the settle time exceeds metrics.error_threshold ";
    w += num(s.error_threshold) + " rad on joint";
    w += joints.find(',') == std::string::npos ? " " : "s ";
    w += joints + ": the run does not track";
    p.warnings.push_back(w);
  }
}

void check_lyapunov(const scenario::Scenario& s, const sim::RunMetrics& m, RunPurpose& p) {
  const std::optional<double> level = lyapunov_at_error(s, s.error_threshold);
  if (!level || !m.lyapunov_recorded || !m.lyapunov_initial) return;
  p.lyapunov_bound = std::max(*level, *m.lyapunov_initial);
  if (!m.lyapunov_max_after_settle) return;
  const double h = *m.lyapunov_max_after_settle;
  p.lyapunov_above_bound = !(h <= *p.lyapunov_bound);
  if (*p.lyapunov_above_bound) {
    p.met = false;
    p.warnings.push_back("the Lyapunov function reaches " + num(h, "%.4g") +
                         " J after the settle time, above its bound " +
                         num(*p.lyapunov_bound, "%.4g") +
                         " J (its initial value, or its value at metrics.error_threshold on "
                         "every joint): the run leaves the region it should stay in");
  }
}

}  // namespace

double oscillation_floor(const scenario::Scenario& s) {
  double floor = 1e-6;
  const plant::SensorOptions& sensors = s.plant.sensors;
  if (sensors.counts_per_revolution > 0) {
    floor = std::max(floor, 2.0 * std::numbers::pi / sensors.counts_per_revolution);
  }
  if (sensors.noise_std.size() > 0) floor = std::max(floor, sensors.noise_std.maxCoeff());
  return floor;
}

std::vector<bool> oscillating_joints(const scenario::Scenario& s, const sim::RunMetrics& m) {
  const double floor = oscillation_floor(s);
  std::vector<bool> out;
  for (const sim::JointOscillation& o : m.oscillation) {
    out.push_back(o.share > sim::kOscillationShare && o.amplitude >= floor);
  }
  return out;
}

RunPurpose run_purpose(const scenario::Scenario& s, const sim::Result& r) {
  RunPurpose p;
  check_error(s, r.metrics, p);
  check_lyapunov(s, r.metrics, p);
  const std::vector<bool> oscillating = oscillating_joints(s, r.metrics);
  for (std::size_t i = 0; i < oscillating.size(); ++i) {
    const sim::JointOscillation& o = r.metrics.oscillation[i];
    if (!oscillating[i]) continue;
    p.warnings.push_back("joint " + std::to_string(i + 1) + " oscillates at " +
                         num(o.frequency, "%.3g") + " Hz after the settle time (" +
                         num(o.amplitude) + " rad RMS, " + num(100.0 * o.share, "%.0f") +
                         "% of its error's variance): a limit cycle or chatter, not tracking "
                         "error");
  }
  return p;
}

}  // namespace pera::io
