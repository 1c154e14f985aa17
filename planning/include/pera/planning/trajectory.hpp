// A desired joint trajectory q_d(t) with its first two time derivatives.
#pragma once

#include "pera/model/types.hpp"

namespace pera::planning {

struct TrajectorySample {
  Vector q;       ///< q_d(t) [rad]
  Vector q_dot;   ///< q_d_dot(t) [rad/s]
  Vector q_ddot;  ///< q_d_ddot(t) [rad/s^2]
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual int dof() const = 0;
  /// q_d, q_d_dot and q_d_ddot at time t [s]; defined for every t >= 0.
  virtual TrajectorySample sample(double t) const = 0;
};

}  // namespace pera::planning
