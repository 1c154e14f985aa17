// A run's summary as typed values, in the order summary.yaml lists them. summary.yaml, a sweep's
// records and runs.csv, Python's summary and the tune's objective are all read from it: no YAML
// text is formatted and parsed again between a run and a study.
#pragma once

#include <string>
#include <vector>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario.hpp"

namespace pera::io {

/// One value: a number, a count, null (a figure that does not exist, e.g. no tick after the
/// settle time), a truth value, a word (written bare: a status) or a text (written quoted).
struct SummaryValue {
  enum class Kind { kNumber, kCount, kNull, kBool, kWord, kText };
  Kind kind = Kind::kNull;
  double number = 0.0;  ///< kNumber, kCount; kBool: 1 or 0
  std::string text;     ///< kWord, kText

  static SummaryValue of(double x) { return {Kind::kNumber, x, {}}; }
  static SummaryValue count(long n) { return {Kind::kCount, static_cast<double>(n), {}}; }
  static SummaryValue null() { return {}; }
  static SummaryValue boolean(bool b) { return {Kind::kBool, b ? 1.0 : 0.0, {}}; }
  static SummaryValue word(std::string s) { return {Kind::kWord, 0.0, std::move(s)}; }
  static SummaryValue of_text(std::string s) { return {Kind::kText, 0.0, std::move(s)}; }

  /// As a cell: a number in its shortest round-trip text, a count in digits, nothing for null,
  /// "true" / "false", the word or the text as it is.
  std::string cell() const;
};

/// A key of the summary (a path, sections joined by '.': "torque.clamp_count") and its value:
/// one, or one per joint (a list).
struct SummaryField {
  std::string path;
  std::vector<SummaryValue> values;
  bool list = false;
  std::string comment;  ///< written after the value in summary.yaml ("# not recorded ...")
};

using RunSummary = std::vector<SummaryField>;

/// The summary of a run of `scenario` (its name, the metrics, the status, the contacts, the
/// certificate).
RunSummary run_summary(const scenario::Scenario& scenario, const sim::Result& result);

/// A double-quoted YAML scalar: quotes and backslashes escaped, line breaks and tabs as \n, \r,
/// \t (so that a key stays on one line).
std::string yaml_quoted(const std::string& text);

/// summary.yaml's text: deterministic (the same bytes for the same scenario and binary).
std::string format_summary_yaml(const RunSummary& summary);

/// One (key, value) per scalar, a list's entries as key[i], scenario and status left out: a
/// sweep record's metrics and runs.csv's columns.
std::vector<std::pair<std::string, SummaryValue>> flatten(const RunSummary& summary);

/// The number at `path` ("tracking_error.max_abs_after_settle_rad[1]" for a list entry), or
/// `missing` where there is none or it is null.
double summary_number(const std::vector<std::pair<std::string, SummaryValue>>& flat,
                      const std::string& path, double missing);

}  // namespace pera::io
