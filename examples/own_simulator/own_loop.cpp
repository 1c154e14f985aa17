// A scenario's controller driving a loop that is not the bench's: the scenario is loaded and
// compiled once (pera::scenario), its controller and desired trajectory tracked on the robot
// model integrated here by RK4. The bench's own plant of the same Setup (Setup::make_parts)
// runs the same loop beside it, as a second method: the two integrators must agree.
//
//   own_loop SCENARIO [KEY=VALUE ...]    (the overrides of pera run --set)
//
// Prints the largest |q - q_d| after the scenario's settle time for each loop and their largest
// difference in q; exit 0, or 1 with a one-line error for a bad scenario.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "pera/model/equations_of_motion.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/setup.hpp"

namespace {

struct State {
  pera::Vector q, v;
};

// q_ddot = M(q)^-1 (u - C(q, v) v - dV/dq(q)): the model's equations of motion.
pera::Vector acceleration(const pera::model::EquationsOfMotion& eom, const pera::Vector& q,
                          const pera::Vector& v, const pera::Vector& u) {
  pera::Matrix m;
  pera::Vector n;
  eom.evaluate(q, v, m, n);
  return m.ldlt().solve(u - n);
}

// One RK4 step of length h with the torque u held.
State rk4(const pera::model::EquationsOfMotion& eom, const State& s, const pera::Vector& u,
          double h) {
  const pera::Vector a1 = acceleration(eom, s.q, s.v, u);
  const pera::Vector q2 = s.q + 0.5 * h * s.v, v2 = s.v + 0.5 * h * a1;
  const pera::Vector a2 = acceleration(eom, q2, v2, u);
  const pera::Vector q3 = s.q + 0.5 * h * v2, v3 = s.v + 0.5 * h * a2;
  const pera::Vector a3 = acceleration(eom, q3, v3, u);
  const pera::Vector q4 = s.q + h * v3, v4 = s.v + h * a3;
  const pera::Vector a4 = acceleration(eom, q4, v4, u);
  return {s.q + h / 6.0 * (s.v + 2.0 * v2 + 2.0 * v3 + v4),
          s.v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: own_loop SCENARIO [KEY=VALUE ...]\n");
    return 1;
  }
  std::vector<pera::scenario::Override> overrides;
  for (int i = 2; i < argc; ++i) overrides.push_back({argv[i]});
  std::shared_ptr<const pera::scenario::Setup> setup;
  try {
    setup = pera::scenario::load_setup(argv[1], overrides);
  } catch (const std::exception& e) {  // ScenarioError: file:line:col, the key, what is wrong
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const pera::scenario::Scenario& s = setup->scenario();
  if (!setup->plant_model()) {
    std::fprintf(stderr, "%s: this loop integrates a model plant (plant.type: model)\n", argv[1]);
    return 1;
  }
  // Our simulator: the plant's model, RK4 at a tenth of the control period.
  const pera::model::EquationsOfMotion eom(setup->plant_model());
  State own{s.q0, s.q_dot0};
  constexpr int kSubsteps = 10;
  const double h = s.control_period;

  // Per-run state from the Setup: one controller for our loop, the bench's plant and a second
  // controller for the loop beside it.
  auto ours = setup->make_controller();
  pera::scenario::RunParts bench = setup->make_parts();
  bench.plant->reset(s.q0, s.q_dot0);
  const pera::planning::Trajectory& desired = *setup->trajectory();

  double own_error = 0.0, bench_error = 0.0, difference = 0.0;
  for (long k = 0; k <= s.periods(); ++k) {
    const double t = static_cast<double>(k) * h;
    const pera::Vector q_d = desired.sample(t).q;
    if (t >= s.settle_time) {
      own_error = std::max(own_error, (own.q - q_d).cwiseAbs().maxCoeff());
      bench_error = std::max(bench_error, (bench.plant->positions() - q_d).cwiseAbs().maxCoeff());
    }
    difference = std::max(difference, (own.q - bench.plant->positions()).cwiseAbs().maxCoeff());
    if (k == s.periods()) break;
    // The controller reads angles only; its torque is already clamped to the limits.
    const pera::Vector torque = ours->update(t, own.q).torque;
    for (int i = 0; i < kSubsteps; ++i) own = rk4(eom, own, torque, h / kSubsteps);
    bench.plant->step(bench.controller->update(t, bench.plant->measured_positions()).torque, h);
  }
  std::printf("joints:");
  for (const std::string& name : setup->joint_names()) std::printf(" %s", name.c_str());
  std::printf("\nmax_error_after_settle_rad: %.9g\n", own_error);
  std::printf("bench_plant_max_error_after_settle_rad: %.9g\n", bench_error);
  std::printf("max_difference_to_bench_plant_rad: %.6g\n", difference);
  return std::isfinite(own_error) ? 0 : 1;
}
