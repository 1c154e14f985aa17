#include "pera/app/run_output.hpp"

#include "pera/app/number_text.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace pera::app {

std::string format_trajectory_csv(const RecordedTable& table) {
  std::string out;
  const std::size_t cols = table.cols();
  // ~12 characters a number: one allocation for the whole file.
  out.reserve((table.rows() + 1) * cols * 13);
  for (std::size_t c = 0; c < cols; ++c) {
    if (c) out += ',';
    out += table.columns()[c];
  }
  out += '\n';
  char buf[32];
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double* row = table.row(r);
    for (std::size_t c = 0; c < cols; ++c) {
      if (c) out += ',';
      const auto res = std::to_chars(buf, buf + sizeof buf, row[c]);
      out.append(buf, res.ptr);
    }
    out += '\n';
  }
  return out;
}

namespace {

std::string yaml_list(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += format_number(v(i));
  }
  return s + "]";
}

std::string optional_number(const std::optional<double>& x) {
  return x ? format_number(*x) : std::string("null");
}

std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string format_summary_yaml(const Scenario& scenario, const Result& result) {
  const RunMetrics& m = result.metrics;
  const int n = static_cast<int>(m.max_abs_error.size());
  Vector ratio(n);
  Vector clamps(n);
  for (int i = 0; i < n; ++i) {
    ratio(i) = m.max_abs_command(i) / m.torque_limit(i);
    clamps(i) = static_cast<double>(m.clamp_count[static_cast<std::size_t>(i)]);
  }
  std::string s;
  s += "# pera run summary: deterministic figures of one run (units: SI, angles in rad).\n";
  s += "scenario: " + yaml_quoted(scenario.name) + "\n";
  s += "status: " + std::string(result.status.completed ? "completed" : "failed") + "\n";
  if (!result.status.completed) {
    s += "failure: " + yaml_quoted(result.status.message) + "\n";
    s += "failure_time_s: " + optional_number(result.status.failure_time) + "\n";
  }
  s += "ticks: " + std::to_string(m.ticks) + "\n";
  s += "control_period_s: " + format_number(scenario.control_period) + "\n";
  s += "simulated_time_s: " + format_number(m.simulated_time) + "\n";
  s += "settle_time_s: " + format_number(m.settle_time) + "\n";
  s += "tracking_error:\n";
  s += "  max_abs_after_settle_rad: " + yaml_list(m.max_abs_error_after_settle) + "\n";
  s += "  rms_after_settle_rad: " + yaml_list(m.rms_error_after_settle) + "\n";
  s += "  max_abs_whole_run_rad: " + yaml_list(m.max_abs_error) + "\n";
  s += "torque:\n";
  s += "  limit_Nm: " + yaml_list(m.torque_limit) + "\n";
  s += "  max_abs_command_Nm: " + yaml_list(m.max_abs_command) + "\n";
  s += "  max_abs_applied_Nm: " + yaml_list(m.max_abs_torque) + "\n";
  s += "  max_command_to_limit: " + yaml_list(ratio) + "\n";
  s += "  clamp_count: " + yaml_list(clamps) + "\n";
  s += "  first_clamp_time_s: " + optional_number(m.first_clamp_time) + "\n";
  s += "lyapunov:\n";
  s += "  initial_J: " + optional_number(m.lyapunov_initial) + "\n";
  s += "  final_J: " + optional_number(m.lyapunov_final) + "\n";
  s += "  max_rise_per_tick_J: " + format_number(m.lyapunov_max_rise) + "\n";
  s += "  max_rise_time_s: " + format_number(m.lyapunov_max_rise_time) + "\n";
  if (m.lyapunov_initial && *m.lyapunov_initial > 0.0) {
    s += "  max_rise_per_tick_relative: " +
         format_number(m.lyapunov_max_rise / *m.lyapunov_initial) + "\n";
  }
  return s;
}

std::string format_timing_yaml(const Scenario& scenario, const Result& result) {
  const double simulated = result.metrics.simulated_time;
  const double wall = result.wall_time_s;
  std::string s;
  s += "# pera run timing: varies from run to run (not part of the deterministic outputs).\n";
  s += "scenario: " + yaml_quoted(scenario.name) + "\n";
  s += "wall_time_s: " + format_number(wall) + "\n";
  s += "simulated_time_s: " + format_number(simulated) + "\n";
  s += "real_time_factor: " + format_number(wall > 0.0 ? simulated / wall : 0.0) + "\n";
  s += "ticks: " + std::to_string(result.metrics.ticks) + "\n";
  s += "ns_per_tick: " +
       format_number(result.metrics.ticks > 0
                         ? wall * 1e9 / static_cast<double>(result.metrics.ticks)
                         : 0.0) +
       "\n";
  return s;
}

void write_run_folder(const std::string& dir, const Scenario& scenario, const Result& result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the run folder " + dir + ": " + ec.message());
  const std::filesystem::path d(dir);
  write_file_atomically((d / "scenario.yaml").string(), scenario.resolved_yaml);
  write_file_atomically((d / "trajectory.csv").string(), format_trajectory_csv(result.trajectory));
  write_file_atomically((d / "summary.yaml").string(), format_summary_yaml(scenario, result));
  write_file_atomically((d / "timing.yaml").string(), format_timing_yaml(scenario, result));
}

}  // namespace pera::app
