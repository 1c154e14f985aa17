// A plant that integrates given equations of motion with classical RK4 (torque held over the
// step). Used to reproduce the paper's simulation section, where plant and controller share
// one model, and as the exact reference for the Bullet plant.
#pragma once

#include <memory>

#include "pera/model/equations_of_motion.hpp"
#include "pera/plant/plant.hpp"

namespace pera::plant {

class ModelPlant final : public Plant {
 public:
  /// max_substep [s] > 0: step(u, dt) takes ceil(dt / max_substep) equal RK4 steps.
  /// Throws std::invalid_argument for a null model or a non-positive substep.
  ModelPlant(std::shared_ptr<const model::EquationsOfMotion> model, double max_substep);

  int dof() const override { return model_->dof(); }
  void reset(const Vector& q0, const Vector& v0) override;
  void step(const Vector& u, double dt) override;
  Vector measured_positions() const override { return q_; }
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  double time() const override { return t_; }

  /// Number of RK4 steps taken for one step(u, dt).
  int substeps_for(double dt) const;
  double energy() const { return model_->energy(q_, v_); }

 private:
  Vector acceleration(const Vector& q, const Vector& v, const Vector& u) const;

  std::shared_ptr<const model::EquationsOfMotion> model_;
  double max_substep_;
  Vector q_, v_;
  double t_ = 0.0;
};

}  // namespace pera::plant
