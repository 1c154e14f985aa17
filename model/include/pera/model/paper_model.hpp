// The paper's analytic 3-DoF PERA model (Table 1 parameters).
//
//   M = [[I1+I2+I3 + a sin^2 q1, 0, I3 cos q1], [0, I2+I3+a, 0], [I3 cos q1, 0, I3]],
//   a = (m1+m2) L1^2,
//   V = -(m1/3 + m2) g L1 cos q1 + (1/3) m2 g L2 b(q),  b = cos q2 sin q1 sin q3 - cos q1 cos q3.
//
// Note (docs/pera_models.md): this M is not the mass matrix of a rigid chain with these kinematics;
// it is the model of the paper's simulation section, reproduced exactly. Its Psi depends on q1
// only.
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
  /// V = -k1 cos q1 + k2 b(q), k1 = (m1/3 + m2) g L1, k2 = m2 g L2 / 3. Every partial derivative
  /// of cos q1 is a sine or cosine of q1 (up to sign). A partial derivative of b in which q2 is
  /// differentiated is one product of sines or cosines of q1, q2, q3; one in which it is not is
  /// cos q2 X - Y with X a derivative of sin q1 sin q3 and Y the same derivative of
  /// cos q1 cos q3: linear in cos q2 in [-1, 1], so extreme at cos q2 = +-1 where it is a sine or
  /// cosine of (q1 + A) +- (q3 + B). So every partial derivative of b, of any order, is at most 1
  /// in magnitude, and of V at most k2, plus k1 when only q1 is differentiated.
  double potential_derivative_bound(std::span<const int> joints) const override;

  /// M(q) a + C(q, v) v (+ dV/dq(q)) in closed form. M depends on q1 alone, through
  /// M11 = I1 + I2 + I3 + a sin^2 q1 and M13 = M31 = I3 cos q1, so the Christoffel symbols leave
  ///   (C v)_1 = a sin q1 cos q1 v1^2,  (C v)_2 = 0,  (C v)_3 = -I3 sin q1 v1^2
  /// (docs/pera_models.md derives them). The same torque as the port-Hamiltonian u_ff of this M
  /// (control/port_hamiltonian.hpp, which stays the reference in the tests), without AutoDiff.
  /// False, `torque` untouched, for vectors of another size than 3.
  bool fast_inverse_dynamics(const Vector& q, const Vector& v, const Vector& a, WithGravity gravity,
                             Vector& torque) const noexcept override;

  /// M(q) and C(q, v) v + dV/dq(q) in closed form, from one sine and cosine per joint.
  /// False, outputs untouched, for vectors of another size than 3.
  bool fast_mass_matrix_and_bias(const Vector& q, const Vector& v, Matrix& mass_matrix,
                                 Vector& bias) const noexcept override;

  const PaperModelParameters& parameters() const { return p_; }

  template <typename Scalar>
  VectorX<Scalar> potential_gradient_impl(const VectorX<Scalar>& q) const {
    using std::cos;
    using std::sin;
    const Scalar s1 = sin(q(0)), c1 = cos(q(0));
    const Scalar s2 = sin(q(1)), c2 = cos(q(1));
    const Scalar s3 = sin(q(2)), c3 = cos(q(2));
    const double k1 = (p_.m1 / 3.0 + p_.m2) * p_.g * p_.L1;
    const double k2 = p_.m2 * p_.g * p_.L2 / 3.0;
    VectorX<Scalar> g(3);
    g(0) = k1 * s1 + k2 * (c2 * c1 * s3 + s1 * c3);
    g(1) = -k2 * s2 * s1 * s3;
    g(2) = k2 * (c2 * s1 * c3 + c1 * s3);
    return g;
  }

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
