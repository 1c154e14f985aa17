#include "pera/io/run_summary.hpp"

#include <type_traits>

#include "pera/common/number_text.hpp"
#include "pera/io/run_purpose.hpp"
#include "pera/scenario/scenario_setup.hpp"

namespace pera::io {

std::string SummaryValue::cell() const {
  switch (kind) {
    case Kind::kNumber:
      return common::format_number(number);
    case Kind::kCount:
      return std::to_string(static_cast<long>(number));
    case Kind::kNull:
      return "";  // an empty cell (runs.csv), as a YAML reader gives a null
    case Kind::kBool:
      return number != 0.0 ? "true" : "false";
    case Kind::kWord:
      return text;
    case Kind::kText: {
      // One line: a record file holds a value a line, and a YAML reader folds a line break of a
      // quoted scalar into a space too.
      std::string line = text;
      for (char& c : line) {
        if (c == '\n' || c == '\r') c = ' ';
      }
      return line;
    }
  }
  return "";
}

namespace {

SummaryField scalar(std::string path, SummaryValue v, std::string comment = {}) {
  return {std::move(path), {std::move(v)}, false, std::move(comment)};
}

SummaryField list(std::string path, const Vector& v) {
  SummaryField f{std::move(path), {}, true, {}};
  for (Eigen::Index i = 0; i < v.size(); ++i) f.values.push_back(SummaryValue::of(v(i)));
  return f;
}

// A count per joint: written in digits, an int in Python (not a number that happens to be whole).
SummaryField count_list(std::string path, const Vector& v) {
  SummaryField f{std::move(path), {}, true, {}};
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    f.values.push_back(SummaryValue::count(static_cast<long>(v(i))));
  }
  return f;
}

SummaryValue optional_number(const std::optional<double>& x) {
  return x ? SummaryValue::of(*x) : SummaryValue::null();
}

template <class T>
SummaryField optional_list(std::string path, const std::vector<std::optional<T>>& v) {
  SummaryField f{std::move(path), {}, true, {}};
  for (const std::optional<T>& x : v) {
    if (!x) {
      f.values.push_back(SummaryValue::null());
    } else if constexpr (std::is_integral_v<T>) {
      f.values.push_back(SummaryValue::count(static_cast<long>(*x)));
    } else {
      f.values.push_back(SummaryValue::of(*x));
    }
  }
  return f;
}

// The error's oscillation after the settle time (sim/error_spectrum.hpp).
void add_oscillation(const scenario::Scenario& scenario, const sim::RunMetrics& m, RunSummary& s) {
  if (m.oscillation.empty()) {
    s.push_back(scalar("oscillation", SummaryValue::null(),
                       "# too few ticks after the settle time for a spectrum"));
    return;
  }
  const auto n = static_cast<Eigen::Index>(m.oscillation.size());
  Vector f(n), a(n), share(n);
  SummaryField oscillates{"oscillation.oscillates", {}, true, {}};
  const std::vector<bool> oscillating = oscillating_joints(scenario, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const sim::JointOscillation& o = m.oscillation[static_cast<std::size_t>(i)];
    f(i) = o.frequency;
    a(i) = o.amplitude;
    share(i) = o.share;
    oscillates.values.push_back(SummaryValue::boolean(oscillating[static_cast<std::size_t>(i)]));
  }
  s.push_back(scalar("oscillation.band_above_Hz", SummaryValue::of(m.oscillation_cut)));
  s.push_back(scalar("oscillation.floor_rms_rad", SummaryValue::of(oscillation_floor(scenario))));
  s.push_back(list("oscillation.frequency_Hz", f));
  s.push_back(list("oscillation.amplitude_rms_rad", a));
  s.push_back(list("oscillation.variance_share", share));
  s.push_back(std::move(oscillates));
}

// The Lyapunov function's course, and its bound after the settle time (run_purpose.hpp).
void add_lyapunov(const sim::RunMetrics& m, const RunPurpose& p, RunSummary& s) {
  if (!m.lyapunov_recorded) {
    // Not evaluated (output.lyapunov: false): no figures rather than zeros.
    s.push_back(
        scalar("lyapunov", SummaryValue::null(), "# not recorded (output.lyapunov: false)"));
  } else {
    s.push_back(scalar("lyapunov.initial_J", optional_number(m.lyapunov_initial)));
    s.push_back(scalar("lyapunov.final_J", optional_number(m.lyapunov_final)));
    s.push_back(scalar("lyapunov.max_rise_per_tick_J", SummaryValue::of(m.lyapunov_max_rise)));
    s.push_back(scalar("lyapunov.max_rise_time_s", SummaryValue::of(m.lyapunov_max_rise_time)));
    if (m.lyapunov_initial && *m.lyapunov_initial > 0.0) {
      s.push_back(scalar("lyapunov.max_rise_per_tick_relative",
                         SummaryValue::of(m.lyapunov_max_rise / *m.lyapunov_initial)));
    }
    s.push_back(scalar("lyapunov.bound_after_settle_J", optional_number(p.lyapunov_bound)));
    s.push_back(scalar("lyapunov.above_bound", p.lyapunov_above_bound
                                                   ? SummaryValue::boolean(*p.lyapunov_above_bound)
                                                   : SummaryValue::null()));
  }
}

// Whether the run did what it was for (run_purpose.hpp).
void add_purpose(const scenario::Scenario& scenario, const RunPurpose& p, RunSummary& s) {
  s.push_back(scalar("purpose.met", SummaryValue::boolean(p.met)));
  s.push_back(scalar("purpose.error_threshold_rad", SummaryValue::of(scenario.error_threshold)));
  if (p.error_above_threshold.empty()) {
    s.push_back(scalar("purpose.error_above_threshold", SummaryValue::null()));
  } else {
    SummaryField f{"purpose.error_above_threshold", {}, true, {}};
    for (bool b : p.error_above_threshold) f.values.push_back(SummaryValue::boolean(b));
    s.push_back(std::move(f));
  }
}

// The law's per-joint loops (docs/loop_analysis.md).
void add_loop(const sim::LoopRunSummary& l, RunSummary& s) {
  if (!l.note.empty()) {
    s.push_back(scalar("loop_analysis", SummaryValue::null(), "# " + l.note));
    return;
  }
  s.push_back(list("loop_analysis.model_spectral_radius_max", l.model_radius_max));
  s.push_back(list("loop_analysis.model_spectral_radius_min", l.model_radius_min));
  s.push_back(list("loop_analysis.plant_spectral_radius_max", l.plant_radius_max));
  s.push_back(list("loop_analysis.plant_spectral_radius_min", l.plant_radius_min));
  s.push_back(optional_list("loop_analysis.delay_margin_ticks", l.delay_margin_ticks));
  s.push_back(optional_list("loop_analysis.inertia_factor_low", l.inertia_factor_low));
  s.push_back(optional_list("loop_analysis.inertia_factor_high", l.inertia_factor_high));
}

// The whole arm's closed loop, when metrics.coupled_loop asked for it (else nothing: the
// summaries of the runs that did not ask keep their bytes).
void add_coupled(const sim::CoupledRunSummary& c, RunSummary& s) {
  if (!c.requested) return;
  if (!c.growth_per_tick) {
    s.push_back(scalar("coupled_loop", SummaryValue::null(), "# " + c.note));
    return;
  }
  s.push_back(scalar("coupled_loop.growth_per_tick", SummaryValue::of(*c.growth_per_tick)));
  s.push_back(scalar("coupled_loop.window", SummaryValue::word(c.window)));
  s.push_back(scalar("coupled_loop.window_ticks", SummaryValue::count(c.ticks)));
  s.push_back(scalar("coupled_loop.delay_ticks", SummaryValue::count(c.delay_ticks)));
  if (c.at_rest) s.push_back(scalar("coupled_loop.at_rest", SummaryValue::boolean(*c.at_rest)));
}

// The joints in q order: what q1_rad.. of trajectory.csv and [0].. of the lists stand for.
SummaryField joint_names_field(const scenario::Scenario& scenario) {
  SummaryField names{"joint_names", {}, true, {}};
  for (std::string& name : scenario::joint_names(scenario)) {
    names.values.push_back(SummaryValue::of_text(std::move(name)));
  }
  return names;
}

std::string yaml_text(const SummaryValue& v) {
  if (v.kind == SummaryValue::Kind::kNull) return "null";
  return v.kind == SummaryValue::Kind::kText ? yaml_quoted(v.text) : v.cell();
}

}  // namespace

