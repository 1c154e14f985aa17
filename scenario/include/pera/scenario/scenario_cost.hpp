// What a scenario will cost before it runs: ticks, plant steps, recorded rows and the size of
// trajectory.csv. The loader checks these against the scenario's budget (budget.*), and
// `pera check` prints them. Everything is computed in double from validated values, so that a
// huge ratio is a large number to compare, never an overflowing integer.
#pragma once

#include "pera/scenario/scenario.hpp"

namespace pera::scenario {

struct ScenarioCost {
  double ticks = 0.0;                 ///< control ticks: periods + 1
  double plant_steps_per_tick = 0.0;  ///< physics (Bullet) or RK4 (model plant) steps a period
  double plant_steps = 0.0;           ///< over the run
  double rows = 0.0;                  ///< rows of trajectory.csv (every output.decimation ticks)
  int columns = 0;                    ///< columns of trajectory.csv
  /// trajectory.csv's size: typical (18 bytes a value, as measured on the configs' runs) and at
  /// most (25 bytes a value: the longest shortest-round-trip text of a double, 24 characters,
  /// plus its separator). With output.format npy, trajectory.npy's (8 bytes a value), both.
  double csv_bytes_typical = 0.0;
  double csv_bytes_at_most = 0.0;
  /// Snapshots the run draws, at most (every view at every time, the final one included).
  double pictures = 0.0;
  /// At most the memory the rows kept for the snapshots take (picture_rows.hpp: a bounded
  /// selection of t, q, q_d, e at 8 bytes a value), else 0.
  double kept_rows_bytes = 0.0;
};

/// Bytes a value of trajectory.csv takes, typical and at most (see ScenarioCost).
inline constexpr double kCsvBytesPerValueTypical = 18.0;
inline constexpr double kCsvBytesPerValueAtMost = 25.0;

/// The cost of `s` for a robot of `dof` joints. `keeps_rows`: the run keeps rows for its
/// snapshots, which trace the whole run.
ScenarioCost scenario_cost(const Scenario& s, int dof, bool keeps_rows);

/// Whether the scenario asks for snapshots (which keep the rows in memory during the run).
bool snapshots_asked(const Scenario& s);
/// Whether a run of the scenario draws anything: snapshots or a video (output.video).
bool pictures_asked(const Scenario& s);

}  // namespace pera::scenario
