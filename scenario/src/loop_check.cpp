#include "pera/scenario/loop_check.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/scenario/scenario_setup.hpp"

namespace pera::scenario {

namespace {

// A model plant's model is the Setup's; a physics engine (Bullet, MuJoCo) simulates its URDF
// (masses changed by the loader), whose model is built here.
std::shared_ptr<const model::RobotModel> plant_of(const Setup& setup) {
  return setup.plant_model() ? setup.plant_model() : make_robot_model(setup.scenario().plant.model);
}

Vector viscous_of(const Scenario& s) {
  return is_physics_engine(s.plant.kind) ? s.plant.friction.viscous : Vector();
}

}  // namespace

std::optional<analysis::CoupledLoop> coupled_loop(const Setup& setup, const std::atomic<bool>* stop,
                                                  const analysis::CoupledLoopProgress& progress) {
  const Scenario& s = setup.scenario();
  if (s.controller.is_baseline()) return std::nullopt;
  analysis::CoupledLoopRequest r;
  r.gains = s.controller.gains;
  r.x_c0 = s.controller.x_c0.size() ? s.controller.x_c0 : Vector(Vector::Zero(s.dof()));
  r.q0 = s.q0;
  r.q_dot0 = s.q_dot0;
  r.period = s.control_period;
  r.duration = s.duration;
  r.settle_time = s.settle_time;
  r.plant_substep = is_physics_engine(s.plant.kind) ? s.plant.bullet.physics_step : s.plant.substep;
  r.viscous = viscous_of(s);
  // Beyond the analysed delay the figure would be another loop's than the plant's: none.
  if (s.plant.sensors.delay_ticks > analysis::kMaxAnalysedDelayTicks) {
    throw std::invalid_argument("a sensor delay beyond " +
                                std::to_string(analysis::kMaxAnalysedDelayTicks) +
                                " ticks is not analysed");
  }
  r.delay_ticks = s.plant.sensors.delay_ticks;
  r.stop = stop;
  r.progress = progress;
  const TrajectoryKind kind = s.trajectory.kind;
  if (kind == TrajectoryKind::kCircle || kind == TrajectoryKind::kCartesianCircle) {
    r.window = analysis::CoupledWindow::kPeriod;
    r.trajectory_period = s.trajectory.period;
  } else if (kind == TrajectoryKind::kHold) {
    r.window = analysis::CoupledWindow::kFixedPoint;
  }
  return analysis::coupled_loop(setup.controller_model(), plant_of(setup), setup.trajectory(), r);
}

std::optional<analysis::LoopAnalysis> loop_analysis(const Setup& setup) {
  const Scenario& s = setup.scenario();
  if (s.controller.is_baseline()) return std::nullopt;
  const std::shared_ptr<const model::RobotModel> plant = plant_of(setup);
  analysis::LoopAnalysisRequest r;
  r.gains = s.controller.gains;
  r.period = s.control_period;
  r.duration = s.duration;
  r.delay_ticks = std::min(s.plant.sensors.delay_ticks, analysis::kMaxAnalysedDelayTicks);
  r.viscous = viscous_of(s);
  // The controller's own x_c integration: its RK4 substeps, or its implicit path (taken exact).
  const auto controller = setup.make_controller();
  if (const auto* law = dynamic_cast<const control::PassivityController*>(controller.get())) {
    for (int i = 0; i < law->dof(); ++i) {
      r.x_c_substeps.push_back(law->x_c_substeps(i, s.control_period));
    }
  }
  return analysis::analyse_loops(*setup.controller_model(), *plant, *setup.trajectory(), r);
}

sim::LoopRunSummary loop_run_summary(const Setup& setup) {
  sim::LoopRunSummary out;
  std::optional<analysis::LoopAnalysis> a;
  try {
    a = loop_analysis(setup);
  } catch (const std::exception& e) {
    out.note = std::string("not analysed: ") + e.what();
    return out;
  }
  if (!a) {
    out.note = "not analysed: a baseline's loop is not the paper's law";
    return out;
  }
  const int n = static_cast<int>(a->model.size());
  out.model_radius_max.resize(n);
  out.model_radius_min.resize(n);
  out.plant_radius_max.resize(n);
  out.plant_radius_min.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(i);
    out.model_radius_max(i) = a->model[j].radius_max;
    out.model_radius_min(i) = a->model[j].radius_min;
    out.plant_radius_max(i) = a->plant[j].radius_max;
    out.plant_radius_min(i) = a->plant[j].radius_min;
  }
  out.delay_margin_ticks = a->delay_margin_ticks;
  out.inertia_factor_low = a->inertia_factor_low;
  out.inertia_factor_high = a->inertia_factor_high;
  return out;
}

sim::CoupledRunSummary coupled_run_summary(const Setup& setup, const std::atomic<bool>* stop,
                                           const analysis::CoupledLoopProgress& progress) {
  sim::CoupledRunSummary out;
  out.requested = setup.scenario().coupled_loop;
  if (!out.requested) {
    out.note = "not computed: metrics.coupled_loop is false";
    return out;
  }
  std::optional<analysis::CoupledLoop> c;
  try {
    c = coupled_loop(setup, stop, progress);
  } catch (const std::exception& e) {
    out.note = std::string("not analysed: ") + e.what();
    return out;
  }
  if (!c) {
    out.note = "not analysed: a baseline's loop is not the paper's law";
    return out;
  }
  if (c->interrupted) {
    out.interrupted = true;
    out.note = "not computed: interrupted";
    return out;
  }
  out.growth_per_tick = c->rho;
  out.ticks = c->ticks;
  out.delay_ticks = c->delay_ticks;
  if (setup.scenario().trajectory.kind == TrajectoryKind::kHold) out.at_rest = c->hold_at_rest;
  switch (c->window) {
    case analysis::CoupledWindow::kPeriod:
      out.window = "period";
      break;
    case analysis::CoupledWindow::kFixedPoint:
      out.window = "fixed_point";
      break;
    case analysis::CoupledWindow::kAfterSettle:
      out.window = "after_settle";
      break;
  }
  return out;
}

}  // namespace pera::scenario
