// Running a sweep (sweep_spec.hpp) and writing what it found.
//
// A sweep folder holds one record a run (records/run_NNNNNNN.txt: its status and the metrics of
// its summary.yaml, flattened), written as each run ends, and, once every run has a record,
// the sweep's outputs made from the records alone:
//   runs.csv      one row a run: run, one column per parameter (its key path), status, then the
//                 summary's metrics flattened with dots, vector entries as [i] (0-based)
//   summary.yaml  how many runs completed, failed, were invalid and passed (completed, max |error|
//                 after settle below the base's metrics.error_threshold, 0.05 rad by default, on
//                 every joint, no clamped tick); the worst
//                 completed run, the first failed and the first invalid run, with parameters
//   worst.yaml    a scenario that reproduces the worst completed run with `pera run`
//   failed.yaml   one that reproduces the first failed run (when a run failed)
//   plots/        each headline metric against each numeric parameter, the error histogram
// Because the outputs come from the records, a rerun resumes (runs with a record are not run
// again), and shards (--shard K/N: the runs i with i % N == K) merged give the same bytes as one
// process. The folder is a study folder (io/study_folder.hpp): claimed before the first run,
// held for the whole sweep, refused when it is someone else's.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pera/io/run_summary.hpp"
#include "pera/io/study_folder.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/sweep_spec.hpp"

namespace pera::studies {

/// The 0.05 rad bound of the paper's experiment, which a run must stay below to pass: the
/// default of metrics.error_threshold (a sweep uses its base scenario's).
inline constexpr double kSweepErrorBound = 0.05;

struct SweepRecord {
  long run = 0;
  /// completed | failed (it ran and did not complete, or its parts could not be made) |
  /// invalid (its values make no valid scenario: a draw outside a key's range) | interrupted
  /// (stopped by a signal; never recorded). A failed or invalid record's "failure" metric says
  /// why.
  std::string status;
  std::vector<std::pair<std::string, std::string>> metrics;  ///< flattened summary, in order
  /// The same, typed (run_summary.hpp), for a run made in this process; empty for a record read
  /// back from its file (the records at rest are text: a sweep resumes and merges from them).
  std::vector<std::pair<std::string, io::SummaryValue>> values;
};

struct SweepOptions {
  int threads = 0;  ///< 0: every core
  long shard = 0, shards = 1;
  bool quiet = false;
  const std::atomic<bool>* stop = nullptr;  ///< set: no new run starts, the running one stops
};

struct SweepProgress {
  long done = 0;     ///< runs with a record, before this call included
  long resumed = 0;  ///< of those, found from an earlier call
  bool interrupted = false;
  int threads = 1;      ///< the runs' threads
  double wall_s = 0.0;  ///< this call's runs, wall time
};

/// Claims `dir` for this sweep's shard: new, empty, or already this sweep's and shard's, and not
/// held by another running sweep. SweepError otherwise, with the folder left as it was.
io::StudyFolder claim_sweep_folder(const SweepSpec& spec, const std::string& dir, long shard,
                                   long shards);

/// Runs the runs of this shard that have no record in the folder yet, on `threads` threads,
/// writing a record for each. A record that cannot be written (a full disk) stops the sweep
/// with common::OutputError; the records written before it are kept.
SweepProgress run_sweep(const SweepSpec& spec, const io::StudyFolder& folder,
                        const SweepOptions& options);
/// The same into `dir`, claimed for the call (SweepError if it cannot be).
SweepProgress run_sweep(const SweepSpec& spec, const std::string& dir, const SweepOptions& options);

/// The records in the folders (a sweep folder or shard folders of the same sweep), one per run
/// of the sweep; SweepError if one is missing or repeated, or a record file holds another run's
/// record or another sweep's (the message names the file: deleting it and rerunning reruns it).
std::vector<SweepRecord> collect_records(const SweepSpec& spec,
                                         const std::vector<std::string>& dirs);

/// Writes runs.csv, summary.yaml, worst.yaml and the plots into `dir` from all the records.
/// Returns the lines to print.
std::vector<std::string> write_sweep_outputs(const SweepSpec& spec,
                                             const std::vector<SweepRecord>& records,
                                             const std::string& dir);

/// The bytes of runs.csv and summary.yaml (tests compare them).
std::string format_runs_csv(const SweepSpec& spec, const std::vector<SweepRecord>& records);
std::string format_sweep_summary(const SweepSpec& spec, const std::vector<SweepRecord>& records);

/// The sweep file a sweep or shard folder was made from (its marker says).
std::string sweep_file_of(const std::string& dir);

/// Checks the records of the shard folders (all the sweep's runs, SweepError otherwise), then
/// claims `out` as the whole sweep's folder (shard 0/1) and copies them there. Returns the
/// folder, held for the outputs.
io::StudyFolder merge_records(const SweepSpec& spec, const std::vector<std::string>& shard_dirs,
                              const std::string& out);

/// Loads `base` with the overrides, compiles it against `previous` (its parts with equal inputs
/// are shared: a sweep over gains solves the base's inverse kinematics once) and runs it in
/// memory: its status and flattened summary (a loader error is an invalid record, a construction
/// or run error a failed one; each says why).
SweepRecord run_in_memory(const std::string& base, const std::vector<scenario::Override>& set,
                          const std::atomic<bool>* stop = nullptr,
                          const scenario::Setup* previous = nullptr);

/// A scenario file's text for `base` with the overrides applied, its URDF paths absolute (so it
/// runs from any folder) and the given name, after a comment line.
std::string standalone_scenario(const std::string& base, std::vector<scenario::Override> set,
                                const std::string& name, const std::string& comment);

/// The flattened metrics of a summary.yaml text (scenario and status left out).
std::vector<std::pair<std::string, std::string>> flatten_summary(const std::string& yaml);

class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pera::studies
