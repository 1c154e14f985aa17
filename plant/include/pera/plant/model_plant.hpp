// A plant that integrates given equations of motion with classical RK4 (torque held over the
// step). Used to reproduce the paper's simulation section, where plant and controller share
// one model, and as the exact reference for the Bullet plant. Optional joint stops
// (joint_stops.hpp): their torque is computed at the start of every RK4 step and held over it,
// as the Bullet plant does, so both plants with the same stops integrate the same law.
#pragma once

#include <memory>
#include <optional>

#include "pera/model/equations_of_motion.hpp"
#include "pera/plant/joint_stops.hpp"
#include "pera/plant/plant.hpp"

namespace pera::plant {

class ModelPlant final : public Plant {
 public:
  /// max_substep [s] > 0: step(u, dt) takes ceil(dt / max_substep) equal RK4 steps. Stops
  /// designed for a step h stay stable at any smaller step (JointStops::for_inertia with
  /// max_substep is the natural choice). Throws std::invalid_argument for a null model, a
  /// non-positive substep, or stops of another size.
  ModelPlant(std::shared_ptr<const model::EquationsOfMotion> model, double max_substep,
             std::optional<JointStops> stops = std::nullopt);

  int dof() const override { return model_->dof(); }
  void reset(const Vector& q0, const Vector& v0) override;
  void step(const Vector& u, double dt) override;
  Vector measured_positions() const override { return q_; }
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  double time() const override { return t_; }
  LimitContacts limit_contacts() const override {
    return stops_ ? contacts_.contacts() : LimitContacts{};
  }

  /// Number of RK4 steps taken for one step(u, dt).
  int substeps_for(double dt) const;
  /// The model's kinetic plus potential energy [J]; the stops' elastic energy is not in it.
  double energy() const { return model_->energy(q_, v_); }
  const std::optional<JointStops>& joint_stops() const { return stops_; }

 private:
  Vector acceleration(const Vector& q, const Vector& v, const Vector& u) const;

  std::shared_ptr<const model::EquationsOfMotion> model_;
  double max_substep_;
  std::optional<JointStops> stops_;
  LimitContactRecorder contacts_;
  Vector q_, v_;
  double t_ = 0.0;
};

}  // namespace pera::plant
