#include "pera/model/equations_of_motion.hpp"

#include <stdexcept>
#include <utility>

#include "pera/model/robot_dynamics.hpp"

namespace pera::model {

EquationsOfMotion::EquationsOfMotion(std::shared_ptr<const RobotModel> model)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("equations of motion: no model");
}

Vector EquationsOfMotion::nonlinear_effects(const Vector& q, const Vector& v) const {
  return coriolis_forces(*model_, q, v) + model_->potential_gradient(q);
}

void EquationsOfMotion::evaluate(const Vector& q, const Vector& v, Matrix& m, Vector& n) const {
  if (model_->fast_mass_matrix_and_bias(q, v, m, n)) return;
  mass_matrix_and_coriolis_forces(*model_, q, v, m, n);
  n += model_->potential_gradient(q);
}

double EquationsOfMotion::energy(const Vector& q, const Vector& v) const {
  return kinetic_energy(*model_, q, v) + model_->potential_energy(q);
}

}  // namespace pera::model
