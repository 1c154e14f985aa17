// The paper model's closed-form dynamics (PaperModel::fast_inverse_dynamics) against the
// computations they replaced on every tick, kept as the references: the port-Hamiltonian
// feedforward (AutoDiff derivatives of M, the reversed Cholesky factor, Lie brackets) and the
// Christoffel inverse dynamics from AutoDiff derivatives of M (model/robot_dynamics.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pera/control/port_hamiltonian.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/robot_dynamics.hpp"

namespace pera::model {
namespace {

Vector random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(3);
  for (int i = 0; i < 3; ++i) v(i) = u(rng);
  return v;
}

// Table 1's model and one with other masses, lengths and inertias (a sweep's m2 draw, a heavier
// arm), so that no term is checked only at the default values.
PaperModelParameters other_parameters() {
  PaperModelParameters p;
  p.L1 = 0.41;
  p.L2 = 0.37;
  p.m1 = 3.7;
  p.m2 = 1.19;
  p.I1 = 0.05;
  p.I2 = 7e-3;
  p.I3 = 0.013;
  return p;
}

// The closed form is what the law uses for u_ff (control::feedforward_torque); it equals the
// port-Hamiltonian u_ff of the same M to 1e-12 relative. Both are exact up to round-off: the
// closed form takes a dozen operations, the port-Hamiltonian side a few hundred through a
// Cholesky factor of an M whose condition is below 1e3 here, so they agree to about 1e-15
// relative; a wrong sign or a lost Coriolis term would be off by order one.
TEST(PaperModelDynamics, ClosedFormFeedforwardEqualsThePortHamiltonianOne) {
  std::mt19937 rng(20);
  for (const PaperModel& model : {PaperModel(), PaperModel(other_parameters())}) {
    for (int trial = 0; trial < 500; ++trial) {
      const Vector q = random_vector(rng, 3.2);
      const Vector qd = random_vector(rng, 3.0);
      const Vector qdd = random_vector(rng, 10.0);
      Vector closed;
      ASSERT_TRUE(model.fast_inverse_dynamics(q, qd, qdd, WithGravity::kNo, closed));
      const Vector reference = control::port_hamiltonian_feedforward_torque(model, q, qd, qdd);
      EXPECT_LE((closed - reference).norm(), 1e-12 * reference.norm()) << "trial " << trial;
      // The law's u_ff is the closed form, bit for bit.
      EXPECT_EQ(control::feedforward_torque(model, q, qd, qdd), closed);
    }
  }
}

// With gravity: M a + C v + dV/dq against the Christoffel inverse dynamics from AutoDiff
// derivatives of M and the model's gravity formula (the same tolerance, the same reasons).
TEST(PaperModelDynamics, ClosedFormInverseDynamicsEqualsTheChristoffelOne) {
  std::mt19937 rng(21);
  for (const PaperModel& model : {PaperModel(), PaperModel(other_parameters())}) {
    for (int trial = 0; trial < 500; ++trial) {
      const Vector q = random_vector(rng, 3.2);
      const Vector qd = random_vector(rng, 3.0);
      const Vector qdd = random_vector(rng, 10.0);
      Vector closed;
      ASSERT_TRUE(model.fast_inverse_dynamics(q, qd, qdd, WithGravity::kYes, closed));
      const Vector reference = inverse_dynamics(model, q, qd, qdd);
      EXPECT_LE((closed - reference).norm(), 1e-12 * reference.norm()) << "trial " << trial;
    }
  }
}

// Vectors of another size: no torque, the output untouched (the control path checks the
// trajectory's sizes before, this is the model's own guard).
TEST(PaperModelDynamics, ClosedFormRefusesOtherSizes) {
  const PaperModel model;
  Vector untouched = Vector::Constant(3, 7.0);
  const Vector three = Vector::Constant(3, 0.3), two = Vector::Constant(2, 0.3);
  EXPECT_FALSE(model.fast_inverse_dynamics(two, three, three, WithGravity::kNo, untouched));
  EXPECT_FALSE(model.fast_inverse_dynamics(three, two, three, WithGravity::kNo, untouched));
  EXPECT_FALSE(model.fast_inverse_dynamics(three, three, two, WithGravity::kYes, untouched));
  EXPECT_EQ(untouched, Vector::Constant(3, 7.0));
}

}  // namespace
}  // namespace pera::model
