// The models' AutoDiff gravity torque and their global bounds of V's partial derivatives
// (RobotModel::potential_derivative_bound), checked independently: the AutoDiff Hessian against
// finite differences of the double gravity torque, the bounds against derivatives of orders 1 to
// 4 at many random configurations (orders 3 and 4 by finite differences of the exact Hessian),
// and the PERA URDF's bounds against the paper's closed-form constants (the URDF reproduces the
// paper's V).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pera/model/paper_model.hpp"
#include "pera/model/rigid_chain_model.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::model {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;

Vector random_q(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-3.2, 3.2);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

// Row i of the Hessian of V at q, from the AutoDiff gravity torque (exact up to round-off).
Matrix hessian(const RobotModel& m, const Vector& q) {
  const AutoDiffVector g = m.potential_gradient_autodiff(seed_autodiff(q));
  const int n = m.dof();
  Matrix h = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    if (g(i).derivatives().size() > 0) h.row(i) = g(i).derivatives().head(n).transpose();
  }
  return h;
}

Vector unit(int n, int k) {
  Vector e = Vector::Zero(n);
  e(k) = 1.0;
  return e;
}

double bound(const RobotModel& m, std::initializer_list<int> joints) {
  return m.potential_derivative_bound(std::span<const int>(joints.begin(), joints.size()));
}

struct Models {
  PaperModel paper;
  std::shared_ptr<const RigidChainModel> pera =
      urdf::make_urdf_robot_model(urdf::RobotDescription::load(kRepo + "/assets/pera/pera.urdf"));
  // Offsets, rotated joint frames, an x axis and rotated inertials: a chain whose bounds come
  // from the triangle inequality, not from a coincidence of its geometry.
  std::shared_ptr<const RigidChainModel> lumped = urdf::make_urdf_robot_model(
      urdf::RobotDescription::load(kRepo + "/tests/data/urdf/lumped.urdf"));
  std::vector<const RobotModel*> all() const { return {&paper, pera.get(), lumped.get()}; }
};

// The AutoDiff value is the double gravity torque (the same template); its derivatives match
// central differences of the double one. Step 1e-5: truncation ~ K s^2 / 6 ~ 1e-10 N m, round-off
// ~ 1e-15 * 10 / 1e-5 = 1e-9 N m; 1e-7 is far above both and far below any real error (a wrong
// entry of size ~1).
TEST(PotentialGradientAutodiff, IsTheGravityTorqueWithItsExactHessian) {
  const Models models;
  std::mt19937 rng(3);
  for (const RobotModel* m : models.all()) {
    const int n = m->dof();
    for (int trial = 0; trial < 50; ++trial) {
      const Vector q = random_q(rng, n);
      const AutoDiffVector g = m->potential_gradient_autodiff(seed_autodiff(q));
      const Vector gd = m->potential_gradient(q);
      const Matrix h = hessian(*m, q);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(g(i).value(), gd(i), 1e-13 * (1.0 + std::abs(gd(i)))) << m->name();
        for (int k = 0; k < n; ++k) {
          const double s = 1e-5;
          const double fd = (m->potential_gradient(Vector(q + s * unit(n, k)))(i) -
                             m->potential_gradient(Vector(q - s * unit(n, k)))(i)) /
                            (2 * s);
          EXPECT_NEAR(h(i, k), fd, 1e-7) << m->name() << " i " << i << " k " << k;
        }
      }
      // The Hessian of a potential is symmetric.
      EXPECT_LE((h - h.transpose()).cwiseAbs().maxCoeff(), 1e-12) << m->name();
    }
  }
}

