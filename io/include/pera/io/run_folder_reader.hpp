// Reading a finished run folder back, as pera wrote it: its recorded table (trajectory.csv or
// trajectory.npy, whichever the folder holds) and the figures of its summary.yaml. Nothing is
// simulated and nothing is written; `pera compare` and a user's own program (docs/cpp_api.md)
// read runs through it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pera/sim/recorded_table.hpp"

namespace pera::io {

/// One figure of a pera YAML file (summary.yaml, timing.yaml): its key path, sections joined by
/// '.' ("torque.clamp_count"), and its value as YAML text ("[0, 0, 0]", "null", "completed",
/// "\"paper_simulation\"" for a quoted text).
struct YamlFigure {
  std::string key;
  std::string text;
};

/// The figures of `path`, in the file's order (a mapping of scalars, lists and sections, at most
/// 1 MiB). Throws std::runtime_error naming the file (and the line, for bad YAML).
std::vector<YamlFigure> read_yaml_figures(const std::string& path);

/// The figure at `key`, or null.
const YamlFigure* find_figure(const std::vector<YamlFigure>& figures, const std::string& key);

/// A finished run folder.
struct FinishedRun {
  std::string dir;
  std::string trajectory_file;           ///< the file the table was read from (a path in dir)
  sim::RecordedTable trajectory;         ///< its rows: t_s, q1_rad, ... (docs/run_outputs.md)
  std::vector<YamlFigure> summary;       ///< summary.yaml's figures
  std::string status;                    ///< completed, failed or interrupted
  std::vector<std::string> joint_names;  ///< summary.yaml's joint_names (empty if it has none)

  /// The number at `key` ("ticks", "tracking_error.max_abs_whole_run_rad[1]": a list's entry
  /// counted from 0), or nothing when there is no such figure, it is null or not a number.
  std::optional<double> number(const std::string& key) const;
  /// The numbers of the list at `key` (empty when there is none; NaN for an entry that is not a
  /// number, e.g. null).
  std::vector<double> numbers(const std::string& key) const;
};

/// Reads `dir`: a pera run folder (it has a manifest, io/run_folder.hpp) with summary.yaml and
/// trajectory.npy or trajectory.csv (the .npy first when both are there). Throws
/// std::runtime_error naming the folder or file for what is missing or not pera's.
FinishedRun read_run_folder(const std::string& dir);

}  // namespace pera::io
