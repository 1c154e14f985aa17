// The bridge from a controller robot model to the plant's equations of motion, so that a
// ModelPlant integrates exactly the model a controller uses (plant/ and controller/ do not see
// each other; app/ is where they meet).
#pragma once

#include <memory>
#include <type_traits>

#include "pera/controller/robot_model.hpp"
#include "pera/plant/equations_of_motion.hpp"

namespace pera::app {

static_assert(std::is_same_v<control::Vector, plant::Vector> &&
                  std::is_same_v<control::Matrix, plant::Matrix>,
              "controller and plant must use the same vector types");

class RobotModelDynamics final : public plant::EquationsOfMotion {
 public:
  explicit RobotModelDynamics(std::shared_ptr<const control::RobotModel> model);
  int dof() const override { return model_->dof(); }
  plant::Matrix mass_matrix(const plant::Vector& q) const override;
  plant::Vector nonlinear_effects(const plant::Vector& q, const plant::Vector& v) const override;
  void evaluate(const plant::Vector& q, const plant::Vector& v, plant::Matrix& m,
                plant::Vector& n) const override;
  double energy(const plant::Vector& q, const plant::Vector& v) const override;

 private:
  std::shared_ptr<const control::RobotModel> model_;
};

}  // namespace pera::app
