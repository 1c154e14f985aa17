// The columns of the recorded table (trajectory.csv, trajectory.npy), in groups a scenario can
// choose (output.columns): t_s always, then each chosen group's n columns in the order of the
// full table, whatever order the choice was written in, so that a file with fewer columns is
// the full one with some left out.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pera::sim {

/// The groups, in the table's order. Each is one column a joint, except H_J (one column).
enum class ColumnGroup : std::uint8_t {
  kQ,        ///< q{i}_rad: ground truth
  kQMeas,    ///< q_meas{i}_rad: what the controller read
  kQD,       ///< q_d{i}_rad: the desired trajectory
  kE,        ///< e{i}_rad: q - q_d (ground truth)
  kQDot,     ///< q_dot{i}_rad_s: ground truth
  kQDDot,    ///< q_d_dot{i}_rad_s
  kUCmd,     ///< u_cmd{i}_Nm: the law's torque before clamping
  kU,        ///< u{i}_Nm: applied
  kXC,       ///< x_c{i}_rad: the controller's state
  kClamped,  ///< clamped{i}_flag: 1 where the torque was clamped
  kHJ,       ///< H_J: the controller's Lyapunov function (NaN if it has none)
};
inline constexpr int kColumnGroupCount = 11;

/// The word a scenario writes for each group (output.columns), in the table's order.
inline constexpr std::array<std::string_view, kColumnGroupCount> kColumnGroupWords = {
    "q", "q_meas", "q_d", "e", "q_dot", "q_d_dot", "u_cmd", "u", "x_c", "clamped", "H_J"};

/// A set of groups.
class ColumnGroups {
 public:
  /// Every group: the full table.
  static constexpr ColumnGroups all() { return ColumnGroups((1u << kColumnGroupCount) - 1u); }
  static constexpr ColumnGroups none() { return ColumnGroups(0u); }
  constexpr bool has(ColumnGroup g) const { return (bits_ >> static_cast<unsigned>(g)) & 1u; }
  constexpr ColumnGroups with(ColumnGroup g) const {
    return ColumnGroups(bits_ | (1u << static_cast<unsigned>(g)));
  }
  constexpr ColumnGroups without(ColumnGroup g) const {
    return ColumnGroups(bits_ & ~(1u << static_cast<unsigned>(g)));
  }
  constexpr bool operator==(const ColumnGroups&) const = default;

 private:
  explicit constexpr ColumnGroups(unsigned bits) : bits_(bits) {}
  unsigned bits_ = 0;
};

/// The group a word names, or nullopt.
std::optional<ColumnGroup> column_group(std::string_view word);

/// The words of a set, in the table's order ("q, q_d, e").
std::string column_group_words(ColumnGroups groups);

/// The column names of the table for n joints and these groups (SI units in the names).
std::vector<std::string> trajectory_columns(int dof, ColumnGroups groups = ColumnGroups::all());

}  // namespace pera::sim
