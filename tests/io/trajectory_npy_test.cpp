// trajectory.npy and the writer thread: the streamed files (CSV and NPY, each through the writer
// thread) are byte for byte the in-memory ones; the NPY reads back to the same bits; the header
// is what NumPy's format 1.0 says (checked by hand here, by numpy.load in
// python/tests/test_trajectory_files.py); a file pera could not have written is refused naming
// the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/io/run_output.hpp"
#include "pera/io/trajectory_csv_writer.hpp"
#include "pera/io/trajectory_npy.hpp"
#include "pera/io/trajectory_npy_writer.hpp"
#include "pera/sim/threaded_row_sink.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using testing::scratch;
using testing::slurp;

const std::vector<std::string> kColumns{"t_s", "q1_rad", "e1_rad", "H_J"};

// Rows with the values that stress both formats: NaN (H_J only), negative zero, denormals, long
// mantissas; 40000 rows, several of either writer's 256 KiB chunks.
sim::RecordedTable awkward_table() {
  sim::RecordedTable table(kColumns);
  const double specials[] = {-0.0, 5e-324, 0.1, 1.0 / 3.0, -123456.789e-12, 1e300};
  for (int k = 0; k < 40000; ++k) {
    double* row = table.append_row();
    row[0] = k * 1e-3;
    row[1] = specials[k % 6];
    row[2] = std::sin(k * 0.37);
    row[3] = k % 7 == 0 ? std::nan("") : -k;
  }
  return table;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Streams `table` through the writer thread into `file_sink`, as `pera run` does.
void stream(const sim::RecordedTable& table, sim::RowSink& file_sink) {
  sim::ThreadedRowSink sink(file_sink, table.cols(), /*ring_bytes=*/4096);  // a small ring
  for (std::size_t r = 0; r < table.rows(); ++r)
    ASSERT_TRUE(sink.add_row(table.row(r), table.cols()));
  sink.finish();
  ASSERT_FALSE(sink.failed());
}

TEST(TrajectoryFiles, TheWriterThreadStreamsTheBytesOfTheInMemoryTable) {
  const fs::path dir = scratch("trajectory_npy", "stream");
  fs::create_directories(dir);
  const sim::RecordedTable table = awkward_table();
  io::TrajectoryCsvWriter csv(common::TempFile(dir / "trajectory.csv"), kColumns);
  stream(table, csv);
  csv.finish().commit();
  EXPECT_TRUE(slurp(dir / "trajectory.csv") == io::format_trajectory_csv(table));
  io::TrajectoryNpyWriter npy(common::TempFile(dir / "trajectory.npy"), kColumns);
  stream(table, npy);
  npy.finish().commit();
  EXPECT_TRUE(slurp(dir / "trajectory.npy") == io::format_trajectory_npy(table));
}

TEST(TrajectoryFiles, NpyReadsBackToTheSameBits) {
  const sim::RecordedTable table = awkward_table();
  const sim::RecordedTable back = io::parse_trajectory_npy(io::format_trajectory_npy(table), "x");
  ASSERT_EQ(back.columns(), table.columns());
  ASSERT_EQ(back.rows(), table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.cols(); ++c) {
      ASSERT_TRUE(same_bits(back.at(r, c), table.at(r, c))) << "row " << r << " column " << c;
    }
  }
  // And the CSV of the same table reads back to the same numbers (NaN as NaN).
  const sim::RecordedTable csv = io::parse_trajectory_csv(io::format_trajectory_csv(table), "y");
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.cols(); ++c) {
      const double a = csv.at(r, c), b = back.at(r, c);
      ASSERT_TRUE(std::isnan(a) ? std::isnan(b) : same_bits(a, b)) << "row " << r;
    }
  }
}

