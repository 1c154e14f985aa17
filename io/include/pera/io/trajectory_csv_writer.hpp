// trajectory.csv written as the run goes: rows are formatted (std::to_chars, shortest
// round-trip) into a buffer of kChunkBytes that goes to the temporary file whenever it fills,
// so memory stays at one chunk for any duration. The bytes are those of format_trajectory_csv.
#pragma once

#include <string>
#include <vector>

#include "pera/io/run_folder.hpp"
#include "pera/sim/row_sink.hpp"

namespace pera::io {

/// Appends one CSV row (comma-separated shortest round-trip numbers, then '\n') to `out`.
void append_csv_row(std::string& out, const double* row, std::size_t cols);
/// Appends the header row.
void append_csv_header(std::string& out, const std::vector<std::string>& columns);

class TrajectoryCsvWriter final : public sim::RowSink {
 public:
  /// 256 KiB: large enough that writes cost nothing next to the simulation (about 500 rows of
  /// 3 joints a write), small next to the process.
  static constexpr std::size_t kChunkBytes = 256 * 1024;

  TrajectoryCsvWriter(common::TempFile file, const std::vector<std::string>& columns);

  bool add_row(const double* row, std::size_t cols) override;
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  long rows() const { return rows_; }

  /// Writes what is buffered; the file is then ready for commit. Throws OutputError if any
  /// write failed.
  common::TempFile& finish();

 private:
  void flush();
  common::TempFile file_;
  std::string buffer_;
  std::string error_;
  long rows_ = 0;
};

}  // namespace pera::io
