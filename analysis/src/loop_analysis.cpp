#include "pera/analysis/loop_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pera/analysis/joint_loop_stability.hpp"

namespace pera::analysis {
namespace {

// The inertia margin is searched on a grid of factors this many to a decade, from 1 outwards,
// then refined by bisection (in log f) to this relative width between a stable and an unstable
// factor.
constexpr int kFactorsPerDecade = 8;
constexpr double kFactorTolerance = 1e-3;

double stiffness(const control::PassivityGains& g, int i) {
  return g.shaping == control::PotentialShaping::kSaturated ? g.alpha(i) * g.beta(i) : g.k_i(i);
}

// Joint i's loop, everything but its inertia and delay.
JointLoop loop_of(const LoopAnalysisRequest& r, int i, bool with_friction) {
  JointLoop l;
  l.stiffness = stiffness(r.gains, i);
  l.k_c = r.gains.k_c(i);
  l.r_c = r.gains.r_c(i);
  l.period = r.period;
  l.viscous = with_friction && r.viscous.size() > 0 ? r.viscous(i) : 0.0;
  l.x_c_substeps = r.x_c_substeps.empty() ? 0 : r.x_c_substeps[static_cast<std::size_t>(i)];
  return l;
}

// kInertiaPoints inertias spaced geometrically over [lo, hi], ends included (one when equal).
std::vector<double> inertia_points(double lo, double hi) {
  if (!(hi > lo)) return {lo};
  std::vector<double> m(kInertiaPoints);
  for (int j = 0; j < kInertiaPoints; ++j) {
    m[static_cast<std::size_t>(j)] = lo * std::pow(hi / lo, j / double(kInertiaPoints - 1));
  }
  m.back() = hi;
  return m;
}

// The largest radius of loop `l` (delay set) over the inertias times `factor`.
double worst_radius(JointLoop l, const std::vector<double>& inertias, double factor) {
  double worst = 0.0;
  for (double m : inertias) {
    l.inertia = m * factor;
    worst = std::max(worst, sampled_loop_stability(l).spectral_radius);
  }
  return worst;
}

JointLoopRange range_of(JointLoop l, const std::vector<double>& inertias) {
  JointLoopRange r{inertias.front(), inertias.back(), INFINITY, 0.0};
  for (double m : inertias) {
    l.inertia = m;
    const double rho = sampled_loop_stability(l).spectral_radius;
    r.radius_min = std::min(r.radius_min, rho);
    r.radius_max = std::max(r.radius_max, rho);
  }
  return r;
}

std::optional<int> delay_margin(JointLoop l, const std::vector<double>& inertias) {
  std::optional<int> margin;
  for (int d = 0; d <= kMaxAnalysedDelayTicks; ++d) {
    l.delay_ticks = d;
    if (worst_radius(l, inertias, 1.0) >= 1.0) break;
    margin = d;
  }
  return margin;
}

// The furthest factor from 1 towards `bound` (1/100 or 100) with the loop stable all the way:
// a grid from 1 outwards to the first unstable factor, then bisection between it and the last
// stable one. The loop is stable at 1 (the caller's check).
double factor_limit(const JointLoop& l, const std::vector<double>& inertias, double bound) {
  const double step = std::log(bound) / (2.0 * kFactorsPerDecade);  // log f per grid point
  double stable = 0.0;                                              // log f
  for (int j = 1; j <= 2 * kFactorsPerDecade; ++j) {
    const double unstable = j * step;
    if (worst_radius(l, inertias, std::exp(unstable)) < 1.0) {
      stable = unstable;
      continue;
    }
    double lo = stable, hi = unstable;
    while (std::abs(hi - lo) > kFactorTolerance) {
      const double mid = 0.5 * (lo + hi);
      (worst_radius(l, inertias, std::exp(mid)) < 1.0 ? lo : hi) = mid;
    }
    return std::exp(lo);
  }
  return bound;
}

// M_ii along the trajectory, for each joint: [min, max].
void inertia_range(const model::RobotModel& model, const planning::Trajectory& trajectory,
                   double duration, int samples, Vector& lo, Vector& hi) {
  const int n = model.dof();
  lo = Vector::Constant(n, INFINITY);
  hi = Vector::Zero(n);
  for (int s = 0; s < samples; ++s) {
    const Matrix m = model.mass_matrix(trajectory.sample(duration * s / (samples - 1)).q);
    for (int i = 0; i < n; ++i) {
      lo(i) = std::min(lo(i), m(i, i));
      hi(i) = std::max(hi(i), m(i, i));
    }
  }
}

void check(const model::RobotModel& controller_model, const model::RobotModel& plant_model,
           const planning::Trajectory& trajectory, const LoopAnalysisRequest& r) {
  const int n = controller_model.dof();
  const control::PassivityGains& g = r.gains;
  const bool saturated = g.shaping == control::PotentialShaping::kSaturated;
  const bool gains_ok =
      (saturated ? g.alpha.size() == n && g.beta.size() == n : g.k_i.size() == n) &&
      g.k_c.size() == n && g.r_c.size() == n;
  if (plant_model.dof() != n || trajectory.dof() != n || !gains_ok ||
      (r.viscous.size() != 0 && r.viscous.size() != n) ||
      (!r.x_c_substeps.empty() && static_cast<int>(r.x_c_substeps.size()) != n) || r.samples < 2 ||
      !(r.duration >= 0.0 && std::isfinite(r.duration)) || r.delay_ticks < 0 ||
      r.delay_ticks > kMaxAnalysedDelayTicks) {
    throw std::invalid_argument("loop analysis: bad sizes, samples, duration or delay");
  }
}

}  // namespace

LoopAnalysis analyse_loops(const model::RobotModel& controller_model,
                           const model::RobotModel& plant_model,
                           const planning::Trajectory& trajectory, const LoopAnalysisRequest& r) {
  check(controller_model, plant_model, trajectory, r);
  const int n = controller_model.dof();
  Vector model_lo, model_hi, plant_lo, plant_hi;
  inertia_range(controller_model, trajectory, r.duration, r.samples, model_lo, model_hi);
  inertia_range(plant_model, trajectory, r.duration, r.samples, plant_lo, plant_hi);
  LoopAnalysis out;
  for (int i = 0; i < n; ++i) {
    JointLoop model_loop = loop_of(r, i, /*with_friction=*/false);
    model_loop.delay_ticks = r.delay_ticks;
    out.model.push_back(range_of(model_loop, inertia_points(model_lo(i), model_hi(i))));
    JointLoop plant_loop = loop_of(r, i, /*with_friction=*/true);
    const std::vector<double> inertias = inertia_points(plant_lo(i), plant_hi(i));
    out.delay_margin_ticks.push_back(delay_margin(plant_loop, inertias));
    plant_loop.delay_ticks = r.delay_ticks;
    out.plant.push_back(range_of(plant_loop, inertias));
    if (out.plant.back().radius_max < 1.0) {
      out.inertia_factor_low.push_back(
          factor_limit(plant_loop, inertias, 1.0 / kInertiaFactorBound));
      out.inertia_factor_high.push_back(factor_limit(plant_loop, inertias, kInertiaFactorBound));
    } else {
      out.inertia_factor_low.emplace_back();
      out.inertia_factor_high.emplace_back();
    }
  }
  return out;
}

}  // namespace pera::analysis
