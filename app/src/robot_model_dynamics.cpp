#include "pera/app/robot_model_dynamics.hpp"

#include <stdexcept>
#include <utility>

#include "pera/controller/robot_dynamics.hpp"

namespace pera::app {

RobotModelDynamics::RobotModelDynamics(std::shared_ptr<const control::RobotModel> model)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("robot model dynamics: no model");
}

plant::Matrix RobotModelDynamics::mass_matrix(const plant::Vector& q) const {
  return model_->mass_matrix(q);
}

plant::Vector RobotModelDynamics::nonlinear_effects(const plant::Vector& q,
                                                    const plant::Vector& v) const {
  return control::coriolis_forces(*model_, q, v) + model_->potential_gradient(q);
}

void RobotModelDynamics::evaluate(const plant::Vector& q, const plant::Vector& v, plant::Matrix& m,
                                  plant::Vector& n) const {
  control::mass_matrix_and_coriolis_forces(*model_, q, v, m, n);
  n += model_->potential_gradient(q);
}

double RobotModelDynamics::energy(const plant::Vector& q, const plant::Vector& v) const {
  return control::kinetic_energy(*model_, q, v) + model_->potential_energy(q);
}

}  // namespace pera::app
