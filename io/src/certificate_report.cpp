#include "pera/io/certificate_report.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include "pera/common/number_text.hpp"

namespace pera::io {

namespace {

std::string yaml_list(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + common::format_number(v(i));
  return s + "]";
}

std::string yes_no(bool b) { return b ? "true" : "false"; }

std::string fixed(double x, const char* fmt = "%.6f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

std::string radius_text(double r) {
  return r >= std::numbers::pi ? std::string("pi") : fixed(r, "%.4f");
}

// Angles for a person: +-pi by name, others to 4 digits.
std::string angle_list(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double turns = v(i) / std::numbers::pi;
    const double whole = std::round(turns);
    char x[32];
    if (std::abs(turns - whole) < 1e-12 && std::abs(whole) == 1.0) {
      std::snprintf(x, sizeof x, "%spi", whole < 0 ? "-" : "");
    } else {
      std::snprintf(x, sizeof x, "%.4g", v(i));
    }
    if (i) s += ", ";
    s += x;
  }
  return s + "]";
}

bool periodic_everywhere(const analysis::TorqueCertificate& c) {
  return ((c.global_upper - c.global_lower).array() >= 2.0 * std::numbers::pi - 1e-15).all();
}

}  // namespace

std::string format_certificate_table(const scenario::Setup& setup,
                                     const analysis::TorqueCertificate& c, double seconds) {
  std::string s;
  s += "torque certificate of the saturated law: |u_i| <= sup |dV/dq_i| + alpha_i + max_k "
       "|u_ff,i(t_k)|\n";
  s += "  controller model " + setup.controller_model()->name() + ", global region " +
       (periodic_everywhere(c) ? std::string("all of joint space")
                               : "the joint-limit box " + angle_list(c.global_lower) + " to " +
                                     angle_list(c.global_upper) + " rad") +
       ", " + std::to_string(c.ticks) + " ticks\n";
  s += "  joint  limit  sup|dV/dq|  alpha  max|u_ff|  global bound  certified  tube radius\n";
  char line[200];
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    const analysis::JointTorqueCertificate& j = c.joints[i];
    std::snprintf(line, sizeof line, "  %5zu %6.4g %11.7f %6.4g %10.6f %13.7f  %-9s  %s\n", i + 1,
                  j.limit, j.global_gravity ? j.global_gravity->upper : std::nan(""), j.alpha,
                  j.feedforward, j.global_bound ? *j.global_bound : std::nan(""),
                  j.global_certified ? "yes" : "NO", radius_text(j.tube_radius).c_str());
    s += line;
  }
  if (c.tube_radius >= std::numbers::pi) {
    s += "  every joint is certified globally: the limits hold whatever the tracking error\n";
  } else if (c.tube_certified) {
    s += "  largest tube radius " + fixed(c.tube_radius, "%.4f") +
         " rad: every joint's limit holds while max_j |q_meas,j - q_d,j| <= " +
         fixed(c.tube_radius, "%.4f") + " rad at every tick\n";
  } else {
    s += "  no tube certifies every joint: the trajectory itself needs more than a limit\n";
  }
  if (!c.exact) {
    s += "  budget reached (budget.certificate_boxes): the bounds are rigorous but not tight, the "
         "radii proved but maybe not the largest\n";
  }
  s += "  " + std::to_string(c.boxes) + " boxes of a budget of " + std::to_string(c.box_budget) +
       ", computed in " + fixed(seconds, "%.2f") + " s\n";
  return s;
}

std::string format_certificate_yaml(const scenario::Setup& setup,
                                    const analysis::TorqueCertificate& c) {
  const scenario::Scenario& scenario = setup.scenario();
  std::string s;
  s += "# pera torque certificate of the saturated law (docs/torque_certificate.md):\n";
  s += "# |u_i| <= sup over the region of |dV/dq_i| + alpha_i + max over the ticks of "
       "|u_ff,i(t_k)|.\n";
  s += "scenario: \"" + scenario.name + "\"\n";
  s += "controller_model: \"" + setup.controller_model()->name() + "\"\n";
  s += "global_region:\n";
  s += "  lower_rad: " + yaml_list(c.global_lower) + "\n";
  s += "  upper_rad: " + yaml_list(c.global_upper) + "\n";
  s += "ticks: " + std::to_string(c.ticks) + "\n";
  s += "tube_radius_rad: " + common::format_number(c.tube_radius) + "\n";
  s += "tube_certified: " + yes_no(c.tube_certified) + "\n";
  // false: the budget was reached, the bounds are rigorous but not tight (the radii proved,
  // maybe not the largest).
  s += "bound_exact: " + yes_no(c.exact) + "\n";
  s += "boxes: " + std::to_string(c.boxes) + "\n";
  s += "box_budget: " + std::to_string(c.box_budget) + "\n";
  s += "joints:\n";
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    const analysis::JointTorqueCertificate& j = c.joints[i];
    const analysis::GravityTorqueBound& g = *j.global_gravity;
    const analysis::GravityTorqueBound& t = *j.tube_gravity;
    s += "  - joint: " + std::to_string(i + 1) + "\n";
    s += "    limit_Nm: " + common::format_number(j.limit) + "\n";
    s += "    global_bound_Nm: " + common::format_number(*j.global_bound) + "\n";
    s += "    global_certified: " + yes_no(j.global_certified) + "\n";
    s += "    tube_radius_rad: " + common::format_number(j.tube_radius) + "\n";
    s += "    tube_certified: " + yes_no(j.tube_certified) + "\n";
    s += "    bound_exact: " + yes_no(j.exact) + "\n";
    s += "    terms:\n";
    s += "      gravity_global_Nm: " + common::format_number(g.upper) + "\n";
    s += "      gravity_global_attained_Nm: " + common::format_number(g.best) + "\n";
    s += "      gravity_global_attained_at_rad: " + yaml_list(g.best_q) + "\n";
    s += "      alpha_Nm: " + common::format_number(j.alpha) + "\n";
    s += "      feedforward_max_Nm: " + common::format_number(j.feedforward) + "\n";
    s += "      feedforward_max_time_s: " + common::format_number(j.feedforward_time) + "\n";
    s += "    at_tube_radius:\n";
    s += "      gravity_Nm: " + common::format_number(t.upper) + "\n";
    s += "      bound_Nm: " + common::format_number(*j.tube_bound) + "\n";
  }
  return s;
}

}  // namespace pera::io
