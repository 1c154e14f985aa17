#include "pera/scenario/run_setup.hpp"

#include "pera/scenario/loop_check.hpp"

#include <exception>
#include <numbers>
#include <optional>
#include <string>

namespace pera::scenario {

sim::RunSettings run_settings(const Scenario& scenario) {
  sim::RunSettings settings;
  settings.control_period = scenario.control_period;
  settings.periods = scenario.periods();
  settings.settle_time = scenario.settle_time;
  settings.decimation = scenario.output.decimation;
  settings.torque_limits = scenario.torque_limits;
  settings.lyapunov = scenario.output.lyapunov;
  settings.columns = scenario.output.columns;
  const TrajectoryKind kind = scenario.trajectory.kind;
  if (kind == TrajectoryKind::kCircle || kind == TrajectoryKind::kCartesianCircle) {
    settings.trajectory_frequency = 1.0 / scenario.trajectory.period;
  }
  return settings;
}

sim::Result run_scenario(const Setup& setup, RunParts& parts, const sim::RunSettings& settings,
                         const CertificateProgress& progress,
                         const analysis::CoupledLoopProgress& coupled_progress) {
  const Scenario& scenario = setup.scenario();
  // The certificate beside the loop (certificate_task.hpp): it needs nothing of the run.
  std::optional<CertificateTask> task;
  if (scenario.certificate != CertificateMode::kOff && setup.has_certificate()) {
    task.emplace(setup, scenario.certificate == CertificateMode::kFull);
  }
  sim::Result r = sim::simulate(*parts.plant, *parts.controller, *setup.trajectory(), scenario.q0,
                                scenario.q_dot0, settings);
  r.scenario_name = scenario.name;
  r.limit_contacts = parts.plant->limit_contacts();
  r.loop = loop_run_summary(setup);
  if (r.status.interrupted && scenario.coupled_loop) {
    r.loop->coupled.requested = true;
    r.loop->coupled.note = "not computed: interrupted";
  } else {
    // Beside the certificate's thread, if it is still at work.
    r.loop->coupled = coupled_run_summary(setup, settings.stop, coupled_progress);
  }
  // The certificate reads the loop's stop flag too: a stop during it ends the run as a stop
  // during the loop would (status interrupted, the recording kept), not with a certificate
  // made up of a cut-short search, and not after minutes of it. A loop stopped by the flag
  // cancels it at once (its note: not computed, interrupted).
  if (task && (r.status.interrupted || r.loop->coupled.interrupted)) {
    // A stopped loop does not wait for its certificate: whatever it reached, it is dropped.
    task->cancel();
    sim::CertificateRunSummary s;
    s.max_error = r.metrics.max_measured_error;
    s.interrupted = true;
    s.note = "not computed: interrupted";
    r.certificate = s;
  } else {
    r.certificate = certificate_run_summary(setup, r.metrics.max_measured_error, settings.stop,
                                            task ? &*task : nullptr, progress);
  }
  const bool stopped_after_loop = r.loop->coupled.interrupted || r.certificate->interrupted;
  if (stopped_after_loop && r.status.completed) {
    // Every tick ran: interrupted at the last one, and the recording is whole.
    r.status.completed = false;
    r.status.interrupted = true;
    r.status.interrupted_after_loop = true;
    r.status.after_loop_stage =
        r.loop->coupled.interrupted ? "the coupled loop" : "the torque certificate";
    r.status.message = "interrupted in " + r.status.after_loop_stage + ", after the loop";
    r.status.failure_time = r.metrics.simulated_time;
  }
  return r;
}

sim::Result run_scenario(const Setup& setup) {
  RunParts parts = setup.make_parts();
  return run_scenario(setup, parts, run_settings(setup.scenario()));
}

sim::Result run_scenario(const Scenario& scenario) { return run_scenario(*compile(scenario)); }

sim::CertificateRunSummary certificate_run_summary(const Setup& setup, double max_error,
                                                   const std::atomic<bool>* stop,
                                                   CertificateTask* task,
                                                   const CertificateProgress& progress) {
  sim::CertificateRunSummary s;
  s.max_error = max_error;
  if (!setup.has_certificate()) {
    s.note = "the unsaturated law has no torque bound";
    return s;
  }
  const CertificateMode mode = setup.scenario().certificate;
  if (mode == CertificateMode::kOff) {
    s.note = "not computed: metrics.certificate is off";
    return s;
  }
  try {
    std::optional<CertificateTask> own;
    if (task == nullptr) task = &own.emplace(setup, mode == CertificateMode::kFull);
    const auto c = task->wait(stop, progress);
    if (c->interrupted) {
      s.interrupted = true;
      s.note = "not computed: interrupted";
      return s;
    }
    s.tube_radius = c->tube_radius;
    // A radius of pi: every global bound holds, whatever the error.
    s.stayed_in_tube = c->tube_radius >= std::numbers::pi || max_error <= c->tube_radius;
    if (!c->exact) {
      s.exact = false;
      s.note =
          "budget reached (budget.certificate_boxes): the radius is proved but may be "
          "smaller than the largest";
    }
    if (!c->tube_certified) {
      s.note = (s.note.empty() ? "" : s.note + "; ") +
               "not even the trajectory itself keeps every torque bound";
    }
  } catch (const std::exception& e) {
    s.note = std::string("the certificate could not be computed: ") + e.what();
  }
  return s;
}

}  // namespace pera::scenario
