// The per-joint sampled loop (joint_loop_stability.hpp) along a trajectory, at two inertias: the
// controller model's M_ii (what a user without a model of the plant can know) and the plant's
// (the arm that is simulated: its URDF with its mass scale and payload, its viscous friction
// linearised in; Coulomb friction, a dead zone at zero velocity, is left out). And two margins
// of the plant's loop: how many ticks of measurement delay it takes, and by what factors its
// M_ii may be off. docs/loop_analysis.md has the method and the figures.
//
// The radius of a joint's loop depends on the trajectory only through M_ii(q_d(t)), which sweeps
// an interval as q_d moves continuously: the analysis samples the trajectory for that interval
// and evaluates the loop at kInertiaPoints geometrically spaced inertias over it, ends included.
#pragma once

#include <optional>
#include <vector>

#include "pera/control/passivity_controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::analysis {

inline constexpr int kInertiaPoints = 9;
/// The inertia margin's range: factors on M_ii in [1/kInertiaFactorBound, kInertiaFactorBound].
inline constexpr double kInertiaFactorBound = 100.0;

struct LoopAnalysisRequest {
  control::PassivityGains gains;  ///< the law's; saturated: k = alpha beta, linear: K_I
  double period = 1e-3;           ///< control period h [s]
  double duration = 0.0;          ///< the trajectory is sampled over [0, duration] [s]
  int samples = 2001;             ///< points of the trajectory (>= 2), ends included
  int delay_ticks = 0;            ///< the plant's measurement delay, 0..kMaxAnalysedDelayTicks
  Vector viscous;                 ///< the plant's b per joint [N m s/rad]; empty: none
  /// The controller's RK4 substeps per tick for each joint's x_c (0: its implicit path, taken as
  /// exact); empty: exact for every joint.
  std::vector<int> x_c_substeps;
};

/// One joint's loop along the trajectory at one robot model's inertia.
struct JointLoopRange {
  double inertia_min = 0.0, inertia_max = 0.0;  ///< M_ii over the trajectory [kg m^2]
  double radius_min = 0.0, radius_max = 0.0;    ///< spectral radius a tick over that range
};

struct LoopAnalysis {
  std::vector<JointLoopRange> model;  ///< at the controller model's M_ii, no friction
  std::vector<JointLoopRange> plant;  ///< at the plant's M_ii, with its viscous friction
  /// The plant's loop: the largest d in 0..kMaxAnalysedDelayTicks such that the loop is stable
  /// over the whole range of M_ii for every delay 0..d; none when unstable without delay.
  std::vector<std::optional<int>> delay_margin_ticks;
  /// The plant's loop, at its own delay: the factors f in [1/100, 100] around 1 such that the
  /// loop is stable with every M_ii multiplied by any factor between f_low and f_high (to 0.1%);
  /// none when unstable at f = 1.
  std::vector<std::optional<double>> inertia_factor_low, inertia_factor_high;
};

/// Throws std::invalid_argument for bad sizes (gains, viscous, substeps against the models'
/// dof), samples < 2, a negative duration or what sampled_loop_stability refuses.
LoopAnalysis analyse_loops(const model::RobotModel& controller_model,
                           const model::RobotModel& plant_model,
                           const planning::Trajectory& trajectory,
                           const LoopAnalysisRequest& request);

}  // namespace pera::analysis
