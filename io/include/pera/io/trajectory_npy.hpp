// Reading a run's trajectory.npy back into a RecordedTable (pera render, the Python module's
// read_trajectory), the inverse of format_trajectory_npy. It reads what pera writes and says so
// for anything else: a .npy file of format 1.0, 2.0 or 3.0 holding a one-dimensional structured
// array, C order, of float64 fields ('<f8' or '>f8'), no padding; then the checks of
// trajectory.csv (trajectory_csv.hpp): distinct names, a t_s column strictly increasing, finite
// numbers except H_J, which may be NaN.
#pragma once

#include <string>

#include "pera/io/trajectory_csv.hpp"
#include "pera/sim/recorded_table.hpp"

namespace pera::io {

/// Parses the bytes of a .npy file. Throws std::runtime_error naming `source` (and the row,
/// counted from 1, for a bad value).
sim::RecordedTable parse_trajectory_npy(const std::string& bytes, const std::string& source,
                                        const TrajectoryCsvLimits& limits = {});

/// Reads and parses the file at `path`: a regular file of at most limits.max_bytes. Throws
/// std::runtime_error.
sim::RecordedTable read_trajectory_npy(const std::string& path,
                                       const TrajectoryCsvLimits& limits = {});

/// trajectory.csv or trajectory.npy by the path's extension (.npy: NumPy, else CSV).
sim::RecordedTable read_trajectory_file(const std::string& path,
                                        const TrajectoryCsvLimits& limits = {});

}  // namespace pera::io
