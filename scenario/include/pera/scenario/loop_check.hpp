// The per-joint loop analysis (analysis/loop_analysis.hpp) of a compiled scenario: its law's
// gains and control period, the controller's model, the plant's robot (a model plant's model,
// or a Bullet plant's URDF with its mass scale and payload), the plant's viscous friction and
// sensor delay, along the desired trajectory over the run's duration.
#pragma once

#include <atomic>
#include <optional>

#include "pera/analysis/coupled_loop.hpp"
#include "pera/analysis/loop_analysis.hpp"
#include "pera/scenario/setup.hpp"
#include "pera/sim/loop_run_summary.hpp"

namespace pera::scenario {

/// None for a baseline (its loop is not the paper's law). Throws what analyse_loops throws.
/// A sensor delay beyond kMaxAnalysedDelayTicks is analysed at that delay (optimistic).
std::optional<analysis::LoopAnalysis> loop_analysis(const Setup& setup);

/// The coupled loop's growth a tick (analysis/coupled_loop.hpp) along the run's orbit: over one
/// period for a circle, at the held point for a hold, after the settle time otherwise (a
/// finite-time estimate), with the plant's sensor delay in the state (up to
/// kMaxAnalysedDelayTicks; beyond it, std::invalid_argument). None for a baseline. Seconds of CPU
/// for a 10 s circle: on demand (pera check --coupled, metrics.coupled_loop). Throws what
/// coupled_loop throws.
std::optional<analysis::CoupledLoop> coupled_loop(
    const Setup& setup, const std::atomic<bool>* stop = nullptr,
    const analysis::CoupledLoopProgress& progress = {});

/// The summary's figures; never throws (the note says why there are none). Its `coupled`
/// part is left empty: coupled_run_summary fills it.
sim::LoopRunSummary loop_run_summary(const Setup& setup);

/// The summary's coupled-loop figure when metrics.coupled_loop asks for it (else a note that
/// it was not); never throws. `stop` set while it is computed: `interrupted`, no figure.
sim::CoupledRunSummary coupled_run_summary(const Setup& setup,
                                           const std::atomic<bool>* stop = nullptr,
                                           const analysis::CoupledLoopProgress& progress = {});

}  // namespace pera::scenario
