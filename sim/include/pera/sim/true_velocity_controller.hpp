// A state-feedback baseline (PD plus gravity, computed torque) run in the simulation: the
// velocity it reads is the plant's true one, which only a simulation has (a real robot would
// need a tachometer). The adapter is app's, the one place that wires a plant to a controller:
// the controller library's q-only interface never sees a velocity.
#pragma once

#include <memory>
#include <optional>

#include "pera/control/controller.hpp"
#include "pera/control/state_feedback_controller.hpp"
#include "pera/plant/plant.hpp"

namespace pera::sim {

class TrueVelocityController final : public control::Controller {
 public:
  explicit TrueVelocityController(std::unique_ptr<control::StateFeedbackController> law)
      : law_(std::move(law)) {}
  /// The plant whose velocities the law reads (set before the first update).
  void read_velocities_of(const plant::Plant* plant) { plant_ = plant; }

  int dof() const override { return law_->dof(); }
  void reset() override { law_->reset(); }
  const control::ControlOutput& update(double t, const Vector& q_measured) override {
    if (plant_ == nullptr) throw std::logic_error("TrueVelocityController: no plant to read");
    return law_->update(t, q_measured, plant_->velocities());
  }
  Vector internal_state() const override { return Vector::Zero(law_->dof()); }
  std::optional<double> lyapunov(const Vector&, const Vector&) const override {
    return std::nullopt;
  }

 private:
  std::unique_ptr<control::StateFeedbackController> law_;
  const plant::Plant* plant_ = nullptr;
};

}  // namespace pera::sim
