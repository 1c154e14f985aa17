// Whether a trajectory read back from a run folder fits the scenario it is drawn with: what
// parse_trajectory_csv cannot know because it needs the scenario (the robot's joints, the
// duration). `pera render` checks it before drawing, so that a folder whose trajectory.csv was
// edited, cut or taken from another run is refused as bad input, naming the line and column.
#pragma once

#include <string>

#include "pera/sim/recorded_table.hpp"

namespace pera::io {

/// The robot and run a trajectory is to be drawn with.
struct TrajectoryExpectation {
  int joints = 0;         ///< the robot's joints (n)
  std::string robot;      ///< its name, for messages
  double duration = 0.0;  ///< the scenario's duration [s]
};

/// Checks `table`, parsed from `source` by parse_trajectory_csv (so row r is line r + 2): it has
/// rows; it has the columns the pictures read for each joint i = 1..n (q{i}_rad, q_d{i}_rad,
/// e{i}_rad) and no joint-angle column q{k}_rad with k > n; its times are within
/// [0, duration] (up to rounding). Throws std::runtime_error "source:line: ...".
void check_trajectory_fits(const sim::RecordedTable& table, const std::string& source,
                           const TrajectoryExpectation& expected);

}  // namespace pera::io
