// Mass changes of a URDF robot (payload, scaled bodies) against independent computations: the
// payload's contribution to M(q) is m J^T J with J the point's position Jacobian built from the
// description's link poses (not from the lumped bodies the model uses), its potential is
// m g z; scaling every body by s scales M and V by s; and the Bullet plant holds still under the
// gravity torque of the changed model, and not under the file's.
#include "pera/urdf/mass_changes.hpp"

#include <gtest/gtest.h>

#include "pera/plant/bullet_plant.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::urdf {
namespace {

const std::string kPera = std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf";

// World position of a point fixed in link l, and its Jacobian: column j is a_j x (p - o_j) for
// each moving joint between the root and l (a_j, o_j: the joint's world axis and origin).
struct PointJacobian {
  Eigen::Vector3d p;
  Eigen::Matrix<double, 3, Eigen::Dynamic> j;
};
PointJacobian point_jacobian(const RobotDescription& d, int l, const Eigen::Vector3d& in_link,
                             const Vector& q) {
  const auto poses = d.link_poses(q);
  PointJacobian r{poses[static_cast<std::size_t>(l)] * in_link, Eigen::MatrixXd::Zero(3, d.dof())};
  for (int j = d.links()[static_cast<std::size_t>(l)].parent_joint; j >= 0;) {
    const Joint& joint = d.joints()[static_cast<std::size_t>(j)];
    if (joint.dof_index >= 0) {
      const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(joint.child_link)];
      r.j.col(joint.dof_index) = (frame.linear() * joint.axis).cross(r.p - frame.translation());
    }
    j = d.links()[static_cast<std::size_t>(joint.parent_link)].parent_joint;
  }
  return r;
}

const Vector& poses_to_try() {
  static const Vector q = (Vector(3) << 0.3, -0.4, 0.9).finished();
  return q;
}

TEST(MassChanges, TipLinkIsTheToolFrame) {
  EXPECT_EQ(tip_link(RobotDescription::load(kPera)), "tool0");
}

// The model lumps the payload into the forearm body; the reference adds m J^T J from the point's
// own Jacobian. Both are sums of a few products of O(1) numbers: 1e-12 is rounding.
TEST(MassChanges, PayloadAddsItsPointMassToTheModel) {
  const RobotDescription d = RobotDescription::load(kPera);
  Payload p{0.7, "", Eigen::Vector3d(0.05, -0.02, 0.03)};
  MassChanges changes;
  changes.payload = p;
  const RobotDescription heavy = with_mass_changes(d, changes);
  const auto nominal = make_urdf_robot_model(d);
  const auto loaded = make_urdf_robot_model(heavy);
  for (const Vector& q : {Vector(Vector::Zero(3)), poses_to_try()}) {
    const PointJacobian pj = point_jacobian(d, d.link_index("tool0"), p.position, q);
    const Matrix expected = nominal->mass_matrix(q) + p.mass * pj.j.transpose() * pj.j;
    EXPECT_LT((loaded->mass_matrix(q) - expected).cwiseAbs().maxCoeff(), 1e-12) << q.transpose();
    const double dv = loaded->potential_energy(q) - nominal->potential_energy(q);
    EXPECT_NEAR(dv, p.mass * kStandardGravity * pj.p.z(), 1e-12);
  }
}

// The same world point held by the forearm (which has its own inertial: the two are combined
// about their common COM) or by tool0 (no inertial: a point inertial, lumped with the forearm
// by the chain's bodies) is the same robot.
TEST(MassChanges, PayloadOnALinkWithItsOwnInertialCombinesExactly) {
  const RobotDescription d = RobotDescription::load(kPera);
  const Eigen::Isometry3d tool_in_forearm =
      d.link_poses(Vector::Zero(3))[static_cast<std::size_t>(d.link_index("forearm"))].inverse() *
      d.link_poses(Vector::Zero(3))[static_cast<std::size_t>(d.link_index("tool0"))];
  const Eigen::Vector3d at_tool(0.01, 0.02, -0.03);
  MassChanges on_tool, on_forearm;
  on_tool.payload = Payload{0.4, "tool0", at_tool};
  on_forearm.payload = Payload{0.4, "forearm", tool_in_forearm * at_tool};
  const auto a = make_urdf_robot_model(with_mass_changes(d, on_tool));
  const auto b = make_urdf_robot_model(with_mass_changes(d, on_forearm));
  const Vector& q = poses_to_try();
  EXPECT_LT((a->mass_matrix(q) - b->mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a->potential_gradient(q) - b->potential_gradient(q)).cwiseAbs().maxCoeff(), 1e-12);
}

