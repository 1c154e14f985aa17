// The closed loop: a fixed control period; at each tick read the plant's measured joint angles,
// call the controller, apply its (clamped) torque over the period. A library call with no
// global state: a Scenario (or a plant, a controller and settings) in, a Result out, so that
// sweeps can run many of them in parallel threads.
#pragma once

#include <optional>
#include <string>

#include "pera/app/recorded_table.hpp"
#include "pera/app/run_metrics.hpp"
#include "pera/app/scenario.hpp"
#include "pera/controller/controller.hpp"
#include "pera/controller/trajectory.hpp"
#include "pera/plant/plant.hpp"

namespace pera::app {

struct RunSettings {
  double control_period = 1e-3;  ///< [s]
  long periods = 0;              ///< ticks at k * control_period, k = 0..periods
  double settle_time = 0.0;      ///< [s]
  int decimation = 1;            ///< record every N-th tick
  Vector torque_limits;          ///< for the metrics' ratios [N m]
  /// A joint speed beyond this is taken as divergence [rad/s]: no arm of this class moves at
  /// 1000 rad/s (the PERA's motors reach a few rad/s), while a blown-up simulation gets there
  /// within a few ticks.
  double divergence_speed = 1e3;
};

struct RunStatus {
  bool completed = true;
  std::string message;                 ///< why the run stopped early
  std::optional<double> failure_time;  ///< [s]
};

struct Result {
  std::string scenario_name;
  RunStatus status;
  RunMetrics metrics;
  RecordedTable trajectory;  ///< the recorded rows (every `decimation` ticks)
  double wall_time_s = 0.0;  ///< the closed loop only, not setup or file output
};

/// The column names of the trajectory table for n joints (SI units in the names).
std::vector<std::string> trajectory_columns(int dof);

/// Runs the loop on given parts. The plant is reset to (q0, q_dot0) and the controller reset.
Result simulate(plant::Plant& plant, control::Controller& controller,
                const control::Trajectory& trajectory, const Vector& q0, const Vector& q_dot0,
                const RunSettings& settings);

/// The loop settings a scenario asks for.
RunSettings run_settings(const Scenario& scenario);

/// Builds the parts of a validated scenario and runs it.
Result run_scenario(const Scenario& scenario);

}  // namespace pera::app
