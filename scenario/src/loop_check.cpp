#include "pera/scenario/loop_check.hpp"

#include <algorithm>
#include <exception>
#include <string>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/scenario/scenario_setup.hpp"

namespace pera::scenario {

std::optional<analysis::LoopAnalysis> loop_analysis(const Setup& setup) {
  const Scenario& s = setup.scenario();
  if (s.controller.is_baseline()) return std::nullopt;
  // A model plant's model is the Setup's; a Bullet plant simulates its URDF (masses changed by
  // the loader), whose model is built here.
  const std::shared_ptr<const model::RobotModel> plant =
      setup.plant_model() ? setup.plant_model() : make_robot_model(s.plant.model);
  analysis::LoopAnalysisRequest r;
  r.gains = s.controller.gains;
  r.period = s.control_period;
  r.duration = s.duration;
  r.delay_ticks = std::min(s.plant.sensors.delay_ticks, analysis::kMaxAnalysedDelayTicks);
  if (s.plant.kind == PlantKind::kBullet) r.viscous = s.plant.friction.viscous;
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

}  // namespace pera::scenario
