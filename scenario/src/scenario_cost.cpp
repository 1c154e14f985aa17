#include "pera/scenario/scenario_cost.hpp"

#include <algorithm>
#include <cmath>

#include "pera/scenario/picture_rows.hpp"
#include "pera/scenario/run_setup.hpp"

namespace pera::scenario {

ScenarioCost scenario_cost(const Scenario& s, int dof, bool keeps_rows) {
  ScenarioCost c;
  const double periods = std::round(s.duration / s.control_period);
  c.ticks = periods + 1.0;
  c.plant_steps_per_tick = is_physics_engine(s.plant.kind)
                               ? std::round(s.control_period / s.plant.bullet.physics_step)
                               : std::max(1.0, std::ceil(s.control_period / s.plant.substep));
  c.plant_steps = periods * c.plant_steps_per_tick;
  // The runner records tick k when k % decimation == 0: k = 0, d, 2d, ... <= periods.
  c.rows = std::floor(periods / s.output.decimation) + 1.0;
  c.columns = static_cast<int>(sim::trajectory_columns(dof, s.output.columns).size());
  const double values = c.rows * c.columns;
  const double header = 24.0 * c.columns;  // column names are at most ~20 characters
  if (s.output.format == TrajectoryFormat::kNpy) {
    // 8 bytes a value exactly, and a header of a little more than the names (64-byte padded).
    c.csv_bytes_typical = c.csv_bytes_at_most = header + 64.0 + values * 8.0;
  } else {
    c.csv_bytes_typical = header + values * kCsvBytesPerValueTypical;
    c.csv_bytes_at_most = header + values * kCsvBytesPerValueAtMost;
  }
  const SnapshotSpec& snap = s.output.snapshots;
  c.pictures = static_cast<double>(snap.views.size()) *
               (static_cast<double>(snap.times.size()) +
                (snap.every > 0.0 ? std::floor(s.duration / snap.every + 1e-9) + 1.0 : 0.0) +
                (snap.final ? 1.0 : 0.0));
  c.kept_rows_bytes = keeps_rows ? picture_rows_at_most(s) * (1.0 + 3.0 * dof) * 8.0 : 0.0;
  return c;
}

bool snapshots_asked(const Scenario& scenario) {
  const SnapshotSpec& s = scenario.output.snapshots;
  return !s.views.empty() && (s.final || s.every > 0.0 || !s.times.empty());
}

bool pictures_asked(const Scenario& scenario) {
  return snapshots_asked(scenario) || scenario.output.video;
}

}  // namespace pera::scenario
