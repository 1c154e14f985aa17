#include "pera/cli/gain_check.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/io/certificate_report.hpp"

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

// The loop of joint i at inertia m, with the plant's sensor delay (the analysis stops at
// kMaxAnalysedDelayTicks: beyond it, the loop is taken at that delay, which is optimistic, and
// the line says so).
// Joint i's stiffness at zero error: alpha beta for the saturated law, K_I for the linear one.
double stiffness(const control::PassivityGains& g, int i) {
  return g.shaping == control::PotentialShaping::kSaturated ? g.alpha(i) * g.beta(i) : g.k_i(i);
}

analysis::JointLoopStability loop_at(const scenario::Scenario& s, int i, double m) {
  const control::PassivityGains& g = s.controller.gains;
  analysis::JointLoop l;
  l.stiffness = stiffness(g, i);
  l.inertia = m;
  l.k_c = g.k_c(i);
  l.r_c = g.r_c(i);
  l.period = s.control_period;
  l.delay_ticks = std::min(s.plant.sensors.delay_ticks, analysis::kMaxAnalysedDelayTicks);
  return analysis::sampled_loop_stability(l);
}

void check_loops(const scenario::Setup& setup, GainCheck& out) {
  const scenario::Scenario& s = setup.scenario();
  const int n = s.dof();
  const analysis::TrajectoryLoads loads =
      s.controller.starting_gains
          ? s.controller.starting_gains->loads
          : analysis::trajectory_loads(*setup.controller_model(), *setup.trajectory(), s.duration);
  Vector rho(n), omega_h(n);
  for (int i = 0; i < n; ++i) {
    // The smallest M_ii gives the fastest loop; the largest can be the less damped one.
    const analysis::JointLoopStability fast = loop_at(s, i, loads.inertia_min(i));
    const analysis::JointLoopStability slow = loop_at(s, i, loads.inertia_max(i));
    const bool fast_worse = fast.spectral_radius >= slow.spectral_radius;
    const analysis::JointLoopStability& worst = fast_worse ? fast : slow;
    rho(i) = worst.spectral_radius;
    omega_h(i) = fast.omega_h;
    if (!worst.stable()) {
      const control::PassivityGains& g = s.controller.gains;
      const double k = stiffness(g, i);
      out.warnings.push_back(
          "joint " + std::to_string(i + 1) +
          ": its loop, linearised at zero error, is unstable at this control period (it grows " +
          num(worst.spectral_radius, "%.5g") + " times a tick at M_ii = " +
          num(fast_worse ? loads.inertia_min(i) : loads.inertia_max(i)) + " kg m^2, omega h = " +
          num(worst.omega_h, "%.3g") + "; x_c's damping R_c (alpha beta + K_c) h = " +
          num(g.r_c(i) * (k + g.k_c(i)) * s.control_period, "%.3g") +
          "): the error can only stay small through tanh's saturation or the plant's friction; "
          "controller.gains: auto designs a damped loop");
    }
  }
  out.lines.push_back("joint loops:    omega h " + list(omega_h, "%.3g") +
                      ", spectral radius a tick " + list(rho, "%.5g") +
                      " (linearised and sampled; < 1 is stable)");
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
