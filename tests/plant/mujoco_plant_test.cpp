// The MuJoCo plant against two independent computations: the project's rigid-body model
// integrated by the ModelPlant at a 10x finer RK4 step (a third implementation of the same
// physics), and the Bullet plant given the same torques (open loop: the same torque sequence
// replayed on both). The closed-loop agreement through the scenarios is
// tests/scenario/engine_agreement_test.cpp.
//
// Why open-loop windows are 1 s: the arms' free motion is chaotic, so a difference of one
// rounding (1e-16 rad) grows by orders of magnitude a second. Measured here with the sine
// torques below: on the PERA 1.6e-14 rad up to 1 s and 2.0e-12 up to 2 s; on the 6-joint arm
// replaying a closed loop's torques (tests/scenario/engine_agreement_test.cpp) faster still.
// No tolerance holds that over long times; a closed loop with stable gains damps it instead,
// which is what the scenario test relies on.
#include "pera/plant/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "pera/model/equations_of_motion.hpp"
#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/urdf/mass_changes.hpp"
#include "pera/urdf/robot_meshes.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::plant {
namespace {

using urdf::RobotDescription;

const std::string kSource = PERA_SOURCE_DIR;

const RobotDescription& robot(const std::string& path) {
  static std::map<std::string, RobotDescription> cache;
  auto it = cache.find(path);
  if (it == cache.end()) it = cache.emplace(path, RobotDescription::load(kSource + path)).first;
  return it->second;
}
const RobotDescription& pera() { return robot("/assets/pera/pera.urdf"); }

using TorqueLaw = std::function<Vector(double t, int n)>;

// Sine torques, a different frequency and phase per joint, within every joint's effort limit
// (the PERA's smallest is 3.32 N m).
Vector sine_torques(double t, int n) {
  Vector u(n);
  for (int i = 0; i < n; ++i) u(i) = 1.5 * std::sin((2.0 + 0.7 * i) * t + 0.4 * i);
  return u;
}

// A start away from the chain's symmetries: q_i = 0.3, 0.2, 1.0, then 0.3 on.
Vector swing_start(int n) {
  Vector q = Vector::Constant(n, 0.3);
  if (n > 1) q(1) = 0.2;
  if (n > 2) q(2) = 1.0;
  return q;
}

// Both plants from the same start under the same 1 kHz torque sequence for `duration`; the
// largest joint difference at the ticks, and in `swing` the largest |q - q0| (which says the
// comparison is not of two arms at rest).
double max_difference(Plant& a, Plant& b, const TorqueLaw& law, double duration,
                      double* swing = nullptr) {
  const int n = a.dof();
  const Vector q0 = swing_start(n);
  a.reset(q0, Vector::Zero(n));
  b.reset(q0, Vector::Zero(n));
  double worst = 0.0;
  double moved = 0.0;
  const long ticks = std::lround(duration / 1e-3);
  for (long k = 0; k < ticks; ++k) {
    const Vector u = law(static_cast<double>(k) * 1e-3, n);
    a.step(u, 1e-3);
    b.step(u, 1e-3);
    worst = std::max(worst, (a.positions() - b.positions()).cwiseAbs().maxCoeff());
    moved = std::max(moved, (a.positions() - q0).cwiseAbs().maxCoeff());
  }
  if (swing != nullptr) *swing = moved;
  return worst;
}

MuJoCoPlantOptions mujoco_without_limits() {
  MuJoCoPlantOptions o;
  o.joint_limits = false;
  return o;
}
BulletPlantOptions bullet_without_limits() {
  BulletPlantOptions o;
  o.joint_limits = false;
  return o;
}

TEST(MuJoCoPlant, CompilesTheUrdfChainItsDescriptionHas) {
  MuJoCoPlant plant(pera());
  EXPECT_EQ(plant.dof(), 3);
  EXPECT_EQ(plant.geom_count(), 0);  // collisions dropped, visuals discarded
  const Vector q0 = swing_start(3);
  plant.reset(q0, Vector::Constant(3, 0.1));
  EXPECT_EQ(plant.positions(), q0);
  EXPECT_EQ(plant.velocities(), Vector::Constant(3, 0.1));
  EXPECT_EQ(plant.time(), 0.0);
  plant.step(Vector::Zero(3), 5e-3);
  EXPECT_DOUBLE_EQ(plant.time(), 5e-3);
  EXPECT_THROW(plant.step(Vector::Zero(3), 1.5e-3), std::invalid_argument);
  EXPECT_THROW(plant.step(Vector::Zero(2), 1e-3), std::invalid_argument);
}

// The free swing (no limits, no torque) against the ModelPlant integrating the project's own
// rigid-chain model with RK4 at 1e-4 s (its own error after 1 s is ~1e-13 rad). Measured
// 8.9e-11 rad: the MuJoCo plant's RK4 truncation at 1e-3 s, the same as the Bullet plant's
// (8.9e-11, docs/bullet.md). The bound is 10x that; a wrong inertial, axis or gravity is
// off by 1e-3 rad or more within the second.
TEST(MuJoCoPlant, FreeSwingMatchesTheRigidChainModel) {
  MuJoCoPlant mujoco(pera(), mujoco_without_limits());
  ModelPlant reference(
      std::make_shared<model::EquationsOfMotion>(urdf::make_urdf_robot_model(pera())), 1e-4);
  double swing = 0.0;
  const double d = max_difference(
      mujoco, reference, [](double, int n) { return Vector(Vector::Zero(n)); }, 1.0, &swing);
  std::printf("free swing 1 s: max |q_mujoco - q_model| = %.3g rad (swing %.3g rad)\n", d, swing);
  EXPECT_LT(d, 1e-9);
  EXPECT_GT(swing, 0.5);
}

// The same sine torques on both engines, 1 s, on the PERA and on the bench's 2-joint arm:
// 1e-10 rad. Measured (see the header): round-off only, so both engines integrate the same
// equations with the same RK4 and the same torques. (The 6-joint arm's light wrist spins up
// under these torques; its open loop replays a closed loop's torques in
// tests/scenario/engine_agreement_test.cpp.)
TEST(MuJoCoPlant, OpenLoopAgreesWithBulletForOneSecond) {
  for (const char* path : {"/assets/pera/pera.urdf", "/assets/arms/planar2.urdf"}) {
    const RobotDescription& d = robot(path);
    MuJoCoPlant mujoco(d, mujoco_without_limits());
    BulletPlant bullet(d, bullet_without_limits());
    double swing = 0.0;
    const double one = max_difference(mujoco, bullet, sine_torques, 1.0, &swing);
    const double two = max_difference(mujoco, bullet, sine_torques, 2.0);
    std::printf("%s: max |q_mujoco - q_bullet| %.3g rad up to 1 s, %.3g up to 2 s (swing %.3g)\n",
                path, one, two, swing);
    EXPECT_LT(one, 1e-10) << path;
    EXPECT_GT(swing, 0.1) << path;
  }
}

// The project's friction and stops are torques added before every physics step in both
// plants: with them (the yaw joint driven into its stop), the engines still agree to
// round-off over 1 s (measured 4.4e-16 rad).
TEST(MuJoCoPlant, FrictionAndStopsAreTheSameTorquesAsBullets) {
  JointFriction friction;
  friction.viscous = Vector::Constant(3, 0.1);
  friction.coulomb = Vector::Constant(3, 0.05);
  MuJoCoPlantOptions mo;
  mo.friction = friction;
  BulletPlantOptions bo;
  bo.friction = friction;
  MuJoCoPlant mujoco(pera(), mo);
  BulletPlant bullet(pera(), bo);
  // 3 N m on the yaw joint drives it from 0.2 rad into its stop at pi within the second
  // (measured: beyond it for 334 of the 1000 ticks, 0.067 rad deep); the others take the sines.
  const auto push = [](double t, int n) {
    Vector u = sine_torques(t, n);
    u(1) = 3.0;
    return u;
  };
  const double d = max_difference(mujoco, bullet, push, 1.0);
  ASSERT_TRUE(mujoco.joint_stops().has_value());
  const LimitContacts contacts = mujoco.limit_contacts();
  std::printf(
      "friction and stops 1 s: max |q_mujoco - q_bullet| = %.3g rad, joint 2 beyond its "
      "limit for %ld ticks (%.3g rad deep)\n",
      d, contacts.steps[1], contacts.max_penetration(1));
  EXPECT_GT(contacts.steps[1], 0);  // the stop did push
  EXPECT_EQ(contacts.steps, bullet.limit_contacts().steps);
  EXPECT_LT(d, 1e-10);
}

// mass_scale and the payload change the description; both engines read the changed
// inertials (MuJoCo's through body_mass, body_ipos, body_inertia and mj_setConst). Measured:
// 6.2e-15 rad between the engines, 6.3 rad from the unchanged arm within the second.
TEST(MuJoCoPlant, MassChangesReachMuJoCoAsTheyReachBullet) {
  urdf::MassChanges changes;
  changes.mass_scale = (Vector(3) << 1.2, 0.9, 1.1).finished();
  changes.payload = urdf::Payload{0.5, "", Eigen::Vector3d(0.02, 0.01, 0.03)};
  const RobotDescription heavier = urdf::with_mass_changes(pera(), changes);
  MuJoCoPlant mujoco(heavier, mujoco_without_limits());
  BulletPlant bullet(heavier, bullet_without_limits());
  MuJoCoPlant unchanged(pera(), mujoco_without_limits());
  const double same = max_difference(mujoco, bullet, sine_torques, 1.0);
  const double changed = max_difference(mujoco, unchanged, sine_torques, 1.0);
  std::printf(
      "mass changes 1 s: max |q_mujoco - q_bullet| = %.3g rad; against the unchanged "
      "arm %.3g rad\n",
      same, changed);
  EXPECT_LT(same, 1e-10);
  EXPECT_GT(changed, 1e-2);  // the change is felt, so the agreement above is not trivial
}

// MuJoCo's semi-implicit Euler is Bullet's (velocity first, then position with the new
// velocity): the two first-order plants agree to round-off as well (measured 5.3e-15 rad),
// while each is 0.11 rad from RK4 within the second under these torques.
TEST(MuJoCoPlant, EulerIsBulletsSemiImplicitEuler) {
  MuJoCoPlantOptions mo = mujoco_without_limits();
  mo.integrator = MuJoCoIntegrator::kSemiImplicitEuler;
  BulletPlantOptions bo = bullet_without_limits();
  bo.integrator = BulletIntegrator::kSemiImplicitEuler;
  MuJoCoPlant mujoco(pera(), mo);
  BulletPlant bullet(pera(), bo);
  MuJoCoPlant rk4(pera(), mujoco_without_limits());
  const double d = max_difference(mujoco, bullet, sine_torques, 1.0);
  const double order = max_difference(mujoco, rk4, sine_torques, 1.0);
  std::printf("euler 1 s: max |q_mujoco - q_bullet| = %.3g rad; against RK4 %.3g rad\n", d, order);
  EXPECT_LT(d, 1e-10);
  EXPECT_GT(order, 1e-4);
}

TEST(MuJoCoPlant, AUrdfMuJoCoRefusesIsOneLineWithTheFileAndMuJoCosMessage) {
  const std::string path = kSource + "/tests/data/urdf/tiny_mass.urdf";
  const RobotDescription d = RobotDescription::load(path);  // a valid description
  BulletPlant bullet(d);                                    // which Bullet takes
  try {
    MuJoCoPlant plant(d);
    FAIL() << "MuJoCo compiled a moving body of 1e-20 kg";
  } catch (const urdf::DescriptionError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find(path + ": MuJoCo: "), 0u) << what;
    EXPECT_NE(what.find("mass and inertia of moving bodies must be larger than mjMINVAL"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(MuJoCoPlant, RejectsWhatTheBulletPlantRejects) {
  MuJoCoPlantOptions o;
  o.physics_step = 0.0;
  EXPECT_THROW(MuJoCoPlant(pera(), o), std::invalid_argument);
  o = {};
  o.effort_limits = (Vector(3) << 18.77, 3.4, 7.72).finished();  // above the URDF's 3.32
  EXPECT_THROW(MuJoCoPlant(pera(), o), std::invalid_argument);
  o = {};
  o.gravity = Eigen::Vector3d(0.0, 0.0, std::nan(""));
  EXPECT_THROW(MuJoCoPlant(pera(), o), std::invalid_argument);
  MuJoCoPlant plant(pera());
  EXPECT_THROW(plant.reset(Vector::Constant(3, std::nan("")), Vector::Zero(3)),
               std::invalid_argument);
}

// A state MuJoCo finds bad (it checks qpos, qvel and qacc for NaN and |x| > 1e10) it resets to
// the model's reference and only counts a warning: the plant reports it as NaN instead, so that
// the runner sees a divergence and a rerun from the reference is never mistaken for motion.
// A joint speed of 2e10 rad/s (finite, so reset() takes it) trips MuJoCo's check at once.
TEST(MuJoCoPlant, AStateMuJoCoFindsBadIsReportedAsNaN) {
  MuJoCoPlant plant(pera(), mujoco_without_limits());
  plant.reset(swing_start(3), Vector::Constant(3, 2e10));
  plant.step(Vector::Zero(3), 1e-3);
  EXPECT_FALSE(plant.positions().allFinite());
  EXPECT_FALSE(plant.velocities().allFinite());
  // A fresh start is a fresh start: the plant steps normally again.
  plant.reset(swing_start(3), Vector::Zero(3));
  plant.step(Vector::Zero(3), 1e-3);
  EXPECT_TRUE(plant.positions().allFinite());
}

// The torque clamp: a command beyond the effort limits is applied at the limit, and counted.
TEST(MuJoCoPlant, ClampsToTheEffortLimits) {
  MuJoCoPlant plant(pera());
  plant.step((Vector(3) << 100.0, -100.0, 1.0).finished(), 1e-3);
  EXPECT_EQ(plant.applied_torque(), (Vector(3) << 18.77, -3.32, 1.0).finished());
  EXPECT_EQ(plant.clamped_steps(), 1);
}

// With collision_shapes the PERA's STL collision meshes become MuJoCo geoms (read into the
// virtual file system); contacts stay off as in the Bullet plant (no self-collision, nothing
// else in the world), and the inertials are the URDF's, not the geometry's: the motion is
// bit for bit the same.
TEST(MuJoCoPlant, CollisionShapesAreCompiledAndChangeNoMotion) {
  MuJoCoPlantOptions o = mujoco_without_limits();
  o.collision_shapes = true;
  MuJoCoPlant with(pera(), o);
  MuJoCoPlant without(pera(), mujoco_without_limits());
  EXPECT_EQ(with.geom_count(), 4);  // base_link, shoulder_housing, upper_arm, forearm
  EXPECT_EQ(max_difference(with, without, sine_torques, 0.5), 0.0);
}

// Where MuJoCo cannot: a collision mesh in a format MuJoCo 2.2.2 does not read (PLY, which
// assimp and so the Bullet plant read) is MuJoCo's one-line error naming the URDF; without
// collision shapes the same robot compiles.
TEST(MuJoCoPlant, ACollisionMeshMuJoCoCannotReadIsItsOneLineError) {
  const std::string path = kSource + "/tests/data/urdf/ply_collision.urdf";
  const RobotDescription d = urdf::load_meshes(RobotDescription::load(path));
  BulletPlantOptions bo;
  bo.collision_shapes = true;
  BulletPlant bullet(d, bo);
  MuJoCoPlantOptions mo;
  mo.collision_shapes = true;
  try {
    MuJoCoPlant plant(d, mo);
    FAIL() << "MuJoCo read a PLY mesh";
  } catch (const urdf::DescriptionError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_EQ(what.find(path + ": MuJoCo: "), 0u) << what;
    EXPECT_NE(what.find("tetra.ply"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_EQ(MuJoCoPlant(d).geom_count(), 0);
}

}  // namespace
}  // namespace pera::plant
