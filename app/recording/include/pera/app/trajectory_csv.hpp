// Reading a run's trajectory.csv back into a RecordedTable, so that a run folder can be
// rendered or analysed again without simulating. The inverse of format_trajectory_csv.
#pragma once

#include <stdexcept>
#include <string>

#include "pera/app/recorded_table.hpp"

namespace pera::app {

/// Parses CSV text: a header row of column names, then rows of numbers (NaN allowed). Throws
/// std::runtime_error naming `source` and the line for a malformed file.
RecordedTable parse_trajectory_csv(const std::string& text, const std::string& source);

/// Reads and parses the file at `path`. Throws std::runtime_error.
RecordedTable read_trajectory_csv(const std::string& path);

}  // namespace pera::app
