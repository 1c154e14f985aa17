// What the runner drives: a simulated (or real) arm that takes joint torques and reports joint
// angles. Every plant (the model plant, the Bullet multibody) implements this one interface.
#pragma once

#include <vector>

#include "pera/model/types.hpp"

namespace pera::plant {

/// How often and how deep the joints went beyond their position limits since the last reset.
struct LimitContacts {
  /// Per joint: step() calls (control ticks) during which the joint was beyond a limit at the
  /// start of some physics step, i.e. while its end stop pushed.
  std::vector<long> steps;
  /// Per joint: the largest |penetration| beyond a limit seen at a physics step [rad].
  Vector max_penetration;
};

class Plant {
 public:
  virtual ~Plant() = default;

  virtual int dof() const = 0;
  /// Start again from joint angles q0 [rad] and velocities v0 [rad/s], at time 0.
  virtual void reset(const Vector& q0, const Vector& v0) = 0;
  /// Apply the joint torques u [N m], held constant (zero-order hold), for dt [s] > 0.
  virtual void step(const Vector& u, double dt) = 0;

  /// Joint angles as the sensors report them [rad]: what a controller may read.
  virtual Vector measured_positions() const = 0;

  /// Ground truth, for logging and metrics only: never feed it to a controller.
  virtual const Vector& positions() const = 0;
  virtual const Vector& velocities() const = 0;
  /// Time since the last reset [s].
  virtual double time() const = 0;

  /// Contacts with the joint position limits; empty (no entries) for a plant without limits.
  virtual LimitContacts limit_contacts() const { return {}; }
};

}  // namespace pera::plant
