// A sweep's outputs from its records: runs.csv (a row a run), summary.yaml (the counts, the
// worst completed run, the first failed and invalid ones), worst.yaml and failed.yaml (scenarios
// that rerun those runs), the plots.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "pera/common/atomic_file.hpp"
#include "pera/common/number_text.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/io/run_figures.hpp"
#include "pera/studies/sweep.hpp"

namespace pera::studies {
namespace {

namespace fs = std::filesystem;

// A completed run's max |error| after settle over the joints (a non-finite one as infinity: it
// is worse than any number); infinity for a run that did not complete.
double headline(const SweepRecord& r) {
  if (r.status != "completed") return INFINITY;
  double worst = 0.0;
  bool any = false;
  for (const auto& [k, v] : r.metrics) {
    if (k.rfind("tracking_error.max_abs_after_settle_rad[", 0) == 0) {
      any = true;
      const double x = std::strtod(v.c_str(), nullptr);
      worst = std::isnan(x) ? INFINITY : std::max(worst, x);
    }
  }
  return any ? worst : INFINITY;
}

// The sweep's pass bound: the base scenario's metrics.error_threshold (0.05 rad by default).
double threshold_of(const SweepSpec& spec) {
  return spec.base_setup ? spec.base_setup->scenario().error_threshold : kSweepErrorBound;
}

bool passed(const SweepRecord& r, double threshold) {
  if (!(headline(r) < threshold)) return false;
  for (const auto& [k, v] : r.metrics) {
    if (k.rfind("torque.clamp_count[", 0) == 0 && v != "0") return false;
  }
  return true;
}

// The runs of each status and those that pass, as summary.yaml and the printed lines give them.
struct SweepCounts {
  long completed = 0, failed = 0, invalid = 0, passed = 0;
};

SweepCounts count_records(const SweepSpec& spec, const std::vector<SweepRecord>& records) {
  SweepCounts c;
  const double threshold = threshold_of(spec);
  for (const SweepRecord& r : records) {
    c.completed += r.status == "completed";
    c.failed += r.status == "failed";
    c.invalid += r.status == "invalid";
    c.passed += passed(r, threshold);
  }
  return c;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The worst run is the worst completed one (the largest headline; the first of equals): a failed
// run has no error to compare, and is reported as the first failed run instead. -1 if no run
// completed.
long worst_completed(const std::vector<SweepRecord>& records) {
  long worst = -1;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status != "completed") continue;
    if (worst < 0 || headline(records[i]) > headline(records[static_cast<std::size_t>(worst)])) {
      worst = static_cast<long>(i);
    }
  }
  return worst;
}

// The index of the first record with this status, -1 if none.
long first_with_status(const std::vector<SweepRecord>& records, const std::string& status) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status == status) return static_cast<long>(i);
  }
  return -1;
}

std::string metric_of(const SweepRecord& r, const std::string& key) {
  for (const auto& [k, v] : r.metrics) {
    if (k == key) return v;
  }
  return "";
}

void emit_parameters(YAML::Emitter& out, const SweepSpec& spec, long run) {
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  const std::vector<std::string> values = spec.values(run);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    out << YAML::Key << spec.parameters[k].key << YAML::Value << YAML::Load(values[k]);
  }
  out << YAML::EndMap;
}

// summary.yaml's entry for the first failed or invalid run: its index, why, its parameters.
void emit_first(YAML::Emitter& out, const SweepSpec& spec, const std::vector<SweepRecord>& records,
                const std::string& status, const std::string& key) {
  const long i = first_with_status(records, status);
  if (i < 0) return;
  const SweepRecord& r = records[static_cast<std::size_t>(i)];
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "run" << YAML::Value << r.run;
  out << YAML::Key << "failure" << YAML::Value << metric_of(r, "failure");
  emit_parameters(out, spec, r.run);
  out << YAML::EndMap;
}

