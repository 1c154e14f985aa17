// RobotModel::fast_mass_matrix_and_bias, what each RK4 stage of the model plant evaluates (the
// paper's model in closed form; a rigid chain by one kinematics pass for its composite-rigid-body
// M and Newton-Euler), against what the stages evaluated before and is kept as the reference:
// M(q), C(q, v) v from AutoDiff derivatives of M (Christoffel symbols,
// mass_matrix_and_coriolis_forces) and the model's gravity formula dV/dq.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/rigid_chain_model.hpp"
#include "pera/model/robot_dynamics.hpp"
#include "pera/urdf/urdf_robot_model.hpp"
#include "test_chains.hpp"

namespace pera::model {
namespace {

Vector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

struct Case {
  std::string label;
  std::shared_ptr<const RobotModel> model;
};

std::vector<Case> cases() {
  PaperModelParameters heavier;
  heavier.m1 = 3.7;
  heavier.m2 = 1.19;
  heavier.L1 = 0.41;
  heavier.I3 = 0.013;
  return {{"paper", std::make_shared<PaperModel>()},
          {"paper_heavier", std::make_shared<PaperModel>(heavier)},
          {"pera_urdf", urdf::make_urdf_robot_model(urdf::RobotDescription::load(
                            std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"))},
          {"double_pendulum", std::make_shared<RigidChainModel>(testing::Pendulum{}.model())},
          {"six_dof", std::make_shared<RigidChainModel>(testing::six_dof_chain())}};
}

// 1e-12 relative: both sides are exact up to round-off (a few hundred operations of ~1e-16
// each, on O(1) masses and lengths), while a lost Coriolis, gravity or parallel-axis term is of
// order one. M is compared entry by entry against the largest entry, the bias against its norm
// plus the gravity torque's (the bias nearly cancels at some states).
TEST(FastMassMatrixAndBias, EqualsTheAutoDiffEquationsOfMotion) {
  std::mt19937 rng(2027);
  for (const Case& c : cases()) {
    const int n = c.model->dof();
    for (int trial = 0; trial < 300; ++trial) {
      const Vector q = random_vector(rng, n, 3.2);
      const Vector v = random_vector(rng, n, 3.0);
      Matrix m;
      Vector bias;
      ASSERT_TRUE(c.model->fast_mass_matrix_and_bias(q, v, m, bias)) << c.label;
      Matrix m_ref;
      Vector coriolis;
      mass_matrix_and_coriolis_forces(*c.model, q, v, m_ref, coriolis);
      const Vector gravity = c.model->potential_gradient(q);
      const Vector bias_ref = coriolis + gravity;
      ASSERT_EQ(m.rows(), n);
      ASSERT_EQ(bias.size(), n);
      EXPECT_LE((m - m_ref).cwiseAbs().maxCoeff(), 1e-12 * m_ref.cwiseAbs().maxCoeff())
          << c.label << " trial " << trial;
      EXPECT_LE((bias - bias_ref).norm(), 1e-12 * (bias_ref.norm() + gravity.norm()))
          << c.label << " trial " << trial;
    }
  }
}

// The equations of motion take the fast form: evaluate() gives exactly the model's numbers.
TEST(FastMassMatrixAndBias, IsWhatTheEquationsOfMotionEvaluate) {
  for (const Case& c : cases()) {
    const int n = c.model->dof();
    const EquationsOfMotion eom(c.model);
    const Vector q = Vector::LinSpaced(n, 0.3, 1.1), v = Vector::LinSpaced(n, -0.7, 0.9);
    Matrix m, m_fast;
    Vector bias, bias_fast;
    eom.evaluate(q, v, m, bias);
    ASSERT_TRUE(c.model->fast_mass_matrix_and_bias(q, v, m_fast, bias_fast));
    EXPECT_EQ(m, m_fast) << c.label;
    EXPECT_EQ(bias, bias_fast) << c.label;
  }
}

// The paper's model refuses vectors of another size than 3, outputs untouched.
TEST(FastMassMatrixAndBias, ThePapersModelRefusesOtherSizes) {
  const PaperModel model;
  Matrix m = Matrix::Constant(3, 3, 7.0);
  Vector bias = Vector::Constant(3, 7.0);
  EXPECT_FALSE(model.fast_mass_matrix_and_bias(Vector::Zero(2), Vector::Zero(3), m, bias));
  EXPECT_FALSE(model.fast_mass_matrix_and_bias(Vector::Zero(3), Vector::Zero(4), m, bias));
  EXPECT_EQ(m, Matrix::Constant(3, 3, 7.0));
  EXPECT_EQ(bias, Vector::Constant(3, 7.0));
}

}  // namespace
}  // namespace pera::model
