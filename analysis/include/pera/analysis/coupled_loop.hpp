// The coupled closed loop's stability, which the per-joint loops (loop_analysis.hpp) leave out:
// the largest Floquet exponent of the whole arm's tick map along the run's own orbit.
//
// The state at tick k is (q, q_dot, x_c) with x_c as the law uses it at that tick (advanced
// from the previous tick with the error held): 3n numbers; ideal sensors (no delay line) and no
// clamp. The tick map F_k runs the law itself (control::PassivityController, fresh, started at
// that x_c) at t_k, integrates the plant under the held torque over the period (RK4 on the
// plant model's M q_dd + n(q, q_dot) = u - b q_dot, the viscous friction b; Coulomb left out),
// and lets the law advance x_c at t_k+1. Its Jacobian J_k, by central differences, is
// accumulated with QR along a window of the orbit (Q_k+1 R_k = J_k Q_k), so that growth over
// thousands of ticks stays finite: the exponents are the mean logs of |diag R| a tick, and
// rho = exp(the largest) is the orbit's growth a tick (< 1: locally stable).
//
// The window: one trajectory period ending at the run's last tick for a periodic trajectory
// (its orbit has converged by then, the run's own orbit); for a hold, the spectral radius of
// the one-tick Jacobian at the run's last state (the fixed point); for any other trajectory,
// the ticks after the settle time (a finite-time estimate).
#pragma once

#include <memory>

#include "pera/control/passivity_controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::analysis {

enum class CoupledWindow { kPeriod, kFixedPoint, kAfterSettle };

struct CoupledLoopRequest {
  control::PassivityGains gains;
  Vector x_c0, q0, q_dot0;      ///< the run's start
  double period = 1e-3;         ///< control period h [s]
  double duration = 0.0;        ///< the run [s]
  double settle_time = 0.0;     ///< kAfterSettle's window starts here [s]
  double plant_substep = 1e-3;  ///< the plant's largest RK4 step [s]
  Vector viscous;               ///< the plant's b [N m s/rad]; empty: none
  CoupledWindow window = CoupledWindow::kAfterSettle;
  double trajectory_period = 0.0;  ///< kPeriod: T [s]
};

struct CoupledLoop {
  double rho = 0.0;  ///< exp(largest exponent) a tick
  long ticks = 0;    ///< in the window
  CoupledWindow window = CoupledWindow::kAfterSettle;
};

/// Throws std::invalid_argument for bad sizes or values, std::runtime_error when the orbit
/// leaves the finite numbers.
CoupledLoop coupled_loop(std::shared_ptr<const model::RobotModel> controller_model,
                         std::shared_ptr<const model::RobotModel> plant_model,
                         std::shared_ptr<const planning::Trajectory> trajectory,
                         const CoupledLoopRequest& request);

}  // namespace pera::analysis