// A scenario that reruns run `run` (worst.yaml, failed.yaml) into dir/name; a stale one from an
// earlier sweep into the folder is removed when there is no such run.
void write_rerun_file(const SweepSpec& spec, long run, const fs::path& dir, const std::string& name,
                      const std::string& what) {
  const fs::path path = dir / (name + ".yaml");
  if (run < 0) {
    std::error_code ec;
    fs::remove(path, ec);
    return;
  }
  std::vector<scenario::Override> set;
  for (const std::string& o : spec.overrides(run)) set.push_back({o});
  common::write_file_atomically(
      path.string(),
      standalone_scenario(spec.base, set, spec.base_setup->scenario().name + "_sweep_" + name,
                          what + " of the sweep " + spec.source + " (run " + std::to_string(run) +
                              "): pera run " + name + ".yaml"));
}

// A value's entries when it is a list ("[1, 2.5, 3]" -> 1, 2.5, 3; an entry that is not a scalar as
// its flow text), none for a scalar.
std::vector<std::string> list_entries(const std::string& yaml) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception&) {
    return {};
  }
  std::vector<std::string> out;
  if (!node.IsSequence()) return out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (node[i].IsScalar()) {
      out.push_back(node[i].Scalar());
    } else {
      YAML::Emitter e;
      e << YAML::Flow << node[i];
      out.emplace_back(e.c_str());
    }
  }
  return out;
}

// How many key[i] columns each parameter gets: the most entries its value has in any run (0 for
// a scalar parameter).
std::vector<std::size_t> entry_columns(const SweepSpec& spec,
                                       const std::vector<SweepRecord>& records) {
  std::vector<std::size_t> width(spec.parameters.size(), 0);
  for (const SweepRecord& r : records) {
    const std::vector<std::string> values = spec.values(r.run);
    for (std::size_t k = 0; k < values.size() && k < width.size(); ++k) {
      width[k] = std::max(width[k], list_entries(values[k]).size());
    }
  }
  return width;
}

}  // namespace

std::string format_runs_csv(const SweepSpec& spec, const std::vector<SweepRecord>& records) {
  // The metric columns: every key any run has, in the order they first appear (runs in order).
  std::vector<std::string> keys;
  std::map<std::string, std::size_t> index;
  for (const SweepRecord& r : records) {
    for (const auto& kv : r.metrics) {
      if (index.emplace(kv.first, keys.size()).second) keys.push_back(kv.first);
    }
  }
  std::string out = "run";
  // Cells appended in place ("," then the cell): a temporary "," + cell trips a false
  // -Wrestrict in GCC 12's std::string.
  auto cell = [&out](const std::string& text) {
    out += ',';
    out += csv_cell(text);
  };
  // A vector parameter: its flow text (the column runs.csv always had), then one column an
  // entry, key[0].. (counted from 0, as the key paths and the metrics: docs/run_outputs.md).
  const std::vector<std::size_t> width = entry_columns(spec, records);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    cell(spec.parameters[k].key);
    for (std::size_t i = 0; i < width[k]; ++i) {
      std::string name = spec.parameters[k].key;
      name += '[';
      name += std::to_string(i);
      name += ']';
      cell(name);
    }
  }
  cell("status");
  for (const std::string& k : keys) cell(k);
  out += '\n';
  for (const SweepRecord& r : records) {
    out += std::to_string(r.run);
    const std::vector<std::string> values = spec.values(r.run);
    for (std::size_t k = 0; k < values.size(); ++k) {
      cell(values[k]);
      const std::vector<std::string> entries = list_entries(values[k]);
      for (std::size_t i = 0; i < width[k]; ++i) cell(i < entries.size() ? entries[i] : "");
    }
    cell(r.status);
    std::vector<const std::string*> row(keys.size(), nullptr);
    for (const auto& kv : r.metrics) row[index[kv.first]] = &kv.second;
    for (const std::string* v : row) cell(v ? *v : std::string());
    out += '\n';
  }
  return out;
}