// NumPy's format 1.0: magic, version 1.0, a little-endian 2-byte length, the dict padded with
// spaces to a multiple of 64 bytes in all, ending in a newline; the same length for any count.
TEST(TrajectoryFiles, NpyHeaderIsNumPysFormat) {
  const std::string h = io::npy_header(kColumns, 30001);
  ASSERT_EQ(h.compare(0, 8, std::string("\x93NUMPY\x01\x00", 8)), 0);
  const std::size_t length = static_cast<unsigned char>(h[8]) |
                             (static_cast<std::size_t>(static_cast<unsigned char>(h[9])) << 8);
  EXPECT_EQ(10 + length, h.size());
  EXPECT_EQ(h.size() % 64, 0u);
  EXPECT_EQ(h.back(), '\n');
  EXPECT_EQ(h.substr(10, h.find(' ', 10) - 10), "{'descr':");
  EXPECT_NE(h.find("[('t_s', '<f8'), ('q1_rad', '<f8'), ('e1_rad', '<f8'), ('H_J', '<f8')], "
                   "'fortran_order': False, 'shape': (30001,), }"),
            std::string::npos)
      << h;
  EXPECT_EQ(io::npy_header(kColumns, 0).size(), h.size());
  EXPECT_THROW(io::npy_header({"t_s", "a'b"}, 1), std::invalid_argument);
}

std::string npy_error(const std::string& bytes) {
  try {
    io::parse_trajectory_npy(bytes, "run/trajectory.npy");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(TrajectoryFiles, ANpyPeraCouldNotHaveWrittenIsRefusedNamingTheFile) {
  sim::RecordedTable table(kColumns);
  for (int k = 0; k < 3; ++k) {
    double* row = table.append_row();
    row[0] = k;
    row[1] = row[2] = row[3] = 0.5;
  }
  const std::string good = io::format_trajectory_npy(table);
  ASSERT_EQ(npy_error(good), "accepted");
  EXPECT_EQ(npy_error("t_s\n0\n"), "run/trajectory.npy: not a .npy file (no \\x93NUMPY magic)");
  EXPECT_EQ(npy_error(good.substr(0, good.size() - 4)),
            "run/trajectory.npy: holds 92 bytes of data, its header says 96 (3 rows of 4 float64)");
  std::string int_field = good;
  int_field.replace(int_field.find("'<f8'"), 5, "'<i8'");
  EXPECT_EQ(npy_error(int_field),
            "run/trajectory.npy: npy header: field 't_s' is '<i8', not float64 ('<f8')");
  std::string fortran = good;
  fortran.replace(fortran.find("False"), 5, "True ");
  EXPECT_EQ(npy_error(fortran), "run/trajectory.npy: npy header: fortran_order is not False");
  sim::RecordedTable backwards = table;
  double* last = backwards.append_row();
  last[0] = 1.0;
  last[1] = last[2] = last[3] = 0.0;
  EXPECT_EQ(npy_error(io::format_trajectory_npy(backwards)),
            "run/trajectory.npy: row 4: t_s = 1 s does not come after 2 s (rows are in strictly "
            "increasing time)");
  sim::RecordedTable not_finite = table;
  not_finite.append_row()[0] = 5.0;
  double* r = not_finite.append_row();
  r[0] = 6.0;
  r[1] = std::nan("");
  EXPECT_EQ(npy_error(io::format_trajectory_npy(not_finite)),
            "run/trajectory.npy: row 5: q1_rad is nan, not a finite number");
  sim::RecordedTable no_time({"q1_rad"});
  no_time.append_row()[0] = 1.0;
  EXPECT_EQ(npy_error(io::format_trajectory_npy(no_time)),
            "run/trajectory.npy: no t_s field (the time of each row)");
}

TEST(TrajectoryFiles, ReadTrajectoryFileGoesByTheExtension) {
  const fs::path dir = scratch("trajectory_npy", "by_extension");
  fs::create_directories(dir);
  const sim::RecordedTable table = awkward_table();
  common::write_file_atomically((dir / "trajectory.npy").string(),
                                io::format_trajectory_npy(table));
  common::write_file_atomically((dir / "trajectory.csv").string(),
                                io::format_trajectory_csv(table));
  EXPECT_EQ(io::read_trajectory_file((dir / "trajectory.npy").string()).rows(), table.rows());
  EXPECT_EQ(io::read_trajectory_file((dir / "trajectory.csv").string()).rows(), table.rows());
  EXPECT_THROW(io::read_trajectory_file((dir / "missing.npy").string()), std::runtime_error);
}

}  // namespace
}  // namespace pera::tests