// Orders 1 and 2 exactly; order 3 by central differences of the exact Hessian (step 1e-4:
// truncation <= s^2 / 6 K5 ~ 2e-8 N m, round-off ~ 1e-15 * 10 / 1e-4 = 1e-10 N m), order 4 by
// second central differences (step 1e-3: truncation ~ s^2 / 12 K6 ~ 1e-6 N m, round-off
// ~ 1e-15 * 10 / 1e-6 = 1e-8 N m). The allowances are those errors, not a loosened bound.
TEST(PotentialDerivativeBound, HoldsForOrdersOneToFourAtRandomConfigurations) {
  const Models models;
  std::mt19937 rng(11);
  for (const RobotModel* m : models.all()) {
    const int n = m->dof();
    for (int trial = 0; trial < 300; ++trial) {
      const Vector q = random_q(rng, n);
      const Vector g = m->potential_gradient(q);
      const Matrix h = hessian(*m, q);
      std::vector<Matrix> hp(static_cast<std::size_t>(n)), hm(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        hp[static_cast<std::size_t>(k)] = hessian(*m, Vector(q + 1e-4 * unit(n, k)));
        hm[static_cast<std::size_t>(k)] = hessian(*m, Vector(q - 1e-4 * unit(n, k)));
      }
      for (int i = 0; i < n; ++i) {
        EXPECT_LE(std::abs(g(i)), bound(*m, {i}) + 1e-12) << m->name();
        for (int j = 0; j < n; ++j) {
          EXPECT_LE(std::abs(h(i, j)), bound(*m, {i, j}) + 1e-12) << m->name();
          for (int k = 0; k < n; ++k) {
            const auto uk = static_cast<std::size_t>(k);
            const double third = (hp[uk](i, j) - hm[uk](i, j)) / 2e-4;
            EXPECT_LE(std::abs(third), bound(*m, {i, j, k}) + 1e-7)
                << m->name() << " (" << i << j << k << ") at " << q.transpose();
          }
        }
      }
      if (trial % 10 != 0) continue;  // order 4 costs 4 n^2 Hessians: on a subset
      const double s = 1e-3;
      for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) {
          const Vector ek = s * unit(n, k), el = s * unit(n, l);
          const Matrix fourth =
              (hessian(*m, Vector(q + ek + el)) - hessian(*m, Vector(q + ek - el)) -
               hessian(*m, Vector(q - ek + el)) + hessian(*m, Vector(q - ek - el))) /
              (4 * s * s);
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
              EXPECT_LE(std::abs(fourth(i, j)), bound(*m, {i, j, k, l}) + 1e-5)
                  << m->name() << " (" << i << j << k << l << ")";
            }
        }
    }
  }
}

// The bounds are not vacuous: for the paper's model (and the PERA URDF, the same V) they are the
// exact maxima, which the pure derivatives d^3 V / dq_m^3 come within a few percent of at random
// configurations (each is a sum of a sine and a product of sines of the angles).
TEST(PotentialDerivativeBound, IsReachedByThePapersModel) {
  const Models models;
  std::mt19937 rng(5);
  for (const RobotModel* m : {static_cast<const RobotModel*>(&models.paper),
                              static_cast<const RobotModel*>(models.pera.get())}) {
    std::array<double, 3> largest{};
    for (int trial = 0; trial < 3000; ++trial) {
      const Vector q = random_q(rng, 3);
      for (int k = 0; k < 3; ++k) {
        const double third = (hessian(*m, Vector(q + 1e-4 * unit(3, k)))(k, k) -
                              hessian(*m, Vector(q - 1e-4 * unit(3, k)))(k, k)) /
                             2e-4;
        largest[static_cast<std::size_t>(k)] =
            std::max(largest[static_cast<std::size_t>(k)], std::abs(third));
      }
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(largest[static_cast<std::size_t>(k)], 0.9 * bound(*m, {k, k, k}))
          << m->name() << " joint " << k;
    }
  }
}

// Independent: the paper's constants, k1 = (m1/3 + m2) g L1 and k2 = m2 g L2 / 3 from Table 1.
// The PERA URDF's chain bound (from its offsets) must give the same: k1 + k2 when only the
// shoulder pitch is differentiated, k2 as soon as a later joint is.
TEST(PotentialDerivativeBound, ThePeraUrdfGivesThePapersConstants) {
  const Models models;
  const double k1 = (2.9 / 3 + 1.0) * 9.81 * 0.32;
  const double k2 = 1.0 * 9.81 * 0.48 / 3;
  for (const RobotModel* m : {static_cast<const RobotModel*>(&models.paper),
                              static_cast<const RobotModel*>(models.pera.get())}) {
    EXPECT_NEAR(bound(*m, {0, 0, 0}), k1 + k2, 1e-12) << m->name();
    EXPECT_NEAR(bound(*m, {0, 0, 0, 0}), k1 + k2, 1e-12) << m->name();
    EXPECT_NEAR(bound(*m, {0, 1, 0}), k2, 1e-12) << m->name();
    EXPECT_NEAR(bound(*m, {2, 0, 0}), k2, 1e-12) << m->name();
    EXPECT_NEAR(bound(*m, {1, 1, 1, 2}), k2, 1e-12) << m->name();
  }
}

}  // namespace
}  // namespace pera::model