std::string format_sweep_summary(const SweepSpec& spec, const std::vector<SweepRecord>& records) {
  const SweepCounts counts = count_records(spec, records);
  const std::string bound = common::format_number(threshold_of(spec));
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "runs" << YAML::Value << static_cast<long>(records.size());
  out << YAML::Key << "completed" << YAML::Value << counts.completed;
  out << YAML::Key << "failed" << YAML::Value << counts.failed;
  out << YAML::Key << "invalid" << YAML::Value << counts.invalid;
  out << YAML::Key << "passed" << YAML::Value << counts.passed;
  out << YAML::Key << "pass_rule" << YAML::Value
      << "completed, max |error| after settle below " + bound +
             " rad on every joint, no clamped tick";
  out << YAML::Key << "error_threshold_rad" << YAML::Value << bound;
  out << YAML::Key << "worst" << YAML::Value;
  if (const long w = worst_completed(records); w >= 0) {
    const SweepRecord& worst = records[static_cast<std::size_t>(w)];
    out << YAML::BeginMap;
    out << YAML::Key << "run" << YAML::Value << worst.run;
    const double h = headline(worst);
    out << YAML::Key << "max_abs_error_after_settle_rad" << YAML::Value;
    if (std::isfinite(h)) {
      out << common::format_number(h);
    } else {
      out << YAML::Null;
    }
    emit_parameters(out, spec, worst.run);
    out << YAML::EndMap;
  } else {
    out << YAML::Null;  // no run completed: nothing to compare
  }
  emit_first(out, spec, records, "failed", "first_failed");
  emit_first(out, spec, records, "invalid", "first_invalid");
  out << YAML::EndMap;
  return "# pera sweep summary: the runs' metrics are in runs.csv; worst.yaml reruns the worst "
         "completed run, failed.yaml the first failed one.\n" +
         std::string(out.c_str()) + "\n";
}

std::vector<std::string> write_sweep_outputs(const SweepSpec& spec,
                                             const std::vector<SweepRecord>& records,
                                             const std::string& dir_text) {
  const fs::path dir(dir_text);
  const std::string shown = common::without_control_characters(dir_text);  // as printed
  common::write_file_atomically((dir / "runs.csv").string(), format_runs_csv(spec, records));
  common::write_file_atomically((dir / "summary.yaml").string(),
                                format_sweep_summary(spec, records));
  // worst.yaml and failed.yaml: the base scenario with that run's values, its URDFs and a csv
  // trajectory's file as absolute paths so that it runs from wherever the folder is. An invalid
  // run gets none: its values make no scenario (summary.yaml says why).
  const long worst = worst_completed(records);
  const long failed = first_with_status(records, "failed");
  const long invalid = first_with_status(records, "invalid");
  write_rerun_file(spec, worst, dir, "worst", "The worst completed run");
  write_rerun_file(spec, failed, dir, "failed", "The first failed run");
  const SweepCounts counts = count_records(spec, records);
  std::string line = std::to_string(records.size()) + " runs, " + std::to_string(counts.passed) +
                     " passed (below " + common::format_number(threshold_of(spec)) +
                     " rad after settle, no clamping); ";
  line += worst >= 0 ? "worst: run " + std::to_string(worst) + " (" + shown + "/worst.yaml)"
                     : std::string("no run completed");
  std::vector<std::string> lines{line};
  if (failed >= 0) {
    lines.push_back(std::to_string(counts.failed) + " failed; the first, run " +
                    std::to_string(failed) + ", reruns with " + shown + "/failed.yaml");
  }
  if (invalid >= 0) {
    lines.push_back(std::to_string(counts.invalid) + " invalid (values that make no scenario); " +
                    "the first, run " + std::to_string(invalid) + ": " +
                    common::without_control_characters(
                        metric_of(records[static_cast<std::size_t>(invalid)], "failure")));
  }
  const io::FiguresOutcome plots = io::make_sweep_plots(dir_text);
  lines.push_back(common::without_control_characters(plots.message));
  return lines;
}

}  // namespace pera::studies
