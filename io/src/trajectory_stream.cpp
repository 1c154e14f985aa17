#include "pera/io/trajectory_stream.hpp"

#include "pera/io/run_output.hpp"

namespace pera::io {

TrajectoryStream::TrajectoryStream(const std::filesystem::path& folder,
                                   const scenario::Scenario& scenario,
                                   const std::vector<std::string>& columns, sim::RowSink* also) {
  common::TempFile file(folder / trajectory_file_name(scenario.output.format));
  sim::RowSink* writer = nullptr;
  if (scenario.output.format == scenario::TrajectoryFormat::kNpy) {
    writer = &npy_.emplace(std::move(file), columns);
  } else {
    writer = &csv_.emplace(std::move(file), columns);
  }
  sim::RowSink* downstream = writer;
  if (also != nullptr) downstream = &both_.emplace(std::vector<sim::RowSink*>{writer, also});
  thread_.emplace(*downstream, columns.size());
}

common::TempFile& TrajectoryStream::finish() {
  thread_->finish();
  // The file's own error first (a full disk): it says which file and why.
  common::TempFile& file = npy_ ? npy_->finish() : csv_->finish();
  if (thread_->failed()) {
    file.discard();
    throw common::OutputError("the recording stopped: " + thread_->error());
  }
  return file;
}

}  // namespace pera::io
