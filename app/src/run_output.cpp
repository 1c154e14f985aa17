#include "pera/app/run_output.hpp"

#include "pera/common/number_text.hpp"

#include <filesystem>
#include <optional>

#include "pera/app/trajectory_csv_writer.hpp"

namespace pera::app {

namespace fs = std::filesystem;

std::string format_trajectory_csv(const RecordedTable& table) {
  std::string out;
  // ~12 characters a number: one allocation for the whole file.
  out.reserve((table.rows() + 1) * table.cols() * 13);
  append_csv_header(out, table.columns());
  for (std::size_t r = 0; r < table.rows(); ++r) append_csv_row(out, table.row(r), table.cols());
  return out;
}

namespace {

std::string yaml_list(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += common::format_number(v(i));
  }
  return s + "]";
}

std::string optional_number(const std::optional<double>& x) {
  return x ? common::format_number(*x) : std::string("null");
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
  const RunStatus& st = result.status;
  s += "status: " +
       std::string(st.completed     ? "completed"
                   : st.interrupted ? "interrupted"
                                    : "failed") +
       "\n";
  if (st.interrupted) {
    s += "interruption: " + yaml_quoted(st.message) + "\n";
    s += "interrupted_at_s: " + optional_number(st.failure_time) + "\n";
  } else if (!st.completed) {
    s += "failure: " + yaml_quoted(result.status.message) + "\n";
    s += "failure_time_s: " + optional_number(result.status.failure_time) + "\n";
  }
  s += "ticks: " + std::to_string(m.ticks) + "\n";
  s += "control_period_s: " + common::format_number(scenario.control_period) + "\n";
  s += "simulated_time_s: " + common::format_number(m.simulated_time) + "\n";
  s += "settle_time_s: " + common::format_number(m.settle_time) + "\n";
  s += "tracking_error:\n";
  // No tick at or after the settle time (a run stopped early): no figure, rather than zeros.
  const bool settled = m.ticks_after_settle > 0;
  s += "  max_abs_after_settle_rad: " +
       (settled ? yaml_list(m.max_abs_error_after_settle) : std::string("null")) + "\n";
  s += "  rms_after_settle_rad: " +
       (settled ? yaml_list(m.rms_error_after_settle) : std::string("null")) + "\n";
  s += "  max_abs_whole_run_rad: " + yaml_list(m.max_abs_error) + "\n";
  s += "torque:\n";
  s += "  limit_Nm: " + yaml_list(m.torque_limit) + "\n";
  s += "  max_abs_command_Nm: " + yaml_list(m.max_abs_command) + "\n";
  s += "  max_abs_applied_Nm: " + yaml_list(m.max_abs_torque) + "\n";
  s += "  max_command_to_limit: " + yaml_list(ratio) + "\n";
  s += "  clamp_count: " + yaml_list(clamps) + "\n";
  s += "  first_clamp_time_s: " + optional_number(m.first_clamp_time) + "\n";
  if (!m.lyapunov_recorded) {
    // Not evaluated (output.lyapunov: false): no figures rather than zeros.
    s += "lyapunov: null  # not recorded (output.lyapunov: false)\n";
  } else {
    s += "lyapunov:\n";
    s += "  initial_J: " + optional_number(m.lyapunov_initial) + "\n";
    s += "  final_J: " + optional_number(m.lyapunov_final) + "\n";
    s += "  max_rise_per_tick_J: " + common::format_number(m.lyapunov_max_rise) + "\n";
    s += "  max_rise_time_s: " + common::format_number(m.lyapunov_max_rise_time) + "\n";
    if (m.lyapunov_initial && *m.lyapunov_initial > 0.0) {
      s += "  max_rise_per_tick_relative: " +
           common::format_number(m.lyapunov_max_rise / *m.lyapunov_initial) + "\n";
    }
  }
  // A URDF plant's end stops (plant.joint_limits): how often and how deep the arm hit them.
  const plant::LimitContacts& c = result.limit_contacts;
  if (!c.steps.empty()) {
    Vector ticks(static_cast<Eigen::Index>(c.steps.size()));
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      ticks(static_cast<Eigen::Index>(i)) = static_cast<double>(c.steps[i]);
    }
    s += "joint_limits:\n";
    s += "  contact_ticks: " + yaml_list(ticks) + "\n";
    s += "  max_penetration_rad: " + yaml_list(c.max_penetration) + "\n";
  }
  if (result.certificate) s += format_certificate_summary_yaml(*result.certificate);
  return s;
}

std::string format_timing_yaml(const Scenario& scenario, const Result& result) {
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

std::vector<std::string> commit_run_files(RunFolder& folder, const Scenario& scenario,
                                          const Result& result, TempFile* trajectory) {
  const fs::path d = folder.path();
  std::optional<TempFile> in_memory;
  if (!trajectory) {
    in_memory.emplace(d / "trajectory.csv");
    const std::string csv = format_trajectory_csv(result.trajectory);
    in_memory->write(csv.data(), csv.size());
    trajectory = &*in_memory;
  }
  std::vector<TempFile> files;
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
  for (TempFile& f : files) f.commit();
  return {"scenario.yaml", "summary.yaml", "timing.yaml", "trajectory.csv"};
}

void write_run_folder(const std::string& dir, const Scenario& scenario, const Result& result) {
  RunFolder folder = RunFolder::open_for_run(dir);
  const std::vector<std::string> written = commit_run_files(folder, scenario, result, nullptr);
  folder.commit_manifest(written, [](const std::string&) { return true; });
  folder.unlock();
}

}  // namespace pera::app
