// Where `pera run` sends its rows: the file of the scenario's output.format (trajectory.csv or
// trajectory.npy, streamed to a temporary file in the run folder) and, if given, another sink
// (the rows kept for the pictures), both fed by one writer thread through a ring of raw doubles
// (threaded_row_sink.hpp), so that the loop never formats a number.
#pragma once

#include <filesystem>
#include <optional>

#include "pera/io/trajectory_csv_writer.hpp"
#include "pera/io/trajectory_npy_writer.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/sim/threaded_row_sink.hpp"

namespace pera::io {

class TrajectoryStream {
 public:
  /// Opens the temporary file in `folder` (OutputError) and starts the writer thread for rows of
  /// `columns`. `also`, if not null, gets every row after the file, on the writer thread, and
  /// must outlive finish().
  TrajectoryStream(const std::filesystem::path& folder, const scenario::Scenario& scenario,
                   const std::vector<std::string>& columns, sim::RowSink* also = nullptr);
  TrajectoryStream(const TrajectoryStream&) = delete;
  TrajectoryStream& operator=(const TrajectoryStream&) = delete;

  /// The loop's sink (RunSettings::rows).
  sim::RowSink& sink() { return *thread_; }

  /// Ends the writer thread once it has written every row, then finishes the file: ready for
  /// commit. Throws OutputError if a write failed or the writer thread stopped on an error.
  common::TempFile& finish();
  /// After finish().
  const sim::RowWriterTiming& timing() const { return thread_->timing(); }

 private:
  std::optional<TrajectoryCsvWriter> csv_;
  std::optional<TrajectoryNpyWriter> npy_;
  std::optional<sim::RowFanOut> both_;
  std::optional<sim::ThreadedRowSink> thread_;
};

}  // namespace pera::io
