// A test robot model whose mass matrix depends on every joint, with a dof chosen at
// construction. The paper's model cannot tell the Lie-bracket sign apart (its Psi depends on q1
// only); this one can. M(q) = A(q) A(q)^T + 0.5 I is symmetric positive definite for every q.
#pragma once

#include <cmath>
#include <limits>

#include "pera/model/robot_model.hpp"

namespace pera::control::testing {

using namespace pera::model;  // the robot models and their dynamics

class CoupledTestModel final : public RobotModelBase<CoupledTestModel> {
 public:
  explicit CoupledTestModel(int dof) : n_(dof) {}
  int dof() const override { return n_; }
  std::string name() const override { return "coupled-test"; }

  template <typename Scalar>
  MatrixX<Scalar> mass_matrix_impl(const VectorX<Scalar>& q) const {
    using std::cos;
    using std::sin;
    MatrixX<Scalar> a(n_, n_);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        const int k = (i + j + 1) % n_;
        a(i, j) = (i == j ? 1.0 : 0.2) + 0.3 * sin(q(i) + 2.0 * q(j)) + 0.25 * cos(q(k)) * q(j);
      }
    MatrixX<Scalar> m = a * a.transpose();
    for (int i = 0; i < n_; ++i) m(i, i) += 0.5;
    return m;
  }

  double potential_energy(const Vector& q) const override {
    double v = 0.0;
    for (int i = 0; i < n_; ++i) v += (i + 1.0) * (1.0 - std::cos(q(i)));
    return v + 0.3 * std::sin(q(0) * q(n_ - 1));
  }
  template <typename Scalar>
  VectorX<Scalar> potential_gradient_impl(const VectorX<Scalar>& q) const {
    using std::cos;
    using std::sin;
    VectorX<Scalar> g(n_);
    for (int i = 0; i < n_; ++i) g(i) = (i + 1.0) * sin(q(i));
    const Scalar c = 0.3 * cos(q(0) * q(n_ - 1));
    g(0) += c * q(n_ - 1);
    g(n_ - 1) += c * q(0);
    return g;
  }
  /// sin(q1 q_n) has derivatives that grow with |q|: no global bound.
  double potential_derivative_bound(std::span<const int>) const override {
    return std::numeric_limits<double>::infinity();
  }

 private:
  int n_;
};

}  // namespace pera::control::testing
