// The equations of motion of a robot model, in the form a model plant integrates:
//   M(q) q_ddot + n(q, q_dot) = u,   n = C(q, q_dot) q_dot + dV/dq(q),
// with C v from the model's fast form when it has one, else from the exact (AutoDiff)
// derivatives of M (robot_dynamics.hpp).
#pragma once

#include <memory>

#include "pera/model/robot_model.hpp"

namespace pera::model {

class EquationsOfMotion {
 public:
  /// Throws std::invalid_argument for a null model.
  explicit EquationsOfMotion(std::shared_ptr<const RobotModel> model);

  int dof() const { return model_->dof(); }
  const RobotModel& model() const { return *model_; }

  /// M(q), symmetric positive definite.
  Matrix mass_matrix(const Vector& q) const { return model_->mass_matrix(q); }
  /// C(q, v) v + dV/dq(q) [N m].
  Vector nonlinear_effects(const Vector& q, const Vector& v) const;
  /// Both of the above from one evaluation of the model (every stage of an integrator step
  /// needs both): RobotModel::fast_mass_matrix_and_bias when the model has it (the paper's
  /// model, rigid chains), else one AutoDiff evaluation of M.
  void evaluate(const Vector& q, const Vector& v, Matrix& m, Vector& n) const;
  /// Kinetic plus potential energy [J], for conservation checks.
  double energy(const Vector& q, const Vector& v) const;

 private:
  std::shared_ptr<const RobotModel> model_;
};

}  // namespace pera::model
