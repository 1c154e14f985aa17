// A validated scenario: everything a run needs, with every value checked. Loading it from YAML
// (scenario_loader.hpp) is the only way user input reaches the runner.
#pragma once

#include <optional>
#include <string>

#include "pera/controller/paper_model.hpp"
#include "pera/controller/passivity_controller.hpp"
#include "pera/controller/types.hpp"

namespace pera::app {

using control::Vector;

/// Which robot model, with its parameters.
struct ModelSpec {
  std::string type = "paper";  ///< "paper": the paper's analytic model
  control::PaperModelParameters paper;
};

struct PlantSpec {
  std::string type = "model";  ///< "model": integrate a robot model with RK4
  ModelSpec model;
  double substep = 1e-3;  ///< largest RK4 step [s]; a control period takes ceil(period / substep)
};

struct TrajectorySpec {
  std::string type = "circle";  ///< "circle" | "hold"
  double radius = 0.2;          ///< circle radius [m]
  double period = 10.0;         ///< circle period [s]
  Vector hold_q;                ///< "hold": the configuration to hold [rad]
  double approach_duration =
      0.0;  ///< > 0: blend from the initial q at rest onto the trajectory [s]
};

struct ControllerSpec {
  ModelSpec model;
  control::PassivityGains gains;
  Vector x_c0;
};

struct Scenario {
  std::string name;           ///< from `name:` or the file name
  std::string source;         ///< the file it was loaded from
  std::string resolved_yaml;  ///< the scenario as run (file plus overrides), for the run folder

  double duration = 0.0;         ///< [s]
  double control_period = 1e-3;  ///< [s]
  PlantSpec plant;
  Vector q0;      ///< initial joint angles [rad]
  Vector q_dot0;  ///< initial joint velocities [rad/s]
  TrajectorySpec trajectory;
  ControllerSpec controller;
  Vector torque_limits;      ///< [N m], per joint
  double settle_time = 0.0;  ///< metrics "after settle" start here [s]
  std::string output_dir;    ///< run folder
  int decimation = 1;        ///< record every N-th control tick

  int dof() const { return static_cast<int>(q0.size()); }
  /// Number of control periods in the run; ticks happen at k * control_period, k = 0..periods.
  long periods() const;
};

}  // namespace pera::app
