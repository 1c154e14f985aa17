#include "pera/analysis/torque_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pera/analysis/box_budget.hpp"
#include "pera/analysis/trajectory_tube.hpp"
#include "pera/control/port_hamiltonian.hpp"

namespace pera::analysis {

namespace {

void require_positive(const Vector& v, int n, const char* name) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("torque certificate: ") + name + " needs " +
                                std::to_string(n) + " entries, got " + std::to_string(v.size()));
  }
  if (!(v.array() > 0.0).all() || !v.allFinite()) {
    throw std::invalid_argument(std::string("torque certificate: ") + name +
                                " must be positive and finite");
  }
}

bool stop_requested(const TorqueCertificateSettings& s) {
  return s.stop != nullptr && s.stop->load(std::memory_order_relaxed);
}

// The steps of the radius's bisection on [0, pi] to `resolution` (the loop of largest_radius):
// the searches it plans for, before it runs.
long bisection_steps(double resolution) {
  long steps = 0;
  for (double lo = 0.0, hi = std::numbers::pi; hi - lo > resolution; hi = 0.5 * (lo + hi)) {
    ++steps;
  }
  return steps;
}

// One decision within its share of the budget, charged to it. `exact` cleared when the share
// ran out first.
BoundDecision decide(const model::RobotModel& model, int joint, const JointRegion& region,
                     double threshold, const TorqueCertificateSettings& s, BoxBudget& budget,
                     bool& exact) {
  GravityTorqueBoundOptions options;
  options.max_boxes = budget.share();
  options.stop = s.stop;
  options.progress = s.progress;
  long boxes = 0;
  const BoundDecision d =
      decide_gravity_torque_bound(model, joint, region, threshold, options, &boxes);
  budget.charge(boxes);
  if (d == BoundDecision::kBudgetReached) exact = false;
  return d;
}

// One sup within its share of the budget, charged to it.
GravityTorqueBound bound(const model::RobotModel& model, int joint, const JointRegion& region,
                         const TorqueCertificateSettings& s, BoxBudget& budget, bool& exact) {
  GravityTorqueBoundOptions options;
  options.tolerance = s.tolerance;
  options.max_boxes = budget.share();
  options.stop = s.stop;
  options.progress = s.progress;
  GravityTorqueBound b = gravity_torque_bound(model, joint, region, options);
  budget.charge(b.boxes);
  if (!b.converged && !b.stopped) exact = false;
  return b;
}

// The largest radius in [0, pi] whose tube keeps joint i's gravity torque within `threshold`,
// to `resolution` from below; negative when not even radius 0 does. `stopped` set: the stop
// flag ended a decision, and the radius is no result. Plans 1 + bisection_steps searches.
double largest_radius(const model::RobotModel& model, int joint, const TrajectoryTube& tube,
                      double threshold, const TorqueCertificateSettings& s, BoxBudget& budget,
                      bool& exact, bool& stopped) {
  auto certified = [&](double radius) {
    const BoundDecision d = decide(model, joint, tube.region(radius), threshold, s, budget, exact);
    if (d == BoundDecision::kStopped) stopped = true;
    // Undecided or out of budget counts as not certified: the radius stays a lower bound.
    return d == BoundDecision::kBelow;
  };
  const long steps = bisection_steps(s.radius_resolution);
  if (threshold < 0.0) {
    budget.cancel(1 + steps);
    return -1.0;
  }
  if (!certified(0.0)) {
    budget.cancel(steps);
    return -1.0;
  }
  // The tube of radius pi holds every configuration (V is 2 pi-periodic): it certifies only if
  // the global bound would, which the caller has found it does not, so hi = pi fails.
  double lo = 0.0, hi = std::numbers::pi;
  while (hi - lo > s.radius_resolution && !stopped) {
    const double mid = 0.5 * (lo + hi);
    (certified(mid) ? lo : hi) = mid;
  }
  return lo;
}

// What a stopped certificate returns: no figures, only the mark (the header's promise).
TorqueCertificate interrupted_certificate(const JointBox& global_region, long ticks) {
  TorqueCertificate c;
  c.global_lower = global_region.lower();
  c.global_upper = global_region.upper();
  c.ticks = ticks;
  c.interrupted = true;
  return c;
}

}  // namespace

