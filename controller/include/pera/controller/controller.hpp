// What a joint-torque controller looks like to whoever runs it (a simulation runner or a real
// robot's control loop): time and measured joint angles in, clamped torques out. There is no way
// to hand it a velocity: the paper's laws need none, and the signature makes that impossible to
// break by accident (ros2_control's state/command-interface idea).
#pragma once

#include <cstdint>
#include <optional>

#include "pera/model/types.hpp"

namespace pera::control {

struct ControlOutput {
  Vector command;                    ///< the law's torque before clamping [N m]
  Vector torque;                     ///< command clamped to the per-joint limits [N m]
  std::uint32_t clamped_joints = 0;  ///< bit i set: joint i was clamped at this tick
  Vector error;                      ///< q_measured - q_d(t) used by the law [rad]
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual int dof() const = 0;
  /// Back to the initial internal state; the next update is a first tick again.
  virtual void reset() = 0;
  /// One control tick at time t [s] with measured joint angles q [rad]. Times must not
  /// decrease between calls (std::invalid_argument otherwise).
  virtual const ControlOutput& update(double t, const Vector& q_measured) = 0;
  /// The controller's internal state at the last tick (x_c for the paper's laws).
  virtual Vector internal_state() const = 0;
  /// Diagnostic only: the law's Lyapunov function at the last tick, given the true joint
  /// velocity there. Not part of the control path; empty for laws that have none.
  virtual std::optional<double> lyapunov(const Vector& q, const Vector& q_dot) const = 0;
};

}  // namespace pera::control
