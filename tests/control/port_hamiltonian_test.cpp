// The port-Hamiltonian machinery against independent computations.
#include "pera/control/port_hamiltonian.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <memory>
#include <random>
#include <vector>

#include "coupled_test_model.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/robot_dynamics.hpp"

namespace pera::control {

using namespace pera::model;  // the robot models and their dynamics
namespace {

struct ModelCase {
  const char* label;
  std::shared_ptr<const RobotModel> model;
};

std::vector<ModelCase> models() {
  return {{"paper", std::make_shared<PaperModel>()},
          {"coupled3", std::make_shared<testing::CoupledTestModel>(3)},
          {"coupled5", std::make_shared<testing::CoupledTestModel>(5)}};
}

Vector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

// u_ff of eq. (ud) must be M(q_d) q_d_ddot + C(q_d, q_d_dot) q_d_dot, with C from Christoffel
// symbols of exact derivatives of M: a computation that shares nothing with Psi, P, J or the
// Lie brackets. 1e-9 relative: both sides are exact up to round-off (~1e-15 per operation, a
// few hundred operations, condition of M below 1e3), so anything above 1e-9 is a formula error;
// the wrong bracket sign is off by tens of percent.
TEST(PortHamiltonian, FeedforwardEqualsInverseDynamicsWithoutGravity) {
  std::mt19937 rng(42);
  for (const auto& c : models()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 200; ++trial) {
      const Vector q = random_vector(rng, n, 3.0);
      const Vector qd = random_vector(rng, n, 2.0);
      const Vector qdd = random_vector(rng, n, 5.0);
      const Vector u_ff = port_hamiltonian_feedforward_torque(*c.model, q, qd, qdd);
      const Vector expected = c.model->mass_matrix(q) * qdd + coriolis_forces(*c.model, q, qd);
      EXPECT_LE((u_ff - expected).norm(), 1e-9 * expected.norm())
          << c.label << " trial " << trial << "\nu_ff = " << u_ff.transpose()
          << "\nM qdd + C qd = " << expected.transpose();
    }
  }
}

// The paper's model cannot distinguish the bracket sign (docs/control_law.md, "The gyroscopic
// matrix J"); the coupled model must.
// With the sign flipped (J -> -J) the identity must fail clearly, or the test above is blind.
// (q_d_ddot = 0 here: the sign only acts on the velocity terms.)
TEST(PortHamiltonian, CoupledModelDetectsTheBracketSign) {
  const testing::CoupledTestModel model(3);
  std::mt19937 rng(7);
  const Vector q = random_vector(rng, 3, 2.0);
  const Vector qd = random_vector(rng, 3, 2.0);
  const PsiDerivatives d = psi_derivatives(model, q);
  const Vector p = d.psi_inverse * qd;
  Matrix dpsi_inverse_dt = Matrix::Zero(3, 3);
  for (int k = 0; k < 3; ++k) dpsi_inverse_dt += d.dpsi_inverse[k] * qd(k);
  const Vector p_dot = dpsi_inverse_dt * qd;
  const Matrix j = gyroscopic_matrix(d, p);
  const Vector flipped = d.psi_inverse.transpose() * (p_dot + j * p);
  const Vector expected = coriolis_forces(model, q, qd);
  EXPECT_GT((flipped - expected).norm(), 0.1 * expected.norm());
}

// Psi is the lower Cholesky factor of M^-1: Psi Psi^T M = I (checked without inverting M),
// lower triangular with a positive diagonal. 1e-12: round-off of 3 small products.
TEST(PortHamiltonian, PsiIsTheCholeskyFactorOfTheInverseMassMatrix) {
  std::mt19937 rng(1);
  for (const auto& c : models()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 100; ++trial) {
      const Vector q = random_vector(rng, n, 3.0);
      const Matrix m = c.model->mass_matrix(q);
      const Matrix p = psi(*c.model, q);
      EXPECT_LE((p * p.transpose() * m - Matrix::Identity(n, n)).norm(), 1e-12) << c.label;
      for (int i = 0; i < n; ++i) {
        EXPECT_GT(p(i, i), 0.0);
        for (int j = i + 1; j < n; ++j) EXPECT_EQ(p(i, j), 0.0);
      }
    }
  }
}

