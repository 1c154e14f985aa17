// Where the end-effector was and where it should have been: forward kinematics of the
// recorded q columns (the actual trace) and of the q_d columns (the desired path), one point a
// recorded row, through the robot description's link poses.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pera/sim/recorded_table.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::render {

struct EndEffectorPaths {
  std::vector<double> t;                 ///< [s], the table's t_s column
  std::vector<Eigen::Vector3d> actual;   ///< FK of q{i}_rad [m]
  std::vector<Eigen::Vector3d> desired;  ///< FK of q_d{i}_rad [m]

  /// Index of the last row with t <= time (0 if time is before the first row).
  std::size_t row_at(double time) const;
};

/// The joint angles of one row, from columns `<stem>1_rad`..`<stem>n_rad`.
Vector joint_row(const sim::RecordedTable& table, std::size_t row, const std::string& stem,
                 int dof);

/// Throws std::runtime_error if the table lacks a column the description's joints need.
EndEffectorPaths compute_end_effector_paths(const urdf::RobotDescription& robot,
                                            const sim::RecordedTable& table, int tool_link);

/// The end-effector link: `tool0` if the description has it, else the last link of the chain.
int end_effector_link(const urdf::RobotDescription& robot);

}  // namespace pera::render
