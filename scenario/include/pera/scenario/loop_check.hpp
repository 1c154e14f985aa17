// The per-joint loop analysis (analysis/loop_analysis.hpp) of a compiled scenario: its law's
// gains and control period, the controller's model, the plant's robot (a model plant's model,
// or a Bullet plant's URDF with its mass scale and payload), the plant's viscous friction and
// sensor delay, along the desired trajectory over the run's duration.
#pragma once

#include <optional>

#include "pera/analysis/loop_analysis.hpp"
#include "pera/scenario/setup.hpp"
#include "pera/sim/loop_run_summary.hpp"

namespace pera::scenario {

/// None for a baseline (its loop is not the paper's law). Throws what analyse_loops throws.
/// A sensor delay beyond kMaxAnalysedDelayTicks is analysed at that delay (optimistic).
std::optional<analysis::LoopAnalysis> loop_analysis(const Setup& setup);

/// The summary's figures; never throws (the note says why there are none).
sim::LoopRunSummary loop_run_summary(const Setup& setup);

}  // namespace pera::scenario
