// The paper's desired trajectory: the end-effector on a circle of radius r in a vertical plane,
//   q_d(t) = [0, A sin(2 pi t / T), pi/2 - A cos(2 pi t / T)],  A = asin(r / L2).
// (docs/pera_models.md, "The desired trajectory"; the paper does not state T, the default is 10 s.)
#pragma once

#include "pera/planning/trajectory.hpp"

namespace pera::planning {

class CircleTrajectory final : public Trajectory {
 public:
  /// radius r [m] in (0, forearm_length), period T [s] > 0, forearm_length L2 [m] > 0.
  /// Throws std::invalid_argument otherwise.
  CircleTrajectory(double radius, double period, double forearm_length);

  int dof() const override { return 3; }
  TrajectorySample sample(double t) const override;

  /// asin(r / L2): the amplitude of joints 2 and 3 [rad].
  double amplitude() const { return amplitude_; }

 private:
  double amplitude_;
  double omega_;
};

}  // namespace pera::planning
