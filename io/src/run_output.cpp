#include "pera/io/run_output.hpp"

#include "pera/common/number_text.hpp"

#include <filesystem>
#include <optional>

#include "pera/io/run_summary.hpp"
#include "pera/io/trajectory_csv_writer.hpp"

namespace pera::io {

namespace fs = std::filesystem;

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

std::string format_timing_yaml(const scenario::Scenario& scenario, const sim::Result& result) {
  const double simulated = result.metrics.simulated_time;
  const double wall = result.wall_time_s;
  std::string s;
  s += "# pera run timing: varies from run to run (not part of the deterministic outputs).\n";
  s += "scenario: " + yaml_quoted(scenario.name) + "\n";
  s += "wall_time_s: " + common::format_number(wall) + "\n";
  s += "simulated_time_s: " + common::format_number(simulated) + "\n";
  s += "real_time_factor: " + common::format_number(wall > 0.0 ? simulated / wall : 0.0) + "\n";
  s += "ticks: " + std::to_string(result.metrics.ticks) + "\n";
  s += "ns_per_tick: " +
       common::format_number(result.metrics.ticks > 0
                                 ? wall * 1e9 / static_cast<double>(result.metrics.ticks)
                                 : 0.0) +
       "\n";
  return s;
}

std::vector<std::string> commit_run_files(RunFolder& folder, const scenario::Scenario& scenario,
                                          const sim::Result& result, common::TempFile* trajectory) {
  const fs::path d = folder.path();
  std::optional<common::TempFile> in_memory;
  if (!trajectory) {
    in_memory.emplace(d / "trajectory.csv");
    const std::string csv = format_trajectory_csv(result.trajectory);
    in_memory->write(csv.data(), csv.size());
    trajectory = &*in_memory;
  }
  std::vector<common::TempFile> files;
  auto add = [&](const char* name, const std::string& content) {
    files.emplace_back(d / name);
    files.back().write(content.data(), content.size());
  };
  add("scenario.yaml", scenario.resolved_yaml);
  add("summary.yaml", format_summary_yaml(scenario, result));
  add("timing.yaml", format_timing_yaml(scenario, result));
  // Everything is written and only renames are left: take the lock for them.
  folder.lock();
  trajectory->commit();
  for (common::TempFile& f : files) f.commit();
  return {"scenario.yaml", "summary.yaml", "timing.yaml", "trajectory.csv"};
}

void write_run_folder(const std::string& dir, const scenario::Scenario& scenario,
                      const sim::Result& result) {
  RunFolder folder = RunFolder::open_for_run(dir);
  const std::vector<std::string> written = commit_run_files(folder, scenario, result, nullptr);
  folder.commit_manifest(written, [](const std::string&) { return true; });
  folder.unlock();
}

}  // namespace pera::io
