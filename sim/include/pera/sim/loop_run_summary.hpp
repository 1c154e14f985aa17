// What a run's summary says of its law's per-joint loops (docs/loop_analysis.md): plain data
// that a Result carries. The closed loop analyses nothing: the scenario layer fills it from
// analysis::analyse_loops over the Setup (scenario/loop_check.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pera/model/types.hpp"

namespace pera::sim {

/// The whole arm's closed loop (analysis/coupled_loop.hpp), when metrics.coupled_loop asks.
struct CoupledRunSummary {
  bool requested = false;                 ///< metrics.coupled_loop: else the summary omits it
  std::optional<double> growth_per_tick;  ///< rho; none: not computed (the note says why)
  std::string window;                     ///< "period", "fixed_point" or "after_settle"
  long ticks = 0;                         ///< in the window
  int delay_ticks = 0;                    ///< of sensor delay in the tick map's state
  std::optional<bool> at_rest;            ///< a hold's: the run came to rest at its point
  bool interrupted = false;               ///< the stop flag ended it
  std::string note;                       ///< why there is no figure, else empty
};

struct LoopRunSummary {
  /// Spectral radius a tick of each joint's sampled loop along the trajectory, its largest and
  /// smallest, at the controller model's inertia and at the plant's (< 1: stable).
  Vector model_radius_max, model_radius_min, plant_radius_max, plant_radius_min;
  std::vector<std::optional<int>> delay_margin_ticks;  ///< none: unstable without delay
  std::vector<std::optional<double>> inertia_factor_low, inertia_factor_high;
  std::string note;  ///< why there are no figures (a baseline, an error), else empty
  CoupledRunSummary coupled;
};

}  // namespace pera::sim
