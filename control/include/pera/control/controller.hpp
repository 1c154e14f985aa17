// What a joint-torque controller looks like to whoever runs it (a simulation runner or a real
// robot's control loop): time and measured joint angles in, clamped torques out. There is no way
// to hand it a velocity: the paper's laws need none, and the signature makes that impossible to
// break by accident (ros2_control's state/command-interface idea).
#pragma once

#include <cstdint>
#include <optional>

#include "pera/model/types.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::control {

/// What a tick's output is worth. One value per tick, by precedence: a fault outranks late,
/// which outranks clamped (clamped_joints still tells which joints were clamped on a late tick).
/// Fault kinds are latched: once one is reported, every tick reports it, with the controller's
/// safe torque, until reset().
enum class ControlStatus : std::uint8_t {
  kOk,       ///< the law's torque, within the limits
  kClamped,  ///< the law's torque, clamped on at least one joint
  kLate,     ///< the time since the last tick exceeded the nominal period's tolerance
  // Faults (latched):
  kFaultNonFiniteInput,    ///< q_measured held a NaN or an infinity
  kFaultWrongSize,         ///< q_measured had another size than the robot
  kFaultNonFiniteTime,     ///< t was a NaN or an infinity
  kFaultTimeReversed,      ///< t was earlier than the last tick's
  kFaultNonFiniteState,    ///< the controller state would have become non-finite
  kFaultNonFiniteCommand,  ///< the law's torque came out non-finite (an overflow)
  kFaultModel,             ///< the robot model or trajectory failed (M(q) not positive definite)
};

constexpr bool is_fault(ControlStatus s) noexcept {
  return s != ControlStatus::kOk && s != ControlStatus::kClamped && s != ControlStatus::kLate;
}

/// A short stable name ("ok", "clamped", "late", "non_finite_input", ...), for logs and files.
constexpr const char* to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::kOk:
      return "ok";
    case ControlStatus::kClamped:
      return "clamped";
    case ControlStatus::kLate:
      return "late";
    case ControlStatus::kFaultNonFiniteInput:
      return "non_finite_input";
    case ControlStatus::kFaultWrongSize:
      return "wrong_size";
    case ControlStatus::kFaultNonFiniteTime:
      return "non_finite_time";
    case ControlStatus::kFaultTimeReversed:
      return "time_reversed";
    case ControlStatus::kFaultNonFiniteState:
      return "non_finite_state";
    case ControlStatus::kFaultNonFiniteCommand:
      return "non_finite_command";
    case ControlStatus::kFaultModel:
      return "model_failure";
  }
  return "unknown";
}

struct ControlOutput {
  Vector command;                    ///< the law's torque before clamping [N m]
  Vector torque;                     ///< command clamped to the per-joint limits [N m]
  std::uint32_t clamped_joints = 0;  ///< bit i set: joint i was clamped at this tick
  Vector error;                      ///< q_measured - q_d(t) used by the law [rad]
  ControlStatus status = ControlStatus::kOk;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual int dof() const = 0;
  /// Back to the initial internal state; the next update is a first tick again. Clears a fault.
  virtual void reset() = 0;
  /// One control tick at time t [s] with measured joint angles q [rad]. Times must not
  /// decrease between calls. How an implementation treats bad input is its own (the
  /// PassivityController reports a latched fault in the status and never throws); the interface
  /// stays without noexcept so that test doubles and simulation-only laws may throw.
  virtual const ControlOutput& update(double t, const Vector& q_measured) = 0;
  /// The controller's internal state at the last tick (x_c for the paper's laws).
  virtual Vector internal_state() const = 0;
  /// The desired sample the last update took, if it took `trajectory`'s (the same object) at
  /// exactly time t: whoever runs the loop records that one instead of sampling the trajectory
  /// a second time in the tick. Null (the default) when the controller samples none, another
  /// trajectory or another time, or its last update did not keep its sample (a fault); the
  /// caller then samples the trajectory itself. Never allocates or throws.
  virtual const planning::TrajectorySample* desired_sample(const planning::Trajectory& trajectory,
                                                           double t) const noexcept {
    (void)trajectory, (void)t;
    return nullptr;
  }
  /// Diagnostic only: the law's Lyapunov function at the last tick, given the true joint
  /// velocity there. Not part of the control path; empty for laws that have none.
  virtual std::optional<double> lyapunov(const Vector& q, const Vector& q_dot) const = 0;
};

}  // namespace pera::control