// M and V are linear in the masses and inertias: every body times s is M and V times s (the
// base, fixed, does not count in either).
TEST(MassChanges, UniformScaleScalesMassMatrixAndPotential) {
  const RobotDescription d = RobotDescription::load(kPera);
  MassChanges changes;
  changes.mass_scale = Vector::Constant(3, 1.3);
  const auto nominal = make_urdf_robot_model(d);
  const auto scaled = make_urdf_robot_model(with_mass_changes(d, changes));
  const Vector& q = poses_to_try();
  EXPECT_LT((scaled->mass_matrix(q) - 1.3 * nominal->mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(
      (scaled->potential_gradient(q) - 1.3 * nominal->potential_gradient(q)).cwiseAbs().maxCoeff(),
      1e-12);
}

// One body scaled: only that body's masses change (the forearm's 1.0 kg becomes 2.0, the
// payload added after is not scaled).
TEST(MassChanges, ScaleAppliesPerBodyAndNotToThePayload) {
  const RobotDescription d = RobotDescription::load(kPera);
  MassChanges changes;
  changes.mass_scale = (Vector(3) << 1.0, 1.0, 2.0).finished();
  changes.payload = Payload{0.5, "", Eigen::Vector3d::Zero()};
  const std::vector<ChainBody> nominal = d.chain_bodies();
  const std::vector<ChainBody> changed = with_mass_changes(d, changes).chain_bodies();
  EXPECT_DOUBLE_EQ(changed[0].inertial.mass, nominal[0].inertial.mass);
  EXPECT_DOUBLE_EQ(changed[1].inertial.mass, nominal[1].inertial.mass);
  EXPECT_DOUBLE_EQ(changed[2].inertial.mass, 2.0 * nominal[2].inertial.mass + 0.5);
}

TEST(MassChanges, BadChangesAreRefused) {
  const RobotDescription d = RobotDescription::load(kPera);
  auto message = [&](const MassChanges& c) {
    try {
      (void)with_mass_changes(d, c);
    } catch (const DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  MassChanges c;
  c.mass_scale = Vector::Ones(2);
  EXPECT_NE(message(c).find("mass_scale has 2 entries, the robot 3 moving joints"),
            std::string::npos);
  c.mass_scale = (Vector(3) << 1.0, 0.0, 1.0).finished();
  EXPECT_NE(message(c).find("must be positive"), std::string::npos);
  c = {};
  c.payload = Payload{1.0, "gripper", Eigen::Vector3d::Zero()};
  EXPECT_NE(message(c).find("'gripper' is not in the robot"), std::string::npos);
  c.payload = Payload{1.0, "base_link", Eigen::Vector3d::Zero()};
  EXPECT_NE(message(c).find("fixed to the base"), std::string::npos);
  c.payload = Payload{-1.0, "", Eigen::Vector3d::Zero()};
  EXPECT_NE(message(c).find("mass must be positive"), std::string::npos);
}

// Bullet gets the payload too: under the changed model's gravity torque the arm stays where it
// is (measured: it does not move at all in 0.2 s; 1e-6 rad leaves room for Bullet's rounding on
// another machine); under the file's it sags by about (1/2) M^-1 (m g r) t^2 (measured 0.27 rad:
// the missing 1.4 N m on the elbow), so the check can fail.
TEST(MassChanges, BulletPlantHoldsUnderTheChangedGravityTorque) {
  const RobotDescription d = RobotDescription::load(kPera);
  MassChanges changes;
  changes.payload = Payload{0.3, "", Eigen::Vector3d::Zero()};
  const RobotDescription heavy = with_mass_changes(d, changes);
  const Vector& q = poses_to_try();
  plant::BulletPlantOptions o;
  o.joint_limits = false;
  auto drift = [&](const Vector& u) {
    plant::BulletPlant p(heavy, o);
    p.reset(q, Vector::Zero(3));
    for (int k = 0; k < 200; ++k) p.step(u, 1e-3);
    return (p.positions() - q).cwiseAbs().maxCoeff();
  };
  EXPECT_LT(drift(make_urdf_robot_model(heavy)->potential_gradient(q)), 1e-6);
  EXPECT_GT(drift(make_urdf_robot_model(d)->potential_gradient(q)), 1e-2);
}

}  // namespace
}  // namespace pera::urdf
