#include "pera/io/trajectory_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pera/common/number_text.hpp"

namespace pera::io {

namespace {

// Appended piecewise: GCC 12's -Wrestrict misfires on `"q" + std::to_string(i)` (GCC bug 105329).
std::string joint_column(const char* stem, int joint, const char* unit) {
  std::string name = stem;
  name += std::to_string(joint);
  name += unit;
  return name;
}

// k if `name` is q{k}_rad with k a whole number >= 1 written without leading zeros, else 0.
long joint_angle_index(const std::string& name) {
  constexpr std::string_view kUnit = "_rad";
  if (name.size() < 1 + 1 + kUnit.size() || name[0] != 'q' ||
      name.compare(name.size() - kUnit.size(), kUnit.size(), kUnit) != 0) {
    return 0;
  }
  const std::string digits = name.substr(1, name.size() - 1 - kUnit.size());
  if (digits.size() > 9 || digits[0] == '0' ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return 0;
  }
  return std::stol(digits);
}

}  // namespace

void check_trajectory_fits(const sim::RecordedTable& table, const std::string& source,
                           const TrajectoryExpectation& expected) {
  auto fail = [&](std::size_t line, const std::string& what) {
    throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
  };
  const std::string robot = "the scenario's robot '" + expected.robot + "' has " +
                            std::to_string(expected.joints) +
                            (expected.joints == 1 ? " joint" : " joints");
  const std::vector<std::string>& columns = table.columns();
  auto has = [&](const std::string& name) {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  };
  for (const auto& [stem, unit] : {std::pair{"q", "_rad"}, {"q_d", "_rad"}, {"e", "_rad"}}) {
    for (int i = 1; i <= expected.joints; ++i) {
      const std::string name = joint_column(stem, i, unit);
      if (!has(name)) fail(1, "no column " + name + " (" + robot + ")");
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (joint_angle_index(columns[c]) > expected.joints) {
      fail(1, "column " + std::to_string(c + 1) + " (" + columns[c] + ") is a joint angle, but " +
                  robot);
    }
  }
  if (table.rows() == 0) fail(1, "no rows after the header");
  // Rows are in strictly increasing time (the parser checked): the first and last bound them.
  const std::size_t time = table.column_index("t_s");
  const double first = table.at(0, time), last = table.at(table.rows() - 1, time);
  if (first < 0.0)
    fail(2, "t_s = " + common::format_number(first) + " s, before the run's start at 0 s");
  const double slack = 1e-9 * std::max(1.0, expected.duration);
  if (!(last <= expected.duration + slack)) {
    fail(table.rows() + 1,
         "t_s = " + common::format_number(last) + " s, after the scenario's duration (" +
             common::format_number(expected.duration) + " s): not the trajectory of this scenario");
  }
}

}  // namespace pera::io
