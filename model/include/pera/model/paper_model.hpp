// The paper's analytic 3-DoF PERA model (Table 1 parameters).
//
//   M = [[I1+I2+I3 + a sin^2 q1, 0, I3 cos q1], [0, I2+I3+a, 0], [I3 cos q1, 0, I3]],
//   a = (m1+m2) L1^2,
//   V = -(m1/3 + m2) g L1 cos q1 + (1/3) m2 g L2 b(q),  b = cos q2 sin q1 sin q3 - cos q1 cos q3.
//
// Note (docs/pera_models.md): this M is not the mass matrix of a rigid chain with these kinematics; it is
// the model of the paper's simulation section, reproduced exactly. Its Psi depends on q1 only.
#pragma once

#include "pera/model/robot_model.hpp"

namespace pera::model {

/// Table 1 of the paper (SI units).
struct PaperModelParameters {
  double g = kStandardGravity;
  double L1 = 0.32;
  double L2 = 0.48;
  double m1 = 2.9;
  double m2 = 1.0;
  double I1 = 0.03;
  double I2 = 4e-3;
  double I3 = 0.02;
};

class PaperModel final : public RobotModelBase<PaperModel> {
 public:
  /// Throws std::invalid_argument for non-positive masses, lengths or inertias, or g < 0.
  explicit PaperModel(const PaperModelParameters& parameters = {});

  int dof() const override { return 3; }
  std::string name() const override { return "paper"; }
  double potential_energy(const Vector& q) const override;
  Vector potential_gradient(const Vector& q) const override;

  const PaperModelParameters& parameters() const { return p_; }

  template <typename Scalar>
  MatrixX<Scalar> mass_matrix_impl(const VectorX<Scalar>& q) const {
    using std::cos;
    using std::sin;
    const double a = (p_.m1 + p_.m2) * p_.L1 * p_.L1;
    const Scalar s1 = sin(q(0));
    const Scalar c1 = cos(q(0));
    MatrixX<Scalar> m = MatrixX<Scalar>::Zero(3, 3);
    m(0, 0) = p_.I1 + p_.I2 + p_.I3 + a * s1 * s1;
    m(1, 1) = Scalar(p_.I2 + p_.I3 + a);
    m(2, 2) = Scalar(p_.I3);
    m(0, 2) = p_.I3 * c1;
    m(2, 0) = m(0, 2);
    return m;
  }

 private:
  PaperModelParameters p_;
};

}  // namespace pera::model
