// Reading a run's trajectory.csv back into a RecordedTable, so that a run folder can be
// rendered or analysed again without simulating. The inverse of format_trajectory_csv.
//
// What every trajectory.csv is, whatever the robot or the scenario, and so what the reader
// checks: a header of distinct, non-empty column names with a t_s column; then one row per line,
// no empty line, each of as many numbers as there are columns, every number finite except H_J,
// which is NaN when the controller has no Lyapunov function (the runner writes it so); t_s
// strictly increasing. What depends on the scenario (the joint columns, the duration) is checked
// by whoever knows it (pera render: app/src/trajectory_fit.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "pera/sim/recorded_table.hpp"

namespace pera::io {

/// Bounds on what a reader takes in, so that a run folder cannot make it fill memory.
struct TrajectoryCsvLimits {
  /// The largest file read_trajectory_csv reads, checked before reading: 1 GiB. A 3-joint row
  /// recorded by pera takes about 563 bytes (a 3000 s run at 1 ms rows is 1.69 GB), so this is
  /// about 30 minutes of 1 ms rows; a longer run fits with a larger output.decimation.
  std::uintmax_t max_bytes = std::uintmax_t{1} << 30;
  /// The most numbers the table may hold (8 bytes each): 1.5e8, 1.2 GB. A pera-written file
  /// meets the byte limit first (about 17.6 bytes a number: 6.1e7 numbers in 1 GiB); this
  /// bounds a file of short numbers ("0,0,...", 2 bytes a number), which the byte limit alone
  /// would let grow to 4 times its size in memory.
  std::size_t max_values = 150'000'000;
};

/// Parses CSV text as the header above says. Throws std::runtime_error naming `source` and the
/// line ("source:12: ...") for anything that breaks it or the limits' max_values.
sim::RecordedTable parse_trajectory_csv(const std::string& text, const std::string& source,
                                        const TrajectoryCsvLimits& limits = {});

/// Reads and parses the file at `path`: a regular file (not a FIFO or a device, which could be
/// endless) of at most limits.max_bytes, checked before reading it. Throws std::runtime_error.
sim::RecordedTable read_trajectory_csv(const std::string& path,
                                       const TrajectoryCsvLimits& limits = {});

}  // namespace pera::io
