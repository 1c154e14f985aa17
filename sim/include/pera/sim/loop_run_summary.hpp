// What a run's summary says of its law's per-joint loops (docs/loop_analysis.md): plain data
// that a Result carries. The closed loop analyses nothing: the scenario layer fills it from
// analysis::analyse_loops over the Setup (scenario/loop_check.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pera/model/types.hpp"

namespace pera::sim {

struct LoopRunSummary {
  /// Spectral radius a tick of each joint's sampled loop along the trajectory, its largest and
  /// smallest, at the controller model's inertia and at the plant's (< 1: stable).
  Vector model_radius_max, model_radius_min, plant_radius_max, plant_radius_min;
  std::vector<std::optional<int>> delay_margin_ticks;  ///< none: unstable without delay
  std::vector<std::optional<double>> inertia_factor_low, inertia_factor_high;
  std::string note;  ///< why there are no figures (a baseline, an error), else empty
};

}  // namespace pera::sim
