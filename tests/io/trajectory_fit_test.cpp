// A trajectory against the scenario it is drawn with (what pera render checks before drawing):
// the joint columns of the robot, and times within the scenario's duration.
#include "pera/io/trajectory_fit.hpp"

#include <gtest/gtest.h>

#include <string>

#include "pera/scenario/run_setup.hpp"

namespace pera::tests {
namespace {

// `rows` rows of the columns the runner writes for 3 joints, every 1 ms from `t0`.
sim::RecordedTable recording(long rows, double t0 = 0.0) {
  sim::RecordedTable table(sim::trajectory_columns(3));
  for (long k = 0; k < rows; ++k) {
    double* row = table.append_row();
    for (std::size_t c = 0; c < table.cols(); ++c) row[c] = 0.0;
    row[0] = t0 + static_cast<double>(k) * 1e-3;  // t_s is the first column
  }
  return table;
}

std::string error_of(const sim::RecordedTable& table, const io::TrajectoryExpectation& expected) {
  try {
    io::check_trajectory_fits(table, "run/trajectory.csv", expected);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryFit, ARunOfTheScenarioFits) {
  EXPECT_EQ(error_of(recording(2001), {3, "pera", 2.0}), "no error");
  // The last tick at 9 * 1e-3 = 0.009000000000000001 s is the end of a 0.009 s scenario: the
  // check allows rounding (1e-9 of the duration), as the runner's k * h times have it.
  ASSERT_GT(9 * 1e-3, 0.009);
  EXPECT_EQ(error_of(recording(10), {3, "pera", 0.009}), "no error");
  // A run that stopped early ends before the duration.
  EXPECT_EQ(error_of(recording(11), {3, "pera", 2.0}), "no error");
}

TEST(TrajectoryFit, TheColumnsAreThoseOfTheRobotsJoints) {
  EXPECT_EQ(error_of(recording(10), {4, "arm4", 2.0}),
            "run/trajectory.csv:1: no column q4_rad (the scenario's robot 'arm4' has 4 joints)");
  // q1..q3, q_d1..q_d3, e1..e3 are there, but a third joint angle is one too many.
  EXPECT_EQ(error_of(recording(10), {2, "arm2", 2.0}),
            "run/trajectory.csv:1: column 4 (q3_rad) is a joint angle, but the scenario's robot "
            "'arm2' has 2 joints");
  sim::RecordedTable no_error({"t_s", "q1_rad", "q_d1_rad"});
  no_error.append_row()[0] = 0.0;
  EXPECT_EQ(error_of(no_error, {1, "arm1", 2.0}),
            "run/trajectory.csv:1: no column e1_rad (the scenario's robot 'arm1' has 1 joint)");
  // Names that only look like joint angles are other columns.
  sim::RecordedTable other({"t_s", "q1_rad", "q_d1_rad", "e1_rad", "q01_rad", "q2x_rad", "q_rad"});
  other.append_row()[0] = 0.0;
  EXPECT_EQ(error_of(other, {1, "arm1", 2.0}), "no error");
}

TEST(TrajectoryFit, TimesAreWithinTheScenariosDuration) {
  EXPECT_EQ(error_of(sim::RecordedTable(sim::trajectory_columns(3)), {3, "pera", 2.0}),
            "run/trajectory.csv:1: no rows after the header");
  // 2002 rows: the last, at 2.001 s, is line 2003.
  EXPECT_EQ(error_of(recording(2002), {3, "pera", 2.0}),
            "run/trajectory.csv:2003: t_s = 2.001 s, after the scenario's duration (2 s): not "
            "the trajectory of this scenario");
  EXPECT_EQ(error_of(recording(5, -0.5), {3, "pera", 2.0}),
            "run/trajectory.csv:2: t_s = -0.5 s, before the run's start at 0 s");
}

}  // namespace
}  // namespace pera::tests
