#include "pera/planning/task_axes.hpp"

namespace pera::planning {

std::string TaskAxes::text() const {
  std::string out = "[";
  for (int i = 0; i < 3; ++i) {
    if (!named[static_cast<std::size_t>(i)]) continue;
    if (out.size() > 1) out += ", ";
    out += static_cast<char>('x' + i);
  }
  return out + "]";
}

std::optional<int> task_axis_index(std::string_view word) {
  if (word == "x") return 0;
  if (word == "y") return 1;
  if (word == "z") return 2;
  return std::nullopt;
}

}  // namespace pera::planning
