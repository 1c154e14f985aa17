// The coupled closed loop's stability, which the per-joint loops (loop_analysis.hpp) leave out:
// the largest Floquet exponent of the whole arm's tick map along the run's own orbit.
//
// The state at tick k is (q, q_dot, x_c, the delay line): x_c as the law uses it at that tick
// (advanced from the previous tick with that tick's error held, so the held error is consumed
// inside the tick and needs no place of its own), and with d ticks of sensor delay the plant's
// last d angles q_k-1 .. q_k-d (the law reads q_k-d at tick k): (3 + d) n numbers; ideal sensors
// otherwise (no noise, no quantisation) and no clamp. The tick map F_k runs the law itself
// (control::PassivityController, fresh, started at that x_c) at t_k, integrates the plant under
// the held torque over the period (RK4 on the plant model's M q_dd + n(q, q_dot) = u - b q_dot,
// the viscous friction b; Coulomb left out), lets the law advance x_c at t_k+1, and shifts the
// delay line. Its Jacobian J_k, by central differences (the delay line's pure shifts exactly),
// is accumulated with QR along a window of the orbit (Q_k+1 R_k = J_k Q_k), so that growth over
// thousands of ticks stays finite: the exponents are the mean logs of |diag R| a tick, and
// rho = exp(the largest) is the orbit's growth a tick (< 1: locally stable).
//
// The window: one trajectory period ending at the run's last tick for a periodic trajectory
// (its orbit has converged by then, the run's own orbit); for a hold, the spectral radius of
// the one-tick Jacobian at the run's last state (the fixed point) when the run has come to rest
// there, else (and for any other trajectory) the ticks after the settle time (a finite-time
// estimate).
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "pera/control/passivity_controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::analysis {

enum class CoupledWindow { kPeriod, kFixedPoint, kAfterSettle };

/// `done` of `total` ticks of the orbit walked (the window's ticks cost (3 + d) n tick maps
/// each, the others one). Called only once the work has taken a second, then every 64 ticks.
using CoupledLoopProgress = std::function<void(long done, long total)>;

struct CoupledLoopRequest {
  control::PassivityGains gains;
  Vector x_c0, q0, q_dot0;      ///< the run's start
  double period = 1e-3;         ///< control period h [s]
  double duration = 0.0;        ///< the run [s]
  double settle_time = 0.0;     ///< kAfterSettle's window starts here [s]
  double plant_substep = 1e-3;  ///< the plant's largest RK4 step [s]
  Vector viscous;               ///< the plant's b [N m s/rad]; empty: none
  int delay_ticks = 0;          ///< sensor delay, 0..kMaxAnalysedDelayTicks (joint_loop_stability)
  CoupledWindow window = CoupledWindow::kAfterSettle;
  double trajectory_period = 0.0;           ///< kPeriod: T [s]
  const std::atomic<bool>* stop = nullptr;  ///< set: the walk ends within 64 ticks
  CoupledLoopProgress progress;             ///< may be empty
};

struct CoupledLoop {
  double rho = 0.0;          ///< exp(largest exponent) a tick; NaN when interrupted
  long ticks = 0;            ///< in the window
  int dimension = 0;         ///< of the tick map's state, (3 + delay_ticks) n
  int delay_ticks = 0;       ///< in the state
  bool interrupted = false;  ///< the stop flag ended the walk
  /// A hold's run came to rest at its point (kFixedPoint). When it did not (a limit cycle,
  /// or a loop too slow to settle in the run), the figure is kAfterSettle's, and a growth
  /// near 1 is the cycle's neutral direction, not a margin.
  bool hold_at_rest = true;
  CoupledWindow window = CoupledWindow::kAfterSettle;
};

/// Throws std::invalid_argument for bad sizes or values, std::runtime_error when the orbit
/// leaves the finite numbers.
CoupledLoop coupled_loop(std::shared_ptr<const model::RobotModel> controller_model,
                         std::shared_ptr<const model::RobotModel> plant_model,
                         std::shared_ptr<const planning::Trajectory> trajectory,
                         const CoupledLoopRequest& request);

}  // namespace pera::analysis
