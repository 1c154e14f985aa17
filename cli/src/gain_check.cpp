#include "pera/cli/gain_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/io/certificate_report.hpp"
#include "pera/scenario/loop_check.hpp"

namespace pera::cli {
namespace {

std::string num(double x, const char* format = "%.4g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string list(const Vector& v, const char* format = "%.4g") {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v(i), format);
  return s + "]";
}

// Joint i's stiffness at zero error: alpha beta for the saturated law, K_I for the linear one.
double stiffness(const control::PassivityGains& g, int i) {
  return g.shaping == control::PotentialShaping::kSaturated ? g.alpha(i) * g.beta(i) : g.k_i(i);
}

// "[0.995-0.998, 1.003]": each joint's range of radii along the trajectory. (Built with +=:
// GCC 12 warns falsely on "literal" + std::string chains.)
std::string ranges(const std::vector<analysis::JointLoopRange>& r) {
  std::string s = "[";
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (i) s += ", ";
    const std::string lo = num(r[i].radius_min, "%.7g"), hi = num(r[i].radius_max, "%.7g");
    s += lo;
    if (hi != lo) {
      s += '-';
      s += hi;
    }
  }
  return s + "]";
}

std::string margins(const analysis::LoopAnalysis& a) {
  std::string delay = "[", factors = "[";
  for (std::size_t i = 0; i < a.delay_margin_ticks.size(); ++i) {
    if (i) {
      delay += ", ";
      factors += ", ";
    }
    const auto& d = a.delay_margin_ticks[i];
    if (!d) {
      delay += "none";
    } else {
      delay += std::to_string(*d);
      if (*d == analysis::kMaxAnalysedDelayTicks) delay += '+';
    }
    const auto &lo = a.inertia_factor_low[i], &hi = a.inertia_factor_high[i];
    if (lo && hi) {
      factors += num(*lo, "%.3g");
      factors += '-';
      factors += num(*hi, "%.3g");
    } else {
      factors += "none";
    }
  }
  std::string s = "delay margin ";
  s += delay;
  s += "] ticks, inertia factors ";
  s += factors;
  return s + "]";
}

void warn_unstable(const scenario::Scenario& s, const analysis::LoopAnalysis& a, int i,
                   GainCheck& out) {
  const auto j = static_cast<std::size_t>(i);
  const control::PassivityGains& g = s.controller.gains;
  const double k = stiffness(g, i);
  const bool at_model = a.model[j].radius_max >= 1.0;
  const analysis::JointLoopRange& r = at_model ? a.model[j] : a.plant[j];
  std::string w = "joint " + std::to_string(i + 1) + ": its loop, linearised at zero error, is ";
  w += at_model ? "unstable at this control period (it grows up to "
                : "stable at the controller model's inertia but unstable at the plant's (it "
                  "grows up to ";
  w += num(r.radius_max, "%.6g") + " times a tick, M_ii " + num(r.inertia_min) + "-" +
       num(r.inertia_max) + " kg m^2, omega h up to " +
       num(std::sqrt(k / r.inertia_min) * s.control_period, "%.3g") +
       "; x_c's damping R_c (alpha beta + K_c) h = " +
       num(g.r_c(i) * (k + g.k_c(i)) * s.control_period, "%.3g") +
       "): the error can only stay small through tanh's saturation or the plant's friction; "
       "controller.gains: auto designs a damped loop";
  out.warnings.push_back(w);
}

void check_loops(const scenario::Setup& setup, GainCheck& out) {
  const scenario::Scenario& s = setup.scenario();
  const std::optional<analysis::LoopAnalysis> a = scenario::loop_analysis(setup);
  if (!a) return;
  const int n = s.dof();
  Vector omega_h(n);
  for (int i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(i);
    omega_h(i) =
        std::sqrt(stiffness(s.controller.gains, i) / a->model[j].inertia_min) * s.control_period;
    if (a->model[j].radius_max >= 1.0 || a->plant[j].radius_max >= 1.0) {
      warn_unstable(s, *a, i, out);
    }
  }
  out.lines.push_back("joint loops:    omega h " + list(omega_h, "%.3g") +
                      " (linearised and sampled; a spectral radius < 1 a tick is stable)");
  out.lines.push_back("  at the model: spectral radius " + ranges(a->model) +
                      " along the trajectory");
  out.lines.push_back(
      "  at the plant: spectral radius " + ranges(a->plant) +
      (scenario::is_physics_engine(s.plant.kind) && s.plant.friction.viscous.size() > 0
           ? " (its inertia and viscous friction)"
           : " (its inertia)"));
  out.lines.push_back("  at the plant: " + margins(*a));
  if (s.plant.sensors.delay_ticks > analysis::kMaxAnalysedDelayTicks) {
    out.lines.push_back("                (analysed with " +
                        std::to_string(analysis::kMaxAnalysedDelayTicks) + " ticks of delay, not " +
                        std::to_string(s.plant.sensors.delay_ticks) + ": optimistic)");
  }
}

void check_certificate(const scenario::Setup& setup, bool bounds, const std::atomic<bool>* stop,
                       const scenario::CertificateProgress& progress, GainCheck& out) {
  const auto c = scenario::CertificateTask(setup, bounds).wait(stop, progress);
  if (c->interrupted) {
    out.lines.push_back("certificate:    not computed (interrupted)");
    out.interrupted = true;
    return;
  }
  out.lines.push_back("certificate:    torque limits proven within " + num(c->tube_radius) +
                      " rad of the trajectory" +
                      (c->tube_radius >= 3.14159 ? " (everywhere)" : ""));
  if (c->tube_radius < kCertificateWarningRadius) {
    std::string joints;
    for (std::size_t i = 0; i < c->joints.size(); ++i) {
      if (c->joints[i].tube_radius < kCertificateWarningRadius) {
        joints += (joints.empty() ? "" : ", ") + std::to_string(i + 1);
      }
    }
    const std::string which =
        (joints.find(',') == std::string::npos ? "joint " : "joints ") + joints;
    out.warnings.push_back(
        c->tube_certified
            ? "the torque certificate holds only within " + num(c->tube_radius) +
                  " rad of the trajectory (" + which + "), less than the " +
                  num(kCertificateWarningRadius) +
                  " rad the runs are held to: an error that large may clamp; lower alpha, or "
                  "see pera check --certificate"
            : "the torque certificate fails even on the trajectory (" + which +
                  "): gravity, feedforward and alpha together may exceed the limit there; lower "
                  "alpha, or see pera check --certificate");
  }
}

}  // namespace

