#include "pera/app/run_setup.hpp"

#include "pera/app/certificate_report.hpp"

namespace pera::app {

sim::RunSettings run_settings(const Scenario& scenario) {
  sim::RunSettings settings;
  settings.control_period = scenario.control_period;
  settings.periods = scenario.periods();
  settings.settle_time = scenario.settle_time;
  settings.decimation = scenario.output.decimation;
  settings.torque_limits = scenario.torque_limits;
  settings.lyapunov = scenario.output.lyapunov;
  return settings;
}

sim::Result run_scenario(const Setup& setup, RunParts& parts, const sim::RunSettings& settings) {
  const Scenario& scenario = setup.scenario();
  sim::Result r = sim::simulate(*parts.plant, *parts.controller, *setup.trajectory(), scenario.q0,
                                scenario.q_dot0, settings);
  r.scenario_name = scenario.name;
  r.limit_contacts = parts.plant->limit_contacts();
  r.certificate = certificate_run_summary(setup, r.metrics.max_measured_error);
  return r;
}

sim::Result run_scenario(const Setup& setup) {
  RunParts parts = setup.make_parts();
  return run_scenario(setup, parts, run_settings(setup.scenario()));
}

sim::Result run_scenario(const Scenario& scenario) { return run_scenario(*compile(scenario)); }

}  // namespace pera::app