// P = Psi^-1 q_dot equals Psi^T p with p = M q_dot (two routes to the same coordinates), and
// 1/2 P^T P is the kinetic energy. 1e-12: round-off of a few 3x3 products.
TEST(PortHamiltonian, MomentumCoordinates) {
  std::mt19937 rng(9);
  for (const auto& c : models()) {
    const int n = c.model->dof();
    const Vector q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 2.0);
    const Vector p = momentum(*c.model, q, qd);
    const Vector expected = psi(*c.model, q).transpose() * (c.model->mass_matrix(q) * qd);
    EXPECT_LE((p - expected).norm(), 1e-12 * (1.0 + p.norm())) << c.label;
    EXPECT_NEAR(0.5 * p.squaredNorm(), kinetic_energy(*c.model, q, qd), 1e-12) << c.label;
  }
}

// J(q, P) is skew-symmetric, and P^T J P = 0 (the gyroscopic forces do no work).
TEST(PortHamiltonian, GyroscopicMatrixIsSkewSymmetric) {
  std::mt19937 rng(3);
  for (const auto& c : models()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 50; ++trial) {
      const Vector q = random_vector(rng, n, 3.0);
      const Vector p = random_vector(rng, n, 2.0);
      const Matrix j = gyroscopic_matrix(psi_derivatives(*c.model, q), p);
      EXPECT_LE((j + j.transpose()).norm(), 1e-14 * (1.0 + j.norm())) << c.label;
      EXPECT_NEAR(p.dot(j * p), 0.0, 1e-12 * (1.0 + j.norm()));
    }
  }
}

// The AutoDiff derivatives of Psi and Psi^-1 agree with central differences. Step 1e-5: the
// truncation error is ~h^2 |Psi'''| ~ 1e-10, round-off ~ eps / h ~ 1e-11, so 1e-7 absolute on
// entries of order 1-10 is a bound a wrong derivative cannot meet.
TEST(PortHamiltonian, ExactDerivativesAgreeWithCentralDifferences) {
  std::mt19937 rng(5);
  const double h = 1e-5;
  for (const auto& c : models()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 20; ++trial) {
      const Vector q = random_vector(rng, n, 3.0);
      const PsiDerivatives d = psi_derivatives(*c.model, q);
      EXPECT_LE((d.psi - psi(*c.model, q)).norm(), 1e-12);
      for (int k = 0; k < n; ++k) {
        Vector qp = q, qm = q;
        qp(k) += h;
        qm(k) -= h;
        const Matrix fd = (psi(*c.model, qp) - psi(*c.model, qm)) / (2.0 * h);
        EXPECT_LE((psi_partial(d, k) - fd).cwiseAbs().maxCoeff(), 1e-7) << c.label << " k=" << k;
        const Matrix fd_inv = (psi(*c.model, qp).inverse() - psi(*c.model, qm).inverse()) / (2 * h);
        EXPECT_LE((d.dpsi_inverse[k] - fd_inv).cwiseAbs().maxCoeff(), 1e-7) << c.label;
      }
    }
  }
}

// Properties of any Lie bracket: [Psi_i, Psi_i] = 0, and the bracket
// is antisymmetric in i and j.
TEST(PortHamiltonian, LieBracketIsAntisymmetric) {
  const testing::CoupledTestModel model(4);
  Vector q(4);
  q << 0.3, -1.2, 2.0, 0.7;
  const PsiDerivatives d = psi_derivatives(model, q);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LE(psi_lie_bracket(d, i, i).norm(), 1e-15);
    for (int j = 0; j < 4; ++j) {
      EXPECT_LE((psi_lie_bracket(d, i, j) + psi_lie_bracket(d, j, i)).norm(), 1e-14);
    }
  }
}

// The Christoffel reference itself, checked against a third method: the energy balance.
// Along any motion d/dt (1/2 v^T M v) = v^T (M a + 1/2 Mdot v), and with
// M a = u - C v this gives v^T (Mdot - 2C) v = 0 (skew-symmetry of Mdot - 2C).
TEST(RobotDynamics, MdotMinusTwoCIsSkewAlongTheMotion) {
  std::mt19937 rng(11);
  const testing::CoupledTestModel model(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector q = random_vector(rng, 3, 2.0);
    const Vector v = random_vector(rng, 3, 2.0);
    const Matrix mdot = (model.mass_matrix(q + h * v) - model.mass_matrix(q - h * v)) / (2.0 * h);
    const double lhs = v.dot(mdot * v);
    const double rhs = 2.0 * v.dot(coriolis_forces(model, q, v));
    // Central difference with h = 1e-6: error ~1e-9 relative on entries of order 1-10.
    EXPECT_NEAR(lhs, rhs, 1e-7 * (1.0 + std::abs(lhs)));
  }
}

}  // namespace
}  // namespace pera::control
