// Tool-frame kinematics: positions against the URDF's own link poses (an independent
// computation: RobotDescription::link_poses composes Eigen isometries), the paper's tip against
// the PERA's URDF (same kinematics, docs/pera_models.md), Jacobians against central
// differences.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "pera/model/tool_kinematics.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_tool_kinematics.hpp"

namespace pera {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;

Vector random_q(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  Vector q(n);
  for (int i = 0; i < n; ++i) q(i) = u(rng);
  return q;
}

// Central differences, h = 1e-6 rad: truncation h^2 |p'''| / 6 < 1e-12 m for links < 1 m,
// round-off 1e-16 / h = 1e-10 m/rad.
void expect_jacobian_matches_differences(const model::ToolKinematics& k, const Vector& q) {
  const model::PositionJacobian j = k.jacobian(q);
  const double h = 1e-6;
  for (int c = 0; c < k.dof(); ++c) {
    Vector a = q, b = q;
    a(c) -= h;
    b(c) += h;
    const Eigen::Vector3d d = (k.position(b) - k.position(a)) / (2 * h);
    EXPECT_LE((d - j.col(c)).cwiseAbs().maxCoeff(), 1e-9) << "column " << c;
  }
}

TEST(ToolKinematics, UrdfToolFollowsTheLinkPoses) {
  for (const char* file : {"/assets/pera/pera.urdf", "/tests/data/urdf/four_joint_arm.urdf",
                           "/tests/data/urdf/lumped.urdf"}) {
    const urdf::RobotDescription d = urdf::RobotDescription::load(kRepo + file);
    std::mt19937 rng(3);
    for (int link = 0; link < static_cast<int>(d.links().size()); ++link) {
      if (d.links()[static_cast<std::size_t>(link)].parent_joint < 0) continue;  // the base
      const auto kin =
          urdf::make_urdf_tool_kinematics(d, d.links()[static_cast<std::size_t>(link)].name);
      for (int trial = 0; trial < 10; ++trial) {
        const Vector q = random_q(rng, d.dof());
        const Eigen::Vector3d expected =
            d.link_poses(q)[static_cast<std::size_t>(link)].translation();
        // Two compositions of the same rotations: round-off of ~10 products, 1e-15 m.
        EXPECT_LE((kin->position(q) - expected).norm(), 1e-14) << file << " link " << link;
        expect_jacobian_matches_differences(*kin, q);
      }
    }
  }
}

TEST(ToolKinematics, DefaultToolIsTheDeepestLinkOnTheLastBody) {
  const urdf::RobotDescription pera =
      urdf::RobotDescription::load(kRepo + "/assets/pera/pera.urdf");
  EXPECT_EQ(urdf::default_tool_link(pera), pera.link_index("tool0"));
  const urdf::RobotDescription arm =
      urdf::RobotDescription::load(kRepo + "/tests/data/urdf/four_joint_arm.urdf");
  EXPECT_EQ(urdf::default_tool_link(arm), arm.link_index("flange"));
  EXPECT_THROW(urdf::make_urdf_tool_kinematics(arm, "no_such_link"), urdf::DescriptionError);
  EXPECT_THROW(urdf::make_urdf_tool_kinematics(arm, "base"), urdf::DescriptionError);
}

TEST(ToolKinematics, PaperTipIsThePerasTool0) {
  // pera.urdf has the paper's kinematics and lengths (L1 = 0.32, L2 = 0.48 m): its tool0 is the
  // paper's tip, at every configuration.
  const urdf::RobotDescription d = urdf::RobotDescription::load(kRepo + "/assets/pera/pera.urdf");
  const model::PaperToolKinematics paper(0.32, 0.48);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector q = random_q(rng, 3);
    const Eigen::Vector3d urdf_tip =
        d.link_poses(q)[static_cast<std::size_t>(d.link_index("tool0"))].translation();
    // The URDF's origins are written with 6+ digits: 1e-9 m is far below any of them.
    EXPECT_LE((paper.position(q) - urdf_tip).norm(), 1e-9) << q.transpose();
    expect_jacobian_matches_differences(paper, q);
  }
}

}  // namespace
}  // namespace pera
