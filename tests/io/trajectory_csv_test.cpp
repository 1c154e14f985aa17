// Reading trajectory.csv back: what the run wrote comes back exactly, and every way a file can
// break the format (tests in this file) is one error naming the file and the line.
#include "pera/io/trajectory_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "pera/io/run_output.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;

// The message parse_trajectory_csv throws for `text`, or "no error".
std::string error_of(const std::string& text, const io::TrajectoryCsvLimits& limits = {}) {
  try {
    io::parse_trajectory_csv(text, "run/trajectory.csv", limits);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryCsv, ReadsBackWhatTheRunWrote) {
  sim::RecordedTable table({"t_s", "q1_rad", "H_J"});
  double* r = table.append_row();
  r[0] = 0.0;
  r[1] = -1.0 / 3.0;
  r[2] = std::nan("");  // a controller without a Lyapunov function
  r = table.append_row();
  r[0] = 1e-3;
  r[1] = 1.5707963267948966;
  r[2] = 2.5e-300;
  const sim::RecordedTable back = io::parse_trajectory_csv(io::format_trajectory_csv(table), "x");
  ASSERT_EQ(back.columns(), table.columns());
  ASSERT_EQ(back.rows(), 2u);
  EXPECT_EQ(back.at(0, 1), -1.0 / 3.0);  // shortest round-trip text: exact
  EXPECT_TRUE(std::isnan(back.at(0, 2)));
  EXPECT_EQ(back.at(1, 2), 2.5e-300);
  EXPECT_EQ(error_of("t_s,q1_rad\n0,1,2\n"), "run/trajectory.csv:2: more than 2 values");
  EXPECT_EQ(error_of("t_s,q1_rad\n0,abc\n"),
            "run/trajectory.csv:2: column 2 (q1_rad) is not a number");
  EXPECT_EQ(error_of("t_s,q1_rad\n0\n"), "run/trajectory.csv:2: expected 2 values, got 1");
}

TEST(TrajectoryCsv, TheHeaderNamesEachColumnOnceAndHasTheTime) {
  EXPECT_EQ(error_of(""), "run/trajectory.csv:0: no header row");
  EXPECT_EQ(error_of("t_s,,q1_rad\n"), "run/trajectory.csv:1: column 2 has no name");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad,q1_rad\n0,1,2,3\n"),
            "run/trajectory.csv:1: column 4 (q1_rad) repeats column 2");
  EXPECT_EQ(error_of("q1_rad,q2_rad\n1,2\n"),
            "run/trajectory.csv:1: no t_s column (the time of each row)");
  // Names are compared whole: a column named like the start of another is not a repeat.
  EXPECT_EQ(error_of("t_s,q1,q1_rad\n0,1,2\n"), "no error");
}

TEST(TrajectoryCsv, EveryNumberIsFiniteExceptANanLyapunovFunction) {
  const std::string head = "t_s,q1_rad,H_J\n0,0.5,1\n";
  EXPECT_EQ(error_of(head + "0.001,nan,1\n"),
            "run/trajectory.csv:3: column 2 (q1_rad) is nan, not a finite number");
  EXPECT_EQ(error_of(head + "0.001,-inf,1\n"),
            "run/trajectory.csv:3: column 2 (q1_rad) is -inf, not a finite number");
  EXPECT_EQ(error_of(head + "inf,0.5,1\n"),
            "run/trajectory.csv:3: column 1 (t_s) is inf, not a finite number");
  EXPECT_EQ(error_of(head + "0.001,1e999,1\n"),
            "run/trajectory.csv:3: column 2 (q1_rad) is out of the range of a double");
  // H_J is NaN when the controller has none (the runner writes it so), never infinite.
  EXPECT_EQ(error_of(head + "0.001,0.5,nan\n0.002,0.5,-nan\n"), "no error");
  EXPECT_EQ(error_of(head + "0.001,0.5,inf\n"),
            "run/trajectory.csv:3: column 3 (H_J) is inf, not a finite number");
}

TEST(TrajectoryCsv, TimeIncreasesStrictlyRowByRow) {
  const std::string head = "t_s,q1_rad\n0,0\n0.001,0\n";
  EXPECT_EQ(error_of(head + "0.001,0\n"),
            "run/trajectory.csv:4: t_s = 0.001 s does not come after 0.001 s of line 3 (rows are "
            "in strictly increasing time)");
  EXPECT_EQ(error_of(head + "0.003,0\n0.002,0\n"),
            "run/trajectory.csv:5: t_s = 0.002 s does not come after 0.003 s of line 4 (rows are "
            "in strictly increasing time)");
  // No empty line: row r is always line r + 2, which the checks that need the scenario rely on.
  EXPECT_EQ(error_of(head + "\n0.002,0\n"),
            "run/trajectory.csv:4: empty line (a trajectory has a row on every line)");
  EXPECT_EQ(error_of(head + "0.002,0\r\n0.003,0"), "no error");  // CRLF, no final newline
}

TEST(TrajectoryCsv, TheTableIsBounded) {
  io::TrajectoryCsvLimits limits;
  limits.max_values = 6;  // three rows of two columns
  const std::string three = "t_s,q1_rad\n0,0\n1,0\n2,0\n";
  EXPECT_EQ(io::parse_trajectory_csv(three, "x", limits).rows(), 3u);
  EXPECT_EQ(error_of(three + "3,0\n", limits),
            "run/trajectory.csv:5: more than 3 rows of 2 columns, the limit of 6 numbers a "
            "trajectory may hold");
  EXPECT_EQ(error_of("t_s,a,b,c,d,e,f\n", limits),
            "run/trajectory.csv:1: 7 columns, more than the 6 numbers a trajectory may hold");
}

TEST(TrajectoryCsv, AFileIsCheckedBeforeItIsRead) {
  const fs::path dir = testing::scratch("trajectory_csv", "files");
  fs::create_directories(dir);
  const fs::path file = dir / "trajectory.csv";
  const std::string content = "t_s,q1_rad\n0,0\n0.001,0\n";
  ASSERT_EQ(content.size(), 23u);
  std::ofstream(file) << content;
  io::TrajectoryCsvLimits limits;
  limits.max_bytes = 23;
  EXPECT_EQ(io::read_trajectory_csv(file.string(), limits).rows(), 2u);
  limits.max_bytes = 22;
  try {
    io::read_trajectory_csv(file.string(), limits);
    ADD_FAILURE() << "a file over the limit was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() +
                  ": 23 bytes, more than the 22 a trajectory may have to be read "
                  "back (record fewer rows: output.decimation)");
  }
  // The default limit is the documented 1 GiB: a sparse file one byte larger is refused from
  // its size (reading it would take a GiB of memory and seconds).
  const fs::path huge = dir / "huge.csv";
  std::ofstream(huge).close();
  fs::resize_file(huge, (std::uintmax_t{1} << 30) + 1);
  try {
    io::read_trajectory_csv(huge.string());
    ADD_FAILURE() << "a file over the default limit was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(": 1073741825 bytes, more than the 1073741824"),
              std::string::npos)
        << e.what();
  }
  fs::remove(huge);
  // Something that is not a file (a folder; a device such as /dev/zero, which never ends) is
  // refused before any read.
  for (const std::string& not_a_file : {dir.string(), std::string("/dev/zero")}) {
    try {
      io::read_trajectory_csv(not_a_file);
      ADD_FAILURE() << not_a_file << " was read";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), not_a_file + ": is not a regular file");
    }
  }
  EXPECT_THROW(io::read_trajectory_csv((dir / "none.csv").string()), std::runtime_error);
}

}  // namespace
}  // namespace pera::tests