std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

RunSummary run_summary(const scenario::Scenario& scenario, const sim::Result& result) {
  const sim::RunMetrics& m = result.metrics;
  const RunPurpose purpose = run_purpose(scenario, result);
  const int n = static_cast<int>(m.max_abs_error.size());
  Vector ratio(n);
  Vector clamps(n);
  for (int i = 0; i < n; ++i) {
    ratio(i) = m.max_abs_command(i) / m.torque_limit(i);
    clamps(i) = static_cast<double>(m.clamp_count[static_cast<std::size_t>(i)]);
  }
  RunSummary s;
  s.push_back(scalar("scenario", SummaryValue::of_text(scenario.name)));
  s.push_back(joint_names_field(scenario));
  const sim::RunStatus& st = result.status;
  s.push_back(scalar("status", SummaryValue::word(st.completed     ? "completed"
                                                  : st.interrupted ? "interrupted"
                                                                   : "failed")));
  if (st.interrupted) {
    s.push_back(scalar("interruption", SummaryValue::of_text(st.message)));
    s.push_back(scalar("interrupted_at_s", optional_number(st.failure_time)));
  } else if (!st.completed) {
    s.push_back(scalar("failure", SummaryValue::of_text(st.message)));
    s.push_back(scalar("failure_time_s", optional_number(st.failure_time)));
  }
  s.push_back(scalar("ticks", SummaryValue::count(m.ticks)));
  s.push_back(scalar("control_period_s", SummaryValue::of(scenario.control_period)));
  s.push_back(scalar("simulated_time_s", SummaryValue::of(m.simulated_time)));
  s.push_back(scalar("settle_time_s", SummaryValue::of(m.settle_time)));
  // No tick at or after the settle time (a run stopped early): no figure, rather than zeros.
  if (m.ticks_after_settle > 0) {
    s.push_back(list("tracking_error.max_abs_after_settle_rad", m.max_abs_error_after_settle));
    s.push_back(list("tracking_error.rms_after_settle_rad", m.rms_error_after_settle));
  } else {
    s.push_back(scalar("tracking_error.max_abs_after_settle_rad", SummaryValue::null()));
    s.push_back(scalar("tracking_error.rms_after_settle_rad", SummaryValue::null()));
  }
  s.push_back(list("tracking_error.max_abs_whole_run_rad", m.max_abs_error));
  s.push_back(list("torque.limit_Nm", m.torque_limit));
  s.push_back(list("torque.max_abs_command_Nm", m.max_abs_command));
  s.push_back(list("torque.max_abs_applied_Nm", m.max_abs_torque));
  s.push_back(list("torque.max_command_to_limit", ratio));
  s.push_back(count_list("torque.clamp_count", clamps));
  s.push_back(scalar("torque.first_clamp_time_s", optional_number(m.first_clamp_time)));
  s.push_back(list("torque.sign_flips_per_s_after_settle", m.sign_flips_per_second));
  add_oscillation(scenario, m, s);
  add_lyapunov(m, purpose, s);
  // A URDF plant's end stops (plant.joint_limits): how often and how deep the arm hit them.
  const plant::LimitContacts& c = result.limit_contacts;
  if (!c.steps.empty()) {
    Vector ticks(static_cast<Eigen::Index>(c.steps.size()));
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      ticks(static_cast<Eigen::Index>(i)) = static_cast<double>(c.steps[i]);
    }
    s.push_back(count_list("joint_limits.contact_ticks", ticks));
    s.push_back(list("joint_limits.max_penetration_rad", c.max_penetration));
  }
  if (const auto& cert = result.certificate) {
    s.push_back(scalar("certificate.tube_radius_rad", optional_number(cert->tube_radius)));
    s.push_back(scalar("certificate.max_error_rad", SummaryValue::of(cert->max_error)));
    s.push_back(scalar("certificate.stayed_in_tube",
                       cert->stayed_in_tube ? SummaryValue::boolean(*cert->stayed_in_tube)
                                            : SummaryValue::null()));
    // Only when the budget was reached: the summaries of exact certificates keep their bytes.
    if (cert->exact)
      s.push_back(scalar("certificate.bound_exact", SummaryValue::boolean(*cert->exact)));
    if (!cert->note.empty())
      s.push_back(scalar("certificate.note", SummaryValue::of_text(cert->note)));
  }
  if (result.loop) {
    add_loop(*result.loop, s);
    add_coupled(result.loop->coupled, s);
  }
  add_purpose(scenario, purpose, s);
  return s;
}

