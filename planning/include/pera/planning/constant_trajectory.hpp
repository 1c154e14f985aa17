// Hold a fixed configuration (regulation rather than tracking).
#pragma once

#include "pera/planning/trajectory.hpp"

namespace pera::planning {

class ConstantTrajectory final : public Trajectory {
 public:
  explicit ConstantTrajectory(const Vector& q) : q_(q) {}
  int dof() const override { return static_cast<int>(q_.size()); }
  TrajectorySample sample(double) const override {
    return {q_, Vector::Zero(q_.size()), Vector::Zero(q_.size())};
  }

 private:
  Vector q_;
};

}  // namespace pera::planning
