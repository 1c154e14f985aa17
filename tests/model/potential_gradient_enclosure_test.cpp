// The rigid chain's enclosure of the gravity torque over a box
// (RigidChainModel::potential_gradient_enclosure), checked against points of the box: its value
// against the recursive Newton-Euler gravity torque at the centre (another algorithm: forces and
// moments from the tip in, not the first moments of the enclosure), and its spread against the
// torque at random points and corners of the box, evaluated by the kinematics path
// (potential_gradient). Boxes from 1e-4 rad to wider than a turn, on chains with every kind of
// frame the model handles.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "pera/model/rigid_chain_model.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_robot_model.hpp"
#include "test_chains.hpp"

namespace pera::model {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;

std::shared_ptr<const RigidChainModel> load(const std::string& path) {
  return urdf::make_urdf_robot_model(urdf::RobotDescription::load(kRepo + "/" + path));
}

// For each box: the value at the centre agrees with Newton-Euler, and every sampled point's
// torque lies within the spread. Returns the largest ratio |f(q) - value| / spread seen (how
// much of the spread the samples use: near 1 means the enclosure is tight, above 1 a failure).
double check_boxes(const RigidChainModel& m, double width, int boxes, std::mt19937& rng) {
  const int n = m.dof();
  std::uniform_real_distribution<double> angle(-3.2, 3.2), unit(-1.0, 1.0);
  double used = 0.0;
  for (int b = 0; b < boxes; ++b) {
    Vector c(n), r(n);
    for (int j = 0; j < n; ++j) {
      c(j) = angle(rng);
      r(j) = width * (0.25 + 0.75 * std::abs(unit(rng)));  // widths differ joint to joint
    }
    Vector value, spread;
    EXPECT_TRUE(m.potential_gradient_enclosure(c, r, value, spread));
    Vector rnea;
    const Vector zero = Vector::Zero(n);
    EXPECT_TRUE(m.fast_inverse_dynamics(c, zero, zero, WithGravity::kYes, rnea));
    for (int i = 0; i < n; ++i) {
      // Two algorithms on the same doubles: a few dozen ulps of the torque's scale (|g| sum m l,
      // tens of N m), 1e-12 N m.
      EXPECT_NEAR(value(i), rnea(i), 1e-12) << "joint " << i;
      EXPECT_GE(spread(i), 0.0);
    }
    for (int s = 0; s < 200; ++s) {
      Vector q(n);
      for (int j = 0; j < n; ++j) {
        // Half the samples at corners: where a first-order enclosure is most used.
        const double x = s % 2 == 0 ? (unit(rng) < 0 ? -1.0 : 1.0) : unit(rng);
        q(j) = c(j) + x * r(j);
      }
      const Vector f = m.potential_gradient(q);
      for (int i = 0; i < n; ++i) {
        const double d = std::abs(f(i) - value(i));
        // The enclosure is a proof, with its own 1e-12 relative round-off allowance: no slack
        // is added here.
        EXPECT_LE(d, spread(i)) << "joint " << i << " box " << b << " width " << width;
        if (spread(i) > 0.0) used = std::max(used, d / spread(i));
      }
    }
  }
  return used;
}

TEST(PotentialGradientEnclosure, HoldsEveryPointOfTheBoxOnChainsOfEveryFrameKind) {
  std::mt19937 rng(20261222);
  const RigidChainModel six = testing::six_dof_chain();
  const std::shared_ptr<const RigidChainModel> chain7 = load("tests/data/urdf/chain7.urdf");
  const std::shared_ptr<const RigidChainModel> pera = load("assets/pera/pera.urdf");
  const std::shared_ptr<const RigidChainModel> lumped = load("tests/data/urdf/lumped.urdf");
  for (const RigidChainModel* m : {&six, chain7.get(), pera.get(), lumped.get()}) {
    for (const double width : {1e-4, 1e-2, 0.3, 1.5, 4.0}) {
      const double used = check_boxes(*m, width, 40, rng);
      // Not only sound but useful: the samples reach a good part of the spread (a spread a
      // thousand times too wide would pass the check above and prune nothing).
      EXPECT_GT(used, 0.2) << m->name() << " width " << width;
    }
  }
}

TEST(PotentialGradientEnclosure, AVerticalBaseAxisHasNoSpread) {
  // chain7's first joint turns about the vertical: gravity never has a moment about it, for
  // any box. The enclosure knows it exactly (the global Taylor bounds do not: they bound it by
  // tens of N m).
  const std::shared_ptr<const RigidChainModel> chain7 = load("tests/data/urdf/chain7.urdf");
  const int n = chain7->dof();
  Vector value, spread;
  ASSERT_TRUE(chain7->potential_gradient_enclosure(Vector::Constant(n, 0.4),
                                                   Vector::Constant(n, 3.0), value, spread));
  EXPECT_NEAR(value(0), 0.0, 1e-12);
  EXPECT_LT(spread(0), 1e-9);  // the round-off allowance alone
}

TEST(PotentialGradientEnclosure, IsRefusedForWrongSizes) {
  const RigidChainModel six = testing::six_dof_chain();
  Vector value, spread;
  EXPECT_FALSE(six.potential_gradient_enclosure(Vector::Zero(5), Vector::Zero(5), value, spread));
}

}  // namespace
}  // namespace pera::model
