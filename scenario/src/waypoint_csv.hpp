// Reading the joint waypoints of a `csv` trajectory (docs/trajectories.md, "csv"): a header
// with the time column (`t` or `t_s`) and one column per joint, named by the robot's joint
// names in any order, then one row per waypoint. Every value is checked: numbers, finite, time
// from 0 strictly increasing, as many fields as the header; errors name `FILE:LINE`.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/model/types.hpp"

namespace pera::scenario {

/// A bad file: where() is "FILE" or "FILE:LINE", what() is "where: message".
class WaypointCsvError : public std::runtime_error {
 public:
  WaypointCsvError(std::string where, const std::string& message)
      : std::runtime_error(where + ": " + message), where_(std::move(where)), message_(message) {}
  const std::string& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  std::string where_, message_;
};

struct WaypointTable {
  std::vector<double> times;  ///< [s]
  std::vector<Vector> q;      ///< [rad], in the robot's joint order
  std::vector<int> lines;     ///< the file's line of each row (1-based)
};

/// The largest waypoint file read (checked before it is parsed).
inline constexpr std::size_t kMaxWaypointCsvBytes = std::size_t{64} << 20;

/// The most waypoint rows read: the spline keeps 6 coefficients a joint a row (48 n bytes), so
/// that 1e6 rows of a 3-joint arm take 144 MB; a 1 kHz table of 1000 s.
inline constexpr std::size_t kMaxWaypointRows = 1000000;

/// Reads `path` (shown as `shown_path` in errors). Throws WaypointCsvError.
WaypointTable read_waypoint_csv(const std::string& path, const std::string& shown_path,
                                const std::vector<std::string>& joint_names);

}  // namespace pera::scenario
