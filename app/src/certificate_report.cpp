#include "pera/app/certificate_report.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include "pera/app/atomic_file.hpp"
#include "pera/app/scenario_setup.hpp"
#include "pera/common/number_text.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/rigid_chain_model.hpp"

namespace pera::app {

namespace {

// Exit codes of certificate_command (main's).
constexpr int kOk = 0;
constexpr int kBadInput = 1;
constexpr int kOutputError = 3;

// Exact text of a double (hexadecimal: two keys are equal only for the same bits).
std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string exact(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += exact(v(i)) + ",";
  return s + "]";
}

template <typename Matrix3Like>
std::string exact_matrix(const Matrix3Like& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.size(); ++i) s += exact(m.data()[i]) + ",";
  return s + "]";
}

// The model's identity: every parameter its V, M and limits depend on.
std::string model_key(const model::RobotModel& m) {
  if (const auto* p = dynamic_cast<const model::PaperModel*>(&m)) {
    const model::PaperModelParameters& q = p->parameters();
    return "paper " + exact(q.g) + exact(q.L1) + exact(q.L2) + exact(q.m1) + exact(q.m2) +
           exact(q.I1) + exact(q.I2) + exact(q.I3);
  }
  if (const auto* c = dynamic_cast<const model::RigidChainModel*>(&m)) {
    const model::RigidChainParameters& q = c->parameters();
    std::string s = "chain " + q.name + exact_matrix(q.gravity);
    for (const model::RigidBody& b : q.bodies) {
      s += exact_matrix(b.joint_rotation);
      s += exact_matrix(b.joint_translation);
      s += exact_matrix(b.axis);
      s += exact(b.mass);
      s += exact_matrix(b.com);
      s += exact_matrix(b.inertia);
    }
    return s + exact(q.limits.lower) + exact(q.limits.upper) + exact(q.limits.effort);
  }
  throw std::invalid_argument("torque certificate: unknown controller model " + m.name());
}

// All of joint space for the paper's model; a URDF robot's joint-limit box.
analysis::JointBox global_region(const model::RobotModel& m) {
  if (const auto* c = dynamic_cast<const model::RigidChainModel*>(&m)) {
    const model::JointLimits& l = c->parameters().limits;
    if (l.lower.size() == m.dof() && l.upper.size() == m.dof()) {
      return analysis::JointBox::revolute_limits(l.lower, l.upper);
    }
  }
  return analysis::JointBox::torus(m.dof());
}

std::string key_of(const Scenario& s, const model::RobotModel& m) {
  const TrajectorySpec& t = s.trajectory;
  std::string key = model_key(m);
  key += " alpha " + exact(s.controller.gains.alpha);
  key += " limits " + exact(s.torque_limits);
  key += " ticks " + exact(s.control_period) + " " + std::to_string(s.periods());
  key += " trajectory " + t.type;
  if (t.type == "hold") {
    key += exact(t.hold_q);
  } else if (t.type == "waypoints" || t.type == "csv") {
    // The waypoints themselves (a csv file's rows as read: the file may change between runs).
    for (std::size_t i = 0; i < t.times.size(); ++i)
      key += exact(t.times[i]) + exact(t.waypoints[i]);
    if (t.velocities) {
      for (const Vector& v : *t.velocities) key += exact(v);
    }
  } else if (t.type == "cartesian_waypoints") {
    for (std::size_t i = 0; i < t.times.size(); ++i) {
      key += exact(t.times[i]) + exact_matrix(t.points[i]);
    }
    key += " " + t.tool_frame + exact(t.posture);
  } else if (t.type == "cartesian_circle") {
    key += exact(t.radius) + exact(t.period) + exact_matrix(t.center) + exact_matrix(t.normal) +
           exact(t.start_angle) + " " + t.tool_frame + exact(t.posture);
  } else {
    key += exact(t.radius) + exact(t.period) + exact(forearm_length(s.controller.model));
  }
  if (t.approach_duration > 0.0) key += " approach " + exact(t.approach_duration) + exact(s.q0);
  return key;
}

struct CacheEntry {
  std::shared_ptr<const analysis::TorqueCertificate> radii;  ///< without bounds
  std::shared_ptr<const analysis::TorqueCertificate> full;   ///< with bounds
};

std::mutex g_cache_mutex;
std::map<std::string, CacheEntry> g_cache;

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

bool has_torque_certificate(const Scenario& scenario) {
  return scenario.controller.gains.shaping == control::PotentialShaping::kSaturated;
}

std::shared_ptr<const analysis::TorqueCertificate> torque_certificate(const Scenario& scenario,
                                                                      bool bounds) {
  if (!has_torque_certificate(scenario)) {
    throw std::invalid_argument(
        "the unsaturated law (Proposition 1, K_I z) has no torque bound: its feedback grows with "
        "the error");
  }
  const std::shared_ptr<const model::RobotModel> model =
      make_robot_model(scenario.controller.model);
  const std::string key = key_of(scenario, *model);
  {
    const std::lock_guard<std::mutex> lock(g_cache_mutex);
    const auto it = g_cache.find(key);
    // A certificate with bounds has the radii too (the same decisions).
    if (it != g_cache.end() && it->second.full) return it->second.full;
    if (it != g_cache.end() && !bounds && it->second.radii) return it->second.radii;
  }
  // Computed outside the lock (seconds): two threads asking at once may both compute it; the
  // first stored is kept, and they are equal anyway.
  analysis::TorqueCertificateSettings settings;
  settings.alpha = scenario.controller.gains.alpha;
  settings.torque_limit = scenario.torque_limits;
  settings.control_period = scenario.control_period;
  settings.periods = scenario.periods();
  settings.bounds = bounds;
  const std::shared_ptr<const planning::Trajectory> trajectory = make_trajectory(scenario);
  auto certificate = std::make_shared<const analysis::TorqueCertificate>(
      analysis::certify_torque_limits(*model, *trajectory, global_region(*model), settings));
  const std::lock_guard<std::mutex> lock(g_cache_mutex);
  CacheEntry& entry = g_cache[key];
  auto& slot = bounds ? entry.full : entry.radii;
  if (!slot) slot = certificate;
  return slot;
}

CertificateRunSummary certificate_run_summary(const Scenario& scenario, double max_error) {
  CertificateRunSummary s;
  s.max_error = max_error;
  if (!has_torque_certificate(scenario)) {
    s.note = "the unsaturated law has no torque bound";
    return s;
  }
  try {
    const auto c = torque_certificate(scenario, false);
    s.tube_radius = c->tube_radius;
    // A radius of pi: every global bound holds, whatever the error.
    s.stayed_in_tube = c->tube_radius >= std::numbers::pi || max_error <= c->tube_radius;
    if (!c->tube_certified) s.note = "not even the trajectory itself keeps every torque bound";
  } catch (const std::exception& e) {
    s.note = std::string("the certificate could not be computed: ") + e.what();
  }
  return s;
}

std::string format_certificate_summary_yaml(const CertificateRunSummary& s) {
  std::string out = "certificate:\n";
  out += "  tube_radius_rad: " + (s.tube_radius ? common::format_number(*s.tube_radius) : "null") +
         "\n";
  out += "  max_error_rad: " + common::format_number(s.max_error) + "\n";
  out += "  stayed_in_tube: " + (s.stayed_in_tube ? yes_no(*s.stayed_in_tube) : "null") + "\n";
  if (!s.note.empty()) {
    std::string quoted = "\"";
    for (char ch : s.note) {
      if (ch == '"' || ch == '\\') quoted += '\\';
      quoted += ch;
    }
    out += "  note: " + quoted + "\"\n";
  }
  return out;
}

std::string format_certificate_table(const Scenario& scenario, const analysis::TorqueCertificate& c,
                                     double seconds) {
  std::string s;
  s += "torque certificate of the saturated law: |u_i| <= sup |dV/dq_i| + alpha_i + max_k "
       "|u_ff,i(t_k)|\n";
  s += "  controller model " + make_robot_model(scenario.controller.model)->name() +
       ", global region " +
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
  s += "  computed in " + fixed(seconds, "%.2f") + " s\n";
  return s;
}

std::string format_certificate_yaml(const Scenario& scenario,
                                    const analysis::TorqueCertificate& c) {
  std::string s;
  s += "# pera torque certificate of the saturated law (docs/torque_certificate.md):\n";
  s += "# |u_i| <= sup over the region of |dV/dq_i| + alpha_i + max over the ticks of "
       "|u_ff,i(t_k)|.\n";
  s += "scenario: \"" + scenario.name + "\"\n";
  s += "controller_model: \"" + make_robot_model(scenario.controller.model)->name() + "\"\n";
  s += "global_region:\n";
  s += "  lower_rad: " + yaml_list(c.global_lower) + "\n";
  s += "  upper_rad: " + yaml_list(c.global_upper) + "\n";
  s += "ticks: " + std::to_string(c.ticks) + "\n";
  s += "tube_radius_rad: " + common::format_number(c.tube_radius) + "\n";
  s += "tube_certified: " + yes_no(c.tube_certified) + "\n";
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

int certificate_command(const Scenario& scenario, const std::string& file, std::ostream& out,
                        std::ostream& err) {
  std::shared_ptr<const analysis::TorqueCertificate> c;
  const auto start = std::chrono::steady_clock::now();
  try {
    c = torque_certificate(scenario, true);
  } catch (const std::exception& e) {
    err << "pera: " << scenario.source << ": --certificate: " << e.what() << "\n";
    return kBadInput;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << format_certificate_table(scenario, *c, seconds);
  try {
    write_file_atomically(file, format_certificate_yaml(scenario, *c));
  } catch (const std::exception& e) {
    err << "pera: " << scenario.source << ": the certificate could not be written to " << file
        << " (" << e.what() << ")\n";
    return kOutputError;
  }
  out << "  certificate written to " << file << "\n";
  return kOk;
}

}  // namespace pera::app
