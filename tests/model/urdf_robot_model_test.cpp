// The controller's rigid-body model of the PERA URDF against independent computations: the
// paper's potential (the URDF was built to reproduce it), link Jacobians straight from the
// description's link poses (no lumping, no composite bodies), finite differences of M, and
// the Christoffel inverse dynamics.
#include "pera/urdf/urdf_robot_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "pera/control/port_hamiltonian.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/robot_dynamics.hpp"

namespace pera::urdf {

using namespace pera::model;  // the robot models and their dynamics
namespace {

const std::string kRepo = PERA_SOURCE_DIR;

Vector random_q(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

// M(q) = sum over links of m Jv^T Jv + Jw^T (R I R^T) Jw, with each link's own inertial, its
// world pose from the description and the joint axes through the joints' child-link frames.
Matrix mass_matrix_from_jacobians(const urdf::RobotDescription& d, const Vector& q) {
  const int n = d.dof();
  const auto poses = d.link_poses(q);
  Matrix m = Matrix::Zero(n, n);
  for (std::size_t l = 0; l < d.links().size(); ++l) {
    const urdf::Link& link = d.links()[l];
    if (!link.inertial) continue;
    const Eigen::Isometry3d& t = poses[l];
    const Eigen::Vector3d c = t * link.inertial->com;
    Eigen::Matrix<double, 3, Eigen::Dynamic> jv = Eigen::MatrixXd::Zero(3, n);
    Eigen::Matrix<double, 3, Eigen::Dynamic> jw = Eigen::MatrixXd::Zero(3, n);
    for (int j = link.parent_joint; j >= 0;) {
      const urdf::Joint& joint = d.joints()[static_cast<std::size_t>(j)];
      if (joint.dof_index >= 0) {
        const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(joint.child_link)];
        const Eigen::Vector3d a = frame.linear() * joint.axis;
        jw.col(joint.dof_index) = a;
        jv.col(joint.dof_index) = a.cross(c - frame.translation());
      }
      j = d.links()[static_cast<std::size_t>(joint.parent_link)].parent_joint;
    }
    const Eigen::Matrix3d iw = t.linear() * link.inertial->inertia * t.linear().transpose();
    m += link.inertial->mass * jv.transpose() * jv + jw.transpose() * iw * jw;
  }
  return m;
}

class UrdfRobotModel : public ::testing::Test {
 protected:
  urdf::RobotDescription description =
      urdf::RobotDescription::load(kRepo + "/assets/pera/pera.urdf");
  std::shared_ptr<const model::RigidChainModel> model = make_urdf_robot_model(description);
};

// The URDF's masses and COMs were chosen so that its potential is exactly the paper's
// (assets/pera/pera.urdf header). Both are sums of a few terms of size ~10 N m: 1e-12 absolute
// is round-off, and a COM off by 1 um would show as ~3e-5 N m.
TEST_F(UrdfRobotModel, GravityEqualsThePapersPotentialGradient) {
  const model::PaperModel paper;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector q = random_q(rng, 3, 3.2);
    const Vector g = model->potential_gradient(q);
    const Vector expected = paper.potential_gradient(q);
    EXPECT_LE((g - expected).cwiseAbs().maxCoeff(), 1e-12) << "q = " << q.transpose();
    EXPECT_NEAR(model->potential_energy(q), paper.potential_energy(q), 1e-12);
  }
  EXPECT_EQ(model->dof(), 3);
  EXPECT_EQ(model->name(), "urdf:pera");
}

// Two computations that share only the description: composite rigid bodies on lumped bodies
// vs. per-link Jacobians. Entries are ~0.01..0.4 kg m^2; 1e-10 is far above round-off (~1e-16)
// and far below any physical error (a lost parallel-axis term is ~0.01).
TEST_F(UrdfRobotModel, MassMatrixEqualsLinkJacobianSum) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector q = random_q(rng, 3, 3.2);
    const Matrix m = model->mass_matrix(q);
    const Matrix expected = mass_matrix_from_jacobians(description, q);
    EXPECT_LE((m - expected).cwiseAbs().maxCoeff(), 1e-10) << "q = " << q.transpose();
    EXPECT_EQ(m, m.transpose());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(m).eigenvalues()(0), 0.0);
  }
  // By hand at q = 0 (arm hanging): M11 is the inertia about the shoulder's y axis, the links'
  // iyy from the URDF plus m d^2 for COMs at L1/3 and L1 + L2/3 below the shoulder. The
  // physical chain's M11 is ~6x the paper's 0.054 (docs/pera_models.md).
  const Matrix m0 = model->mass_matrix(Vector::Zero(3));
  const double m11 = 0.00015809996831147062 + 0.02068709620058566 + 2.9 * std::pow(0.32 / 3.0, 2) +
                     0.027563624779502627 + 1.0 * std::pow(0.32 + 0.48 / 3.0, 2);
  EXPECT_NEAR(m0(0, 0), m11, 1e-15);
}