CoupledCheck coupled_check(const scenario::Setup& setup, const std::atomic<bool>* stop,
                           const analysis::CoupledLoopProgress& progress) {
  std::optional<analysis::CoupledLoop> c;
  try {
    c = scenario::coupled_loop(setup, stop, progress);
  } catch (const std::exception& e) {
    return {std::string("coupled loop:   not analysed (") + e.what() + ")"};
  }
  if (!c) return {"coupled loop:   not analysed (a baseline's loop is not the paper's law)"};
  if (c->interrupted) return {"coupled loop:   not computed (interrupted)", true};
  std::string s = "coupled loop:   growth ";
  s += num(c->rho, "%.7g");
  s += " a tick (";
  s += c->rho < 1.0 ? "< 1: stable" : ">= 1: unstable";
  s += "; the largest Floquet exponent ";
  switch (c->window) {
    case analysis::CoupledWindow::kPeriod:
      s += "over one period of " + std::to_string(c->ticks) + " ticks at the run's end";
      break;
    case analysis::CoupledWindow::kFixedPoint:
      s += "at the held point: the one-tick Jacobian's spectral radius";
      break;
    case analysis::CoupledWindow::kAfterSettle:
      s += "over the " + std::to_string(c->ticks) +
           " ticks after the settle time, a finite-time estimate";
      if (!c->hold_at_rest) {
        s += ": the run does not come to rest at the held point (a limit cycle, or too slow a "
             "loop; near 1 is the cycle's own direction)";
      }
      break;
  }
  if (c->delay_ticks > 0) {
    s += "; with the " + std::to_string(c->delay_ticks) + "-tick sensor delay in the state";
  }
  return {s + ")"};
}

GainCheck gain_check(const scenario::Setup& setup, bool with_certificate, bool certificate_bounds,
                     const std::atomic<bool>* stop, const scenario::CertificateProgress& progress) {
  const scenario::Scenario& s = setup.scenario();
  GainCheck out;
  const scenario::ControllerSpec& c = s.controller;
  if (c.is_baseline()) return out;
  if (c.starting_gains) {
    const analysis::StartingGains& d = *c.starting_gains;
    out.lines.push_back("gains:          auto, bandwidth " + list(d.bandwidth) + " rad/s");
    out.lines.push_back("                alpha " + list(c.gains.alpha) + ", beta " +
                        list(c.gains.beta) + ", K_c " + list(c.gains.k_c) + ", R_c " +
                        list(c.gains.r_c));
  }
  try {
    check_loops(setup, out);
  } catch (const std::exception& e) {
    out.lines.push_back(std::string("joint loops:    not analysed (") + e.what() + ")");
  }
  if (with_certificate && setup.has_certificate()) {
    try {
      check_certificate(setup, certificate_bounds, stop, progress, out);
    } catch (const std::exception& e) {
      out.lines.push_back(std::string("certificate:    not computed (") + e.what() + ")");
    }
  }
  return out;
}

}  // namespace pera::cli