std::string format_summary_yaml(const RunSummary& summary) {
  std::string s =
      "# pera run summary: deterministic figures of one run (units: SI, angles in rad).\n";
  std::string section;  // the section whose keys are being written ("" at the top)
  for (const SummaryField& f : summary) {
    const std::size_t dot = f.path.find('.');
    std::string key = f.path;
    if (dot == std::string::npos) {
      section.clear();
    } else {
      const std::string sec = f.path.substr(0, dot);
      if (sec != section) s += sec + ":\n";
      section = sec;
      key = "  " + f.path.substr(dot + 1);
    }
    s += key + ": ";
    if (f.list) {
      s += "[";
      for (std::size_t i = 0; i < f.values.size(); ++i)
        s += (i ? ", " : "") + yaml_text(f.values[i]);
      s += "]";
    } else {
      s += yaml_text(f.values.front());
    }
    if (!f.comment.empty()) s += "  " + f.comment;
    s += "\n";
  }
  return s;
}

std::vector<std::pair<std::string, SummaryValue>> flatten(const RunSummary& summary) {
  std::vector<std::pair<std::string, SummaryValue>> out;
  for (const SummaryField& f : summary) {
    if (f.path == "scenario" || f.path == "status") continue;
    if (!f.list) {
      out.emplace_back(f.path, f.values.front());
      continue;
    }
    for (std::size_t i = 0; i < f.values.size(); ++i) {
      out.emplace_back(f.path + "[" + std::to_string(i) + "]", f.values[i]);
    }
  }
  return out;
}

double summary_number(const std::vector<std::pair<std::string, SummaryValue>>& flat,
                      const std::string& path, double missing) {
  for (const auto& [key, value] : flat) {
    if (key != path) continue;
    const bool numeric =
        value.kind == SummaryValue::Kind::kNumber || value.kind == SummaryValue::Kind::kCount;
    return numeric ? value.number : missing;
  }
  return missing;
}

}  // namespace pera::io
