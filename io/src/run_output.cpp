#include "pera/io/run_output.hpp"

#include "pera/common/number_text.hpp"

#include <filesystem>
#include <optional>

#include "pera/io/run_summary.hpp"
#include "pera/io/trajectory_csv_writer.hpp"
#include "pera/io/trajectory_npy_writer.hpp"

namespace pera::io {

namespace fs = std::filesystem;

const char* trajectory_file_name(scenario::TrajectoryFormat format) {
  return format == scenario::TrajectoryFormat::kNpy ? "trajectory.npy" : "trajectory.csv";
}

std::string format_trajectory_csv(const sim::RecordedTable& table) {
  std::string out;
  // ~12 characters a number: one allocation for the whole file.
  out.reserve((table.rows() + 1) * table.cols() * 13);
  append_csv_header(out, table.columns());
  for (std::size_t r = 0; r < table.rows(); ++r) append_csv_row(out, table.row(r), table.cols());
  return out;
}

std::string format_summary_yaml(const scenario::Scenario& scenario, const sim::Result& result) {
  return format_summary_yaml(run_summary(scenario, result));
}

std::string format_timing_yaml(const scenario::Scenario& scenario, const sim::Result& result,
                               const sim::RowWriterTiming* writer) {
  const double simulated = result.metrics.simulated_time;
  const double wall = result.wall_time_s;
  auto number = [](double x) { return common::format_number(x); };
  std::string s;
  s += "# pera run timing: varies from run to run (not part of the deterministic outputs).\n";
  s += "scenario: " + yaml_quoted(scenario.name) + "\n";
  s += "wall_time_s: " + number(wall) + "\n";
  s += "simulated_time_s: " + number(simulated) + "\n";
  s += "real_time_factor: " + number(wall > 0.0 ? simulated / wall : 0.0) + "\n";
  s += "ticks: " + std::to_string(result.metrics.ticks) + "\n";
  s += "ns_per_tick: " +
       number(result.metrics.ticks > 0 ? wall * 1e9 / static_cast<double>(result.metrics.ticks)
                                       : 0.0) +
       "\n";
  // The loop's thread: its wall time is wall_time_s above; the rows leave it as raw doubles.
  s += "loop:\n";
  s += "  wall_s: " + number(wall) + "\n";
  s += "  cpu_s: " + number(result.loop_cpu_time_s) + "\n";
  s += "  waited_for_writer_s: " + number(writer ? writer->loop_waited_s : 0.0) + "\n";
  if (!writer) {
    s += "writer: null  # the rows were written after the run, not streamed\n";
    return s;
  }
  // The writer thread: formatting and writing the rows, beside the loop.
  s += "writer:\n";
  s += std::string("  format: ") + word_of(scenario.output.format) + "\n";
  s += "  rows: " + std::to_string(writer->rows) + "\n";
  s += "  wall_s: " + number(writer->writer_wall_s) + "\n";
  s += "  cpu_s: " + number(writer->writer_cpu_s) + "\n";
  s += "  after_loop_s: " + number(writer->after_loop_s) + "\n";
  return s;
}

std::vector<std::string> commit_run_files(RunFolder& folder, const scenario::Scenario& scenario,
                                          const sim::Result& result, common::TempFile* trajectory,
                                          const sim::RowWriterTiming* writer) {
  const fs::path d = folder.path();
  const char* const trajectory_name = trajectory_file_name(scenario.output.format);
  std::optional<common::TempFile> in_memory;
  if (!trajectory) {
    in_memory.emplace(d / trajectory_name);
    const std::string bytes = scenario.output.format == scenario::TrajectoryFormat::kNpy
                                  ? format_trajectory_npy(result.trajectory)
                                  : format_trajectory_csv(result.trajectory);
    in_memory->write(bytes.data(), bytes.size());
    trajectory = &*in_memory;
  }
  std::vector<common::TempFile> files;
  auto add = [&](const char* name, const std::string& content) {
    files.emplace_back(d / name);
    files.back().write(content.data(), content.size());
  };
  add("scenario.yaml", scenario.resolved_yaml);
  add("summary.yaml", format_summary_yaml(scenario, result));
  add("timing.yaml", format_timing_yaml(scenario, result, writer));
  // Everything is written and only renames are left: take the lock for them.
  folder.lock();
  trajectory->commit();
  for (common::TempFile& f : files) f.commit();
  return {"scenario.yaml", "summary.yaml", "timing.yaml", trajectory_name};
}

void write_run_folder(const std::string& dir, const scenario::Scenario& scenario,
                      const sim::Result& result) {
  RunFolder folder = RunFolder::open_for_run(dir);
  const std::vector<std::string> written = commit_run_files(folder, scenario, result, nullptr);
  folder.commit_manifest(written, [](const std::string&) { return true; });
  folder.unlock();
}

}  // namespace pera::io
