// The rigid chain's recursive Newton-Euler inverse dynamics
// (RigidChainModel::fast_inverse_dynamics) against computations it shares nothing with: the
// port-Hamiltonian feedforward (AutoDiff derivatives of the composite-rigid-body M, Cholesky, Lie
// brackets), the Christoffel inverse dynamics, the chain's own gravity formula, and the closed-form
// equations of a planar double pendulum. Chains: the PERA URDF, a 2-DoF and a 6-DoF chain built
// here from primitive solids.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pera/control/port_hamiltonian.hpp"
#include "pera/model/rigid_chain_model.hpp"
#include "pera/model/robot_dynamics.hpp"
#include "pera/urdf/urdf_robot_model.hpp"
#include "test_chains.hpp"

namespace pera::model {
namespace {

using testing::Pendulum;
using testing::six_dof_chain;

Vector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

struct Chain {
  std::string label;
  std::shared_ptr<const RigidChainModel> model;
};

std::vector<Chain> chains() {
  return {{"pera", urdf::make_urdf_robot_model(urdf::RobotDescription::load(
                       std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"))},
          {"double_pendulum", std::make_shared<RigidChainModel>(Pendulum{}.model())},
          {"six_dof", std::make_shared<RigidChainModel>(six_dof_chain())}};
}

// The identity: u_ff by recursive Newton-Euler (what the law now uses on a rigid chain)
// equals the port-Hamiltonian u_ff from AutoDiff derivatives of M. 1e-10 relative: both are
// exact up to round-off (~1e-16 per operation, a few hundred operations; the condition of M is
// below 1e4 on these chains, which the Cholesky factors carry into the port-Hamiltonian side),
// while any formula error (a lost Coriolis or parallel-axis term) is of order one.
TEST(RigidChainInverseDynamics, FeedforwardEqualsThePortHamiltonianFeedforward) {
  std::mt19937 rng(2026);
  for (const Chain& c : chains()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 200; ++trial) {
      const Vector q = random_vector(rng, n, 3.0);
      const Vector qd = random_vector(rng, n, 2.0);
      const Vector qdd = random_vector(rng, n, 5.0);
      Vector rnea;
      ASSERT_TRUE(c.model->fast_inverse_dynamics(q, qd, qdd, WithGravity::kNo, rnea));
      const Vector reference = control::port_hamiltonian_feedforward_torque(*c.model, q, qd, qdd);
      EXPECT_LE((rnea - reference).norm(), 1e-10 * reference.norm())
          << c.label << " trial " << trial << "\nRNEA = " << rnea.transpose()
          << "\nport-Hamiltonian = " << reference.transpose();
      // The law's entry point takes the fast path on a rigid chain: the very same numbers.
      EXPECT_EQ(control::feedforward_torque(*c.model, q, qd, qdd), rnea) << c.label;
    }
  }
}

// With gravity, the whole inverse dynamics against the Christoffel one
// (M a + C v + dV/dq, model/robot_dynamics), and at rest against the chain's own gravity formula
// (a sum of first moments, no accelerations): same tolerance argument as above; at rest both are
// sums of a few products, so 1e-12 relative.
TEST(RigidChainInverseDynamics, WithGravityEqualsChristoffelAndTheGravityTorque) {
  std::mt19937 rng(9);
  for (const Chain& c : chains()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 100; ++trial) {
      const Vector q = random_vector(rng, n, 3.0);
      const Vector qd = random_vector(rng, n, 2.0);
      const Vector qdd = random_vector(rng, n, 5.0);
      Vector tau;
      ASSERT_TRUE(c.model->fast_inverse_dynamics(q, qd, qdd, WithGravity::kYes, tau));
      const Vector expected = inverse_dynamics(*c.model, q, qd, qdd);
      EXPECT_LE((tau - expected).norm(), 1e-10 * expected.norm()) << c.label << " " << trial;
      Vector at_rest;
      ASSERT_TRUE(c.model->fast_inverse_dynamics(q, Vector::Zero(n), Vector::Zero(n),
                                                 WithGravity::kYes, at_rest));
      const Vector gravity = c.model->potential_gradient(q);
      EXPECT_LE((at_rest - gravity).norm(), 1e-12 * gravity.norm()) << c.label << " " << trial;
    }
  }
}

// The double pendulum's textbook equations (relative angle q2, h = m2 l1 lc2 sin q2):
//   M11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2)
//   M12 = I2 + m2 (lc2^2 + l1 lc2 cos q2),  M22 = I2 + m2 lc2^2
//   (C v)1 = -h (2 v1 v2 + v2^2),  (C v)2 = h v1^2,
// I the inertias about the axis through the COM. Written by hand here, they share nothing with
// the code. 1e-12 relative: a few dozen operations of round-off.
TEST(RigidChainInverseDynamics, DoublePendulumClosedForm) {
  const Pendulum p;
  const RigidChainModel model = p.model();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector q = random_vector(rng, 2, 3.0);
    const Vector v = random_vector(rng, 2, 2.0);
    const Vector a = random_vector(rng, 2, 5.0);
    const double c2 = std::cos(q(1)), h = p.m2 * p.l1 * p.lc2 * std::sin(q(1));
    const double m11 = p.i1() + p.i2() + p.m1 * p.lc1 * p.lc1 +
                       p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2.0 * p.l1 * p.lc2 * c2);
    const double m12 = p.i2() + p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2);
    const double m22 = p.i2() + p.m2 * p.lc2 * p.lc2;
    Vector expected(2);
    expected << m11 * a(0) + m12 * a(1) - h * (2.0 * v(0) * v(1) + v(1) * v(1)),
        m12 * a(0) + m22 * a(1) + h * v(0) * v(0);
    Vector tau;
    ASSERT_TRUE(model.fast_inverse_dynamics(q, v, a, WithGravity::kNo, tau));
    EXPECT_LE((tau - expected).norm(), 1e-12 * expected.norm()) << "trial " << trial;
  }
}

}  // namespace
}  // namespace pera::model
