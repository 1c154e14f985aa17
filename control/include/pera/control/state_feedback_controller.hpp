// A controller that reads joint velocities as well as angles: the baselines a control engineer
// compares the paper's law with (PD plus gravity, computed torque), as they would run them with
// a tachometer. The paper's laws never see this interface: theirs (controller.hpp) takes no
// velocity, and keeping the two apart is what keeps that promise checkable.
#pragma once

#include "pera/control/controller.hpp"

namespace pera::control {

class StateFeedbackController {
 public:
  virtual ~StateFeedbackController() = default;
  virtual int dof() const = 0;
  /// Back to the initial state; clears a fault.
  virtual void reset() = 0;
  /// One control tick at time t [s] with joint angles q [rad] and velocities q_dot [rad/s].
  /// Never throws; a non-finite or mis-sized input latches a fault with zero torque.
  virtual const ControlOutput& update(double t, const Vector& q, const Vector& q_dot) noexcept = 0;
};

}  // namespace pera::control