TorqueCertificate certify_torque_limits(const model::RobotModel& model,
                                        const planning::Trajectory& trajectory,
                                        const JointBox& global_region,
                                        const TorqueCertificateSettings& s) {
  const int n = model.dof();
  require_positive(s.alpha, n, "alpha");
  require_positive(s.torque_limit, n, "torque_limit");
  if (trajectory.dof() != n || global_region.dof() != n) {
    throw std::invalid_argument("torque certificate: the trajectory and the region need " +
                                std::to_string(n) + " joints");
  }
  if (!(s.control_period > 0.0) || !std::isfinite(s.control_period) || s.periods < 0) {
    throw std::invalid_argument(
        "torque certificate: needs a positive control period and periods >= 0");
  }
  if (!(s.tolerance > 0.0) || !(s.radius_resolution > 0.0) || s.max_boxes < 1) {
    throw std::invalid_argument(
        "torque certificate: tolerance, resolution and box budget must be positive");
  }
  if (s.box_budget < kMinCertificateBoxes) {
    throw std::invalid_argument("torque certificate: a box budget of at least " +
                                std::to_string(kMinCertificateBoxes) + " is needed");
  }

  TorqueCertificate c;
  c.joints.resize(static_cast<std::size_t>(n));
  c.global_lower = global_region.lower();
  c.global_upper = global_region.upper();
  c.ticks = s.periods + 1;

  // The feedforward at every tick, as the law evaluates it (a few microseconds a tick: the
  // flag is read at each).
  for (long k = 0; k <= s.periods; ++k) {
    if (stop_requested(s)) return interrupted_certificate(global_region, c.ticks);
    const double t = static_cast<double>(k) * s.control_period;
    const planning::TrajectorySample d = trajectory.sample(t);
    const Vector u = control::feedforward_torque(model, d.q, d.q_dot, d.q_ddot);
    for (int i = 0; i < n; ++i) {
      JointTorqueCertificate& j = c.joints[static_cast<std::size_t>(i)];
      if (std::abs(u(i)) > j.feedforward || k == 0) {
        j.feedforward = std::abs(u(i));
        j.feedforward_time = t;
      }
    }
  }

  // The searches planned: per joint the global decision, its sup with the bounds, radius 0 and
  // the bisection; with the bounds, each joint's sup at the certificate's radius.
  const long per_joint = 2 + (s.bounds ? 1 : 0) + bisection_steps(s.radius_resolution);
  BoxBudget budget(s.box_budget, s.max_boxes, n * per_joint + (s.bounds ? n : 0));
  c.box_budget = s.box_budget;
  bool stopped = false;
  const TrajectoryTube tube(trajectory, s.control_period, s.periods);
  c.tube_radius = std::numbers::pi;
  c.tube_certified = true;
  for (int i = 0; i < n; ++i) {
    JointTorqueCertificate& j = c.joints[static_cast<std::size_t>(i)];
    j.limit = s.torque_limit(i);
    j.alpha = s.alpha(i);
    // What the gravity torque may use of the limit.
    const double threshold = j.limit - j.alpha - j.feedforward;
    BoundDecision global = BoundDecision::kAbove;
    if (threshold >= 0.0) {
      global = decide(model, i, global_region, threshold, s, budget, j.exact);
    } else {
      budget.cancel(1);
    }
    if (global == BoundDecision::kStopped) return interrupted_certificate(global_region, c.ticks);
    j.global_certified = global == BoundDecision::kBelow;
    if (s.bounds) {
      GravityTorqueBound b = bound(model, i, global_region, s, budget, j.exact);
      if (b.stopped) return interrupted_certificate(global_region, c.ticks);
      // Either proof certifies; a proved threshold is a bound as good as the search's.
      if (b.upper <= threshold) j.global_certified = true;
      if (j.global_certified) b.upper = std::min(b.upper, threshold);
      j.global_bound = b.upper + j.alpha + j.feedforward;
      j.global_gravity = std::move(b);
    }
    if (j.global_certified) {
      j.tube_radius = std::numbers::pi;
      j.tube_certified = true;
      budget.cancel(per_joint - 1 - (s.bounds ? 1 : 0));  // no radius to search for
    } else {
      const double r = largest_radius(model, i, tube, threshold, s, budget, j.exact, stopped);
      if (stopped) return interrupted_certificate(global_region, c.ticks);
      j.tube_certified = r >= 0.0;
      j.tube_radius = std::max(r, 0.0);
    }
    c.tube_radius = std::min(c.tube_radius, j.tube_radius);
    c.tube_certified = c.tube_certified && j.tube_certified;
  }
  if (s.bounds) {
    // Every joint's bound at the certificate's radius.
    for (int i = 0; i < n; ++i) {
      JointTorqueCertificate& j = c.joints[static_cast<std::size_t>(i)];
      if (c.tube_radius >= std::numbers::pi) {
        j.tube_gravity = *j.global_gravity;
        budget.cancel(1);
      } else {
        j.tube_gravity = bound(model, i, tube.region(c.tube_radius), s, budget, j.exact);
      }
      if (j.tube_gravity->stopped) return interrupted_certificate(global_region, c.ticks);
      j.tube_bound = j.tube_gravity->upper + j.alpha + j.feedforward;
    }
  }
  c.boxes = budget.spent();
  for (const JointTorqueCertificate& j : c.joints) c.exact = c.exact && j.exact;
  return c;
}

}  // namespace pera::analysis