// The AutoDiff derivatives of M (what Psi's derivatives and the Christoffel symbols use) against
// central differences of the double M: step 1e-5 leaves truncation ~1e-10 * |M'''| and
// cancellation ~1e-16 / 1e-5; 1e-8 sits above both and below any real slope error.
TEST_F(UrdfRobotModel, AutoDiffDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(13);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector q = random_q(rng, 3, 3.0);
    const AutoDiffMatrix ad = model->mass_matrix_autodiff(seed_autodiff(q));
    for (int k = 0; k < 3; ++k) {
      Vector qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      const Matrix fd = (model->mass_matrix(qp) - model->mass_matrix(qm)) / (2.0 * h);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          // Same formula, other evaluation order: round-off only.
          EXPECT_NEAR(ad(i, j).value(), model->mass_matrix(q)(i, j), 1e-15);
          const auto& der = ad(i, j).derivatives();
          const double exact = der.size() > 0 ? der(k) : 0.0;
          EXPECT_NEAR(exact, fd(i, j), 1e-8) << "dM" << i << j << "/dq" << k;
        }
    }
  }
}

// u_ff on the URDF model, by the port-Hamiltonian formula and by recursive Newton-Euler (what
// the law uses), equals its inverse dynamics without gravity (M qdd + C qd, C from Christoffel
// symbols): relative 1e-9 as in the port-Hamiltonian tests (round-off of a few hundred
// operations with M's condition number below 1e3).
TEST_F(UrdfRobotModel, FeedforwardEqualsInverseDynamics) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector q = random_q(rng, 3, 3.0);
    const Vector qd = random_q(rng, 3, 2.0);
    const Vector qdd = random_q(rng, 3, 5.0);
    const Vector expected =
        model::inverse_dynamics(*model, q, qd, qdd) - model->potential_gradient(q);
    const Vector port_hamiltonian =
        control::port_hamiltonian_feedforward_torque(*model, q, qd, qdd);
    EXPECT_LE((port_hamiltonian - expected).norm(), 1e-9 * expected.norm()) << "trial " << trial;
    const Vector u_ff = control::feedforward_torque(*model, q, qd, qdd);
    EXPECT_LE((u_ff - expected).norm(), 1e-9 * expected.norm()) << "trial " << trial;
  }
}

TEST(RigidChainModel, RejectsUnphysicalParameters) {
  model::RigidBody b;
  b.mass = 1.0;
  b.inertia = Eigen::Matrix3d::Identity() * 0.01;
  model::RigidChainParameters p;
  p.bodies = {b};
  EXPECT_NO_THROW(model::RigidChainModel{p});
  p.bodies[0].mass = 0.0;
  EXPECT_THROW(model::RigidChainModel{p}, std::invalid_argument);
  p.bodies[0].mass = 1.0;
  p.bodies[0].axis = Eigen::Vector3d(0, 0, 2);
  EXPECT_THROW(model::RigidChainModel{p}, std::invalid_argument);
  p.bodies[0].axis = Eigen::Vector3d::UnitZ();
  p.bodies[0].inertia(0, 0) = -1.0;
  EXPECT_THROW(model::RigidChainModel{p}, std::invalid_argument);
  p.bodies.clear();
  EXPECT_THROW(model::RigidChainModel{p}, std::invalid_argument);
}

}  // namespace
}  // namespace pera::urdf
