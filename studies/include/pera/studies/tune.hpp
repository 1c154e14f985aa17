// pera tune TUNE.yaml: gains that track better, found by optimisation under hard constraints.
//
//   base: ../bullet_experiment.yaml     # the scenario whose gains are tuned (relative path)
//   free:                               # gains searched, in log scale, within per-joint bounds
//     controller.beta: {min: [100, 25, 30], max: [1600, 400, 480]}
//     controller.K_c: {min: [3, 2, 20], max: [300, 200, 2000]}
//   objective: max_abs_error_after_settle   # or rms_error_after_settle (over all joints)
//   variations:                         # the objective is the worst case over the nominal run
//     - {plant.friction.viscous: [0.05, 0.05, 0.05]}   # and each of these override sets
//     - {plant.sensors.delay_ticks: 1}
//   budget: 200                         # evaluations (each runs the nominal and every variation)
//   seed: 1                             # the multistart points after the first
//
// Constraints, hard: no run fails, no clamped tick (every command within its limit: the largest
// command-to-limit ratio at most 1), and, for the saturated law, the torque certificate holds
// for every run (each run's max measured error stays inside the certified tube; a global
// certificate's tube is the whole joint space). Method: NLopt's COBYLA (derivative-free, with
// nonlinear inequality constraints) from the base gains, then from seeded random points of the
// box (a multistart), the evaluations' runs in parallel on every core.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pera/io/study_folder.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::studies {

struct TuneFree {
  std::string key;
  std::vector<double> min, max;
};

struct TuneSpec {
  std::string source, base;
  std::vector<TuneFree> free;
  std::string objective = "max_abs_error_after_settle";
  std::vector<std::vector<scenario::Override>> variations;
  long budget = 100;
  std::uint64_t seed = 1;
  /// The base scenario compiled once; every evaluation's runs compile against it.
  std::shared_ptr<const scenario::Setup> base_setup;
};

/// Reads and checks a tune file (ScenarioError with file:line:col); the base scenario with
/// each free key at its bounds and each variation is validated as --set would.
TuneSpec load_tune(const std::string& path);

/// One evaluation: the gains (per free key, per joint), the objective (worst case over the runs),
/// the constraint values (<= 0 when met) and whether all hold.
struct TuneEvaluation {
  long index = 0;
  int start = 0;
  std::vector<std::vector<double>> gains;
  double objective = 0.0;
  double clamp_margin = 0.0;        ///< max command-to-limit ratio - 1 over the runs
  double certificate_margin = 0.0;  ///< max over runs of (max error - tube radius) [rad]
  bool failed_run = false;
  bool feasible = false;
  /// Per run (nominal first): max abs error after settle per joint, and clamp counts summed.
  /// A failed run's errors are a placeholder the search scores (kFailedObjective, tune.cpp);
  /// the outputs write null for them and the failure from `failures`.
  std::vector<std::vector<double>> errors;
  std::vector<double> clamps;
  std::vector<std::string> failures;  ///< per run: "" when it completed, else why it failed
};

struct TuneOutcome {
  std::vector<TuneEvaluation> history;
  long best = -1;  ///< index into history of the best feasible evaluation, -1 if none
  double wall_s = 0.0;
  /// Stopped by `stop`: history holds the evaluations that finished (the one running when the
  /// stop came is dropped, its runs cut short).
  bool interrupted = false;
};

/// Runs the optimisation (threads: 0 for every core); `quiet`: no progress lines. `stop` set
/// (by a signal handler): the runs of the evaluation in progress stop at their next tick, no
/// evaluation starts, and the outcome says interrupted.
TuneOutcome run_tune(const TuneSpec& spec, int threads, bool quiet,
                     const std::atomic<bool>* stop = nullptr);

/// Claims `dir` for a tune (io/study_folder.hpp): new, empty, or a tune folder (marked by
/// .pera-tune: a tune replaces the previous tune's outputs there), and not held by another
/// running tune. Call it before run_tune: an unusable folder is found before the search.
/// Throws io::StudyFolderError, with the folder left as it was.
io::StudyFolder claim_tune_folder(const TuneSpec& spec, const std::string& dir);

/// Writes tuned.yaml, history.csv, summary.yaml, the before/after run folders and plots into
/// the folder; for an interrupted tune history.csv and summary.yaml only (no run starts after a
/// stop). Returns the lines to print. Throws common::OutputError.
std::vector<std::string> write_tune_outputs(const TuneSpec& spec, const TuneOutcome& outcome,
                                            const io::StudyFolder& folder);
/// The same into `dir`, claimed for the call.
std::vector<std::string> write_tune_outputs(const TuneSpec& spec, const TuneOutcome& outcome,
                                            const std::string& dir);

}  // namespace pera::studies
