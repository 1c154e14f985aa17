// Running a compiled scenario: the closed loop (pera/sim/runner.hpp) on a Setup's parts, with
// the loop settings the scenario asks for and the certificate's summary of the run.
#pragma once

#include <atomic>

#include "pera/analysis/coupled_loop.hpp"
#include "pera/scenario/certificate_task.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/scenario/setup.hpp"
#include "pera/sim/certificate_run_summary.hpp"
#include "pera/sim/runner.hpp"

namespace pera::scenario {

/// The loop settings a scenario asks for.
sim::RunSettings run_settings(const Scenario& scenario);

/// Runs a compiled scenario on its per-run parts (setup.make_parts()) with the given settings
/// (from run_settings(setup.scenario()), plus a stop flag or a row sink). The summary's
/// certificate section comes from the Setup's certificate (computed on first use, then kept),
/// which reads settings.stop too: a stop during it makes a run whose loop completed
/// interrupted (RunStatus::interrupted_after_loop, at its last tick), its recording whole. The
/// certificate (metrics.certificate: none when `off`, with its bounds when `full`) is computed
/// beside the loop (certificate_task.hpp); `progress` is called while the run waits for it
/// after the loop (a second on). With metrics.coupled_loop, the coupled loop's figure
/// (loop_check.hpp) is computed after the loop, beside the certificate, `coupled_progress`
/// called a second on; a stop during it interrupts the run as a stop in the certificate does.
sim::Result run_scenario(const Setup& setup, RunParts& parts, const sim::RunSettings& settings,
                         const CertificateProgress& progress = {},
                         const analysis::CoupledLoopProgress& coupled_progress = {});

/// Makes the parts of a Setup and runs it, keeping the rows in memory.
sim::Result run_scenario(const Setup& setup);

/// Compiles a spec and runs it, keeping the rows in memory (tests and one-off callers; a command
/// that runs a scenario more than once keeps its Setup).
sim::Result run_scenario(const Scenario& scenario);

/// The summary of a run that reached `max_error`: never throws (a certificate that cannot be
/// computed leaves the radius empty, with the reason in note). `stop` set while it is computed
/// (Setup::certificate): no radius, `interrupted` and a note that says so. The certificate is
/// `task`'s when given (started before the loop), else computed here; none with
/// metrics.certificate `off` (null radius, the note says so).
sim::CertificateRunSummary certificate_run_summary(const Setup& setup, double max_error,
                                                   const std::atomic<bool>* stop = nullptr,
                                                   CertificateTask* task = nullptr,
                                                   const CertificateProgress& progress = {});

}  // namespace pera::scenario
