#include "pera/analysis/starting_gains.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/control/port_hamiltonian.hpp"

namespace pera::analysis {

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// The critically damped design for stiffness reference inertia m and bandwidth w.
struct Design {
  double k, k_c, r_c;
};
Design design(double m, double w) {
  const double k = 3.0 * m * w * w;
  return {k, k / 8.0, 8.0 * w / (3.0 * k)};
}

double radius_at(const Design& g, double m, double h) {
  JointLoop l;
  l.stiffness = g.k;
  l.inertia = m;
  l.k_c = g.k_c;
  l.r_c = g.r_c;
  l.period = h;
  return sampled_loop_stability(l).spectral_radius;
}

}  // namespace

double default_bandwidth(double period) { return 0.05 / period; }

Vector beta_keeping_stiffness(const StartingGains& design, const Vector& alpha) {
  return design.gains.alpha.cwiseProduct(design.gains.beta).cwiseQuotient(alpha);
}

TrajectoryLoads trajectory_loads(const model::RobotModel& model,
                                 const planning::Trajectory& trajectory, double duration,
                                 int samples) {
  const int n = model.dof();
  if (trajectory.dof() != n || samples < 2 || !(duration >= 0.0 && std::isfinite(duration))) {
    throw std::invalid_argument("trajectory loads: bad sizes, samples or duration");
  }
  TrajectoryLoads out;
  out.inertia_min = Vector::Constant(n, INFINITY);
  out.inertia_max = Vector::Zero(n);
  out.gravity_max = Vector::Zero(n);
  out.feedforward_max = Vector::Zero(n);
  for (int s = 0; s < samples; ++s) {
    const double t = duration * s / (samples - 1);
    const planning::TrajectorySample d = trajectory.sample(t);
    const Matrix m = model.mass_matrix(d.q);
    const Vector g = model.potential_gradient(d.q);
    const Vector ff = control::feedforward_torque(model, d.q, d.q_dot, d.q_ddot);
    for (int i = 0; i < n; ++i) {
      out.inertia_min(i) = std::min(out.inertia_min(i), m(i, i));
      out.inertia_max(i) = std::max(out.inertia_max(i), m(i, i));
      out.gravity_max(i) = std::max(out.gravity_max(i), std::abs(g(i)));
      out.feedforward_max(i) = std::max(out.feedforward_max(i), std::abs(ff(i)));
    }
  }
  return out;
}

StartingGains starting_gains(const model::RobotModel& model, const planning::Trajectory& trajectory,
                             const StartingGainsRequest& r) {
  const int n = model.dof();
  if (trajectory.dof() != n || r.torque_limits.size() != n) {
    throw std::invalid_argument("starting gains: the model, trajectory and limits differ in size");
  }
  if (!(r.period > 0.0 && std::isfinite(r.period)) || !(r.torque_limits.array() > 0.0).all()) {
    throw std::invalid_argument("starting gains: period and limits must be positive");
  }
  StartingGains out;
  out.loads = trajectory_loads(model, trajectory, r.duration, r.samples);
  const TrajectoryLoads& loads = out.loads;
  const double w0 = r.bandwidth > 0.0 ? r.bandwidth : default_bandwidth(r.period);
  control::PassivityGains& gains = out.gains;
  gains.shaping = control::PotentialShaping::kSaturated;
  gains.alpha = gains.beta = gains.k_c = gains.r_c = Vector(n);
  out.bandwidth = out.spectral_radius = Vector(n);
  for (int i = 0; i < n; ++i) {
    const double headroom = r.torque_limits(i) - loads.gravity_max(i) - loads.feedforward_max(i);
    if (!(headroom > 0.0)) {
      throw std::invalid_argument(
          "joint " + std::to_string(i + 1) + " has no torque left for feedback: along the " +
          "trajectory its gravity (up to " + number(loads.gravity_max(i)) +
          " N m) and feedforward (up to " + number(loads.feedforward_max(i)) +
          " N m) reach its limit of " + number(r.torque_limits(i)) +
          " N m; slow the trajectory down or move it");
    }
    // Halve the bandwidth until the sampled loop is stable at both ends of M_ii (the design is
    // continuous-time; 60 halvings take any bandwidth below any period's reach).
    double w = w0;
    Design g = design(loads.inertia_max(i), w);
    double rho = 0.0;
    for (int halvings = 0;; ++halvings) {
      g = design(loads.inertia_max(i), w);
      rho = std::max(radius_at(g, loads.inertia_min(i), r.period),
                     radius_at(g, loads.inertia_max(i), r.period));
      if (rho < 1.0 || halvings == 60) break;
      w /= 2.0;
    }
    gains.alpha(i) = headroom / 2.0;
    gains.beta(i) = g.k / gains.alpha(i);
    gains.k_c(i) = g.k_c;
    gains.r_c(i) = g.r_c;
    out.bandwidth(i) = w;
    out.spectral_radius(i) = rho;
  }
  return out;
}

}  // namespace pera::analysis
