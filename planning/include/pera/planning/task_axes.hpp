// The coordinates of the tool point a Cartesian task constrains (trajectory.task_axes,
// docs/trajectories.md): a subset of the base frame's x, y, z. An arm that moves its tool in a
// plane can follow a path in that plane only when the task names the plane's two axes: the
// third coordinate then follows from the arm, and the path's value of it is not asked for.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace pera::planning {

struct TaskAxes {
  std::array<bool, 3> named{true, true, true};  ///< x, y, z

  /// How many coordinates the task constrains (1..3).
  int count() const { return int{named[0]} + int{named[1]} + int{named[2]}; }
  /// "[x, z]": as a scenario writes it.
  std::string text() const;

  friend bool operator==(const TaskAxes&, const TaskAxes&) = default;
};

/// 0, 1, 2 for "x", "y", "z"; nullopt for another word.
std::optional<int> task_axis_index(std::string_view word);

}  // namespace pera::planning
