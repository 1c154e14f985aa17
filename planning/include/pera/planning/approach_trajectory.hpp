// A smooth start onto a trajectory, as in the paper's experiment: from q0 at rest, blend onto
// a target trajectory over a given duration,
//   q_d(t) = q0 + s(t / T_a) (q_target(t) - q0),  s(x) = 10 x^3 - 15 x^4 + 6 x^5 (quintic),
// so q_d(0) = q0, q_d_dot(0) = q_d_ddot(0) = 0, and position, velocity and acceleration meet the
// target's at T_a (C2); from T_a on it is the target itself.
#pragma once

#include <memory>

#include "pera/planning/trajectory.hpp"

namespace pera::planning {

class ApproachTrajectory final : public Trajectory {
 public:
  /// Throws std::invalid_argument for a null target, a size mismatch or duration <= 0.
  ApproachTrajectory(const Vector& q0, std::shared_ptr<const Trajectory> target, double duration);

  int dof() const override { return target_->dof(); }
  TrajectorySample sample(double t) const override;

 private:
  Vector q0_;
  std::shared_ptr<const Trajectory> target_;
  double duration_;
};

}  // namespace pera::planning
