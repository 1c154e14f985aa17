// The closed loop: a fixed control period; at each tick read the plant's measured joint angles,
// call the controller, apply its (clamped) torque over the period. A library call with no
// global state: a plant, a controller, a trajectory and settings in, a Result out, so that
// sweeps can run many of them in parallel threads. No scenario and no YAML here: running a
// compiled scenario is pera/scenario/run_setup.hpp.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "pera/control/controller.hpp"
#include "pera/planning/trajectory.hpp"
#include "pera/plant/plant.hpp"
#include "pera/sim/certificate_run_summary.hpp"
#include "pera/sim/loop_run_summary.hpp"
#include "pera/sim/recorded_table.hpp"
#include "pera/sim/row_sink.hpp"
#include "pera/sim/run_metrics.hpp"
#include "pera/sim/trajectory_columns.hpp"

namespace pera::sim {

struct RunSettings {
  double control_period = 1e-3;  ///< [s]
  long periods = 0;              ///< ticks at k * control_period, k = 0..periods
  double settle_time = 0.0;      ///< [s]
  int decimation = 1;            ///< record every N-th tick
  Vector torque_limits;          ///< for the metrics' ratios [N m]
  /// The desired trajectory's fundamental frequency [Hz] (a circle's 1 / period; 0 for one that
  /// does not repeat): the error's oscillation is measured above twice it (RunMetrics).
  double trajectory_frequency = 0.0;
  /// A joint speed beyond this is taken as divergence [rad/s]: no arm of this class moves at
  /// 1000 rad/s (the PERA's motors reach a few rad/s), while a blown-up simulation gets there
  /// within a few ticks.
  double divergence_speed = 1e3;
  /// Checked once a tick: once it reads true, the run ends after the current tick with status
  /// interrupted (what was recorded is kept). The caller owns the flag (e.g. a signal handler
  /// sets it); null: never stopped.
  const std::atomic<bool>* stop = nullptr;
  /// Receives each recorded row as it is recorded (e.g. a file being streamed); null: none. A
  /// sink that refuses a row stops the run (status failed).
  RowSink* rows = nullptr;
  /// Also keep the rows in Result::trajectory (tests, sweeps, pictures). Off with a sink, the
  /// run's memory does not grow with its duration.
  bool keep_rows = true;
  /// Evaluate the controller's Lyapunov function at every tick (Scenario's output.lyapunov).
  /// Off: it is never called and RunMetrics::lyapunov_recorded is false (a scenario then leaves
  /// the H_J column out; a caller that keeps it gets NaN there).
  bool lyapunov = true;
  /// The column groups each row records (trajectory_columns.hpp); t_s always. H_J recorded
  /// with lyapunov off holds NaN.
  ColumnGroups columns = ColumnGroups::all();
};

struct RunStatus {
  bool completed = true;
  bool interrupted = false;            ///< stopped through RunSettings::stop (not completed)
  std::string message;                 ///< why the run stopped early
  std::optional<double> failure_time;  ///< when [s]: the failing step's end, or the last tick
  /// Interrupted after the loop had run every tick: the stop came while the torque certificate
  /// or the coupled loop was computed for the summary (scenario::run_scenario sets it; the
  /// recording is whole).
  bool interrupted_after_loop = false;
  std::string after_loop_stage = {};  ///< with it: "the torque certificate" or "the coupled loop"
};

struct Result {
  std::string scenario_name;
  RunStatus status;
  RunMetrics metrics;
  RecordedTable trajectory;  ///< the recorded rows (every `decimation` ticks) if keep_rows
  /// The plant's joint-limit contacts (empty when it enforces no limits).
  plant::LimitContacts limit_contacts;
  double wall_time_s = 0.0;      ///< the closed loop only, not setup or file output
  double loop_cpu_time_s = 0.0;  ///< the loop thread's CPU time over the same span
  /// The torque certificate's tube against the run's error (run_scenario fills it; sim computes no
  /// certificate).
  std::optional<CertificateRunSummary> certificate;
  /// The law's per-joint loop analysis (run_scenario fills it; sim analyses nothing).
  std::optional<LoopRunSummary> loop;
};

/// Runs the loop on given parts. The plant is reset to (q0, q_dot0) and the controller reset.
/// Does not throw for what happens in the loop: an exception thrown by the plant, the
/// controller or the recording (std::bad_alloc included) ends the run with status failed, the
/// metrics and rows up to then kept. `trajectory` is what the rows and metrics compare with:
/// q_d(t) is sampled once a tick, by the controller when it hands its sample out
/// (Controller::desired_sample: the same trajectory at the same t), else here.
Result simulate(plant::Plant& plant, control::Controller& controller,
                const planning::Trajectory& trajectory, const Vector& q0, const Vector& q_dot0,
                const RunSettings& settings);

}  // namespace pera::sim
