#include "pera/planning/approach_trajectory.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace pera::planning {

ApproachTrajectory::ApproachTrajectory(const Vector& q0, std::shared_ptr<const Trajectory> target,
                                       double duration)
    : q0_(q0), target_(std::move(target)), duration_(duration) {
  if (!target_) throw std::invalid_argument("approach trajectory: no target trajectory");
  if (q0_.size() != target_->dof()) {
    throw std::invalid_argument("approach trajectory: q0 has " + std::to_string(q0_.size()) +
                                " entries, the target " + std::to_string(target_->dof()));
  }
  if (!(duration_ > 0.0) || !std::isfinite(duration_)) {
    throw std::invalid_argument("approach trajectory: duration must be positive");
  }
}

TrajectorySample ApproachTrajectory::sample(double t) const {
  TrajectorySample target = target_->sample(t);
  if (t >= duration_) return target;
  const double x = t <= 0.0 ? 0.0 : t / duration_;
  // s(x) = 10x^3 - 15x^4 + 6x^5 and its derivatives with respect to t.
  const double s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  const double s_dot = 30.0 * x * x * (1.0 - x) * (1.0 - x) / duration_;
  const double s_ddot = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (duration_ * duration_);
  const Vector delta = target.q - q0_;
  TrajectorySample out;
  out.q = q0_ + s * delta;
  out.q_dot = s_dot * delta + s * target.q_dot;
  out.q_ddot = s_ddot * delta + 2.0 * s_dot * target.q_dot + s * target.q_ddot;
  return out;
}

}  // namespace pera::planning
