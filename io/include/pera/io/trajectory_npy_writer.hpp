// trajectory.npy written as the run goes (output.format: npy): a NumPy .npy file (format 1.0)
// holding a one-dimensional structured array, one record a row, one float64 field a column,
// named as trajectory.csv's columns. The names are in the dtype because numpy.load refuses
// header keys other than descr, fortran_order and shape. Rows are copied as they are (8 bytes
// a value, the machine's byte order, which the header states) into a buffer of kChunkBytes that
// goes to the temporary file whenever it fills; finish() writes the row count into the header,
// whose length does not depend on it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pera/io/run_folder.hpp"
#include "pera/sim/recorded_table.hpp"
#include "pera/sim/row_sink.hpp"

namespace pera::io {

/// The file's header (magic, version, header length, the dict padded with spaces and a newline
/// to a multiple of 64 bytes) for `rows` records of these columns. Its length is the same for
/// every row count. Throws std::invalid_argument for a column name that cannot be a field
/// (empty, or a character other than a letter, a digit or '_').
std::string npy_header(const std::vector<std::string>& columns, std::uint64_t rows);

/// The whole file for an in-memory table (the bytes TrajectoryNpyWriter streams).
std::string format_trajectory_npy(const sim::RecordedTable& table);

class TrajectoryNpyWriter final : public sim::RowSink {
 public:
  static constexpr std::size_t kChunkBytes = 256 * 1024;

  TrajectoryNpyWriter(common::TempFile file, const std::vector<std::string>& columns);

  bool add_row(const double* row, std::size_t cols) override;
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  long rows() const { return rows_; }

  /// Writes what is buffered and the header with the row count; the file is then ready for
  /// commit. Throws OutputError if any write failed.
  common::TempFile& finish();

 private:
  void flush();
  common::TempFile file_;
  std::vector<std::string> columns_;
  std::string buffer_;
  std::string error_;
  long rows_ = 0;
};

}  // namespace pera::io
