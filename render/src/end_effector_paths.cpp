#include "pera/render/end_effector_paths.hpp"

#include <algorithm>
#include <stdexcept>

namespace pera::render {

namespace {

// Appended piecewise: GCC 12's -Wrestrict misfires on `"q" + std::to_string(i)` (GCC bug 105329).
std::string joint_column(const std::string& stem, int joint) {
  std::string name = stem;
  name += std::to_string(joint);
  name += "_rad";
  return name;
}

}  // namespace

std::size_t EndEffectorPaths::row_at(double time) const {
  // Rows sit on control ticks (multiples of the period); a requested time that is a tick time
  // up to rounding (12.5 from a text, 0.001 * 12500 from the recording) must find that tick.
  const double slack = 1e-9 * std::max(1.0, std::abs(time));
  const auto it = std::upper_bound(t.begin(), t.end(), time + slack);
  return it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
}

Vector joint_row(const sim::RecordedTable& table, std::size_t row, const std::string& stem,
                 int dof) {
  Vector q(dof);
  for (int i = 0; i < dof; ++i) {
    q(i) = table.at(row, table.column_index(joint_column(stem, i + 1)));
  }
  return q;
}

int end_effector_link(const urdf::RobotDescription& robot) {
  const int tool = robot.link_index("tool0");
  if (tool >= 0) return tool;
  const std::vector<int>& moving = robot.moving_joints();
  if (moving.empty()) return 0;
  // The deepest link below the last moving joint.
  int link = robot.joints()[static_cast<std::size_t>(moving.back())].child_link;
  for (bool deeper = true; deeper;) {
    deeper = false;
    for (const urdf::Joint& j : robot.joints()) {
      if (j.parent_link == link && j.type == urdf::JointType::kFixed) {
        link = j.child_link;
        deeper = true;
        break;
      }
    }
  }
  return link;
}

EndEffectorPaths compute_end_effector_paths(const urdf::RobotDescription& robot,
                                            const sim::RecordedTable& table, int tool_link) {
  const int n = robot.dof();
  std::vector<std::size_t> q_cols, qd_cols;
  try {
    for (int i = 1; i <= n; ++i) {
      q_cols.push_back(table.column_index(joint_column("q", i)));
      qd_cols.push_back(table.column_index(joint_column("q_d", i)));
    }
  } catch (const std::out_of_range& e) {
    throw std::runtime_error(std::string("trajectory does not fit the robot '") + robot.name() +
                             "' (" + std::to_string(n) + " joints): " + e.what());
  }
  const std::size_t time_col = table.column_index("t_s");
  EndEffectorPaths paths;
  const std::size_t rows = table.rows();
  paths.t.reserve(rows);
  paths.actual.reserve(rows);
  paths.desired.reserve(rows);
  Vector q(n), q_d(n);
  const auto tool = static_cast<std::size_t>(tool_link);
  for (std::size_t r = 0; r < rows; ++r) {
    for (int i = 0; i < n; ++i) {
      q(i) = table.at(r, q_cols[static_cast<std::size_t>(i)]);
      q_d(i) = table.at(r, qd_cols[static_cast<std::size_t>(i)]);
    }
    paths.t.push_back(table.at(r, time_col));
    paths.actual.push_back(robot.link_poses(q)[tool].translation());
    paths.desired.push_back(robot.link_poses(q_d)[tool].translation());
  }
  return paths;
}

}  // namespace pera::render
