// The Bullet plant against an independent reference: the ModelPlant integrating the URDF-derived
// rigid-body model (model::EquationsOfMotion) with RK4 at a 10x finer step. Same start, same
// torques; Bullet's own link velocities for its energy. The free swing of this arm is chaotic
// after a few seconds (errors grow ~e-fold per ~0.3 s), so open-loop comparisons use 1 s
// windows; the PD-tracked run is closed loop and is compared over 5 s.
#include "pera/plant/bullet_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "pera/model/equations_of_motion.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::plant {

using namespace pera::model;  // the robot models and their dynamics
using urdf::RobotDescription;
namespace {

const RobotDescription& pera() {
  static const RobotDescription d =
      RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf");
  return d;
}

std::shared_ptr<const model::RigidChainModel> urdf_model() {
  return urdf::make_urdf_robot_model(pera());
}

ModelPlant reference_plant() {
  // 1e-4 s RK4: its own error after 1 s is ~1e-13 rad, far below the bounds here.
  return ModelPlant(std::make_shared<model::EquationsOfMotion>(urdf_model()), 1e-4);
}

// The free dynamics of the chain: the 5 s free swing, the sine run and the yaw spin pass
// joint limits, which the reference model plant does not have. The stops are tested in
// joint_stops_test.cpp.
BulletPlantOptions without_limits() {
  BulletPlantOptions o;
  o.joint_limits = false;
  return o;
}

Vector v3(double a, double b, double c) { return (Vector(3) << a, b, c).finished(); }
const Vector kSwingStart = v3(0.3, 0.2, 1.0);

using TorqueLaw = std::function<Vector(double t, const Vector& q, const Vector& v)>;

// Runs both plants with the 1 kHz zero-order-hold torque law for `duration` and returns the
// largest joint deviation seen at the ticks.
double max_deviation(Plant& a, Plant& b, const TorqueLaw& law, double duration,
                     double period = 1e-3) {
  a.reset(kSwingStart, Vector::Zero(3));
  b.reset(kSwingStart, Vector::Zero(3));
  double worst = 0.0;
  const long ticks = std::lround(duration / period);
  for (long k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * period;
    a.step(law(t, a.positions(), a.velocities()), period);
    b.step(law(t, b.positions(), b.velocities()), period);
    worst = std::max(worst, (a.positions() - b.positions()).cwiseAbs().maxCoeff());
  }
  return worst;
}

const TorqueLaw kFree = [](double, const Vector&, const Vector&) {
  return Vector(Vector::Zero(3));
};
const TorqueLaw kSine = [](double t, const Vector&, const Vector&) {
  return v3(2.0 * std::sin(3.0 * t), 0.5 * std::sin(5.0 * t + 1.0), 1.5 * std::cos(4.0 * t));
};
// PD with gravity compensation (the URDF model's) onto a moving target.
TorqueLaw pd_law() {
  auto model = urdf_model();
  return [model](double t, const Vector& q, const Vector& v) {
    const Vector target =
        v3(0.3 * std::cos(t), 0.2 + 0.3 * std::sin(2.0 * t), 1.0 + 0.4 * std::sin(t));
    const Vector kp = v3(60.0, 10.0, 30.0), kd = v3(4.0, 0.5, 2.0);
    return Vector(model->potential_gradient(q) + kp.cwiseProduct(target - q) - kd.cwiseProduct(v));
  };
}

// Bullet RK4 at 1e-3 s against the 1e-4 s model reference, largest joint deviation measured:
// free swing 8.85e-11 rad (1 s), sine torques 1.04e-9 rad (1 s), PD tracking 7.47e-13 rad (5 s).
// Bounds 2.5e-10, 3e-9, 2e-12 rad: 2.8x, 2.9x, 2.7x; all are RK4's truncation error (h^4), far
// above round-off, so they do not move with compiler flags. An independent reference measured
// 1.5e-9 rad after 1 s for Bullet RK4 (docs/bullet.md); Euler is off by 5.3e-3 rad here.
TEST(BulletPlant, Rk4MatchesTheRigidBodyModel) {
  BulletPlant bullet(pera(), without_limits());
  ModelPlant model = reference_plant();
  const double free_swing = max_deviation(bullet, model, kFree, 1.0);
  const double sine = max_deviation(bullet, model, kSine, 1.0);
  const double pd = max_deviation(bullet, model, pd_law(), 5.0);
  EXPECT_LE(free_swing, 2.5e-10);
  EXPECT_LE(sine, 3e-9);
  EXPECT_LE(pd, 2e-12);
  RecordProperty("free_swing_deviation_rad", std::to_string(free_swing));
  RecordProperty("sine_deviation_rad", std::to_string(sine));
  RecordProperty("pd_deviation_rad", std::to_string(pd));
  std::printf("Bullet RK4 vs model, max deviation: free %.3g, sine %.3g, PD %.3g rad\n", free_swing,
              sine, pd);
  // It did move: a deviation bound on a resting arm would prove nothing.
  EXPECT_GT((bullet.positions() - kSwingStart).norm(), 0.1);
}

// Energy from Bullet's own link velocities and COM heights: it must equal the model's at the
// same state (both describe the same chain; measured 8.9e-16 J apart, a few ulp of the ~1 J in
// play; bound 1e-14 J for other summation orders) and be conserved by the free swing. RK4 at
// 1e-3 s measured a largest drift of 1.55e-9 J in 5 s (an independent reference: ~1e-9 J,
// docs/bullet.md); bound 4e-9 J (2.6x), 7 orders below Euler's 3e-2 J and the 0.04 link
// damping's 0.62 J (next test).
TEST(BulletPlant, FreeSwingConservesEnergy) {
  BulletPlant bullet(pera(), without_limits());
  bullet.reset(kSwingStart, v3(0.5, -1.0, 2.0));
  const model::EquationsOfMotion dynamics(urdf_model());
  EXPECT_NEAR(bullet.energy(), dynamics.energy(bullet.positions(), bullet.velocities()), 1e-14);
  bullet.reset(kSwingStart, Vector::Zero(3));
  const double e0 = bullet.energy();
  double drift = 0.0;
  for (int k = 0; k < 5000; ++k) {
    bullet.step(Vector::Zero(3), 1e-3);
    drift = std::max(drift, std::abs(bullet.energy() - e0));
  }
  std::printf("Bullet RK4 free swing energy drift over 5 s: %.3g J\n", drift);
  EXPECT_LE(drift, 4e-9);
}

// Semi-implicit Euler is first order: a 10x smaller step gives a ~10x smaller error. Measured
// 5.29e-3 rad (1e-3 s) and 5.35e-4 rad (1e-4 s) after 1 s, ratio 9.88; 7..13 allows for the
// second-order terms at these steps, a second-order method would give ~100. The coarse error
// itself is bounded at 1.3e-2 rad (2.5x).
TEST(BulletPlant, EulerIsFirstOrder) {
  auto deviation = [](double h) {
    BulletPlantOptions o;
    o.integrator = BulletIntegrator::kSemiImplicitEuler;
    o.physics_step = h;
    BulletPlant bullet(pera(), o);
    ModelPlant model = reference_plant();
    return max_deviation(bullet, model, kFree, 1.0);
  };
  const double coarse = deviation(1e-3), fine = deviation(1e-4);
  std::printf(
      "Bullet Euler deviation after 1 s: %.3g rad (1e-3 s), %.3g rad (1e-4 s), ratio %.2f\n",
      coarse, fine, coarse / fine);
  EXPECT_LE(coarse, 1.3e-2);
  EXPECT_GT(coarse / fine, 7.0);
  EXPECT_LT(coarse / fine, 13.0);
}

// Bullet's default link damping of 0.04 is not physics: with it the 5 s free swing loses 0.62 J
// (measured; asserted more than 0.2 J), against 8.2e-10 J without it (measured energy change at
// 5 s; bound 2.5e-9 J, 3x): this is what the conservation bound above would catch.
TEST(BulletPlant, LinkDampingIsOff) {
  auto energy_change = [](double damping) {
    BulletPlantOptions o = without_limits();
    o.non_physical.link_damping = damping;
    BulletPlant bullet(pera(), o);
    bullet.reset(kSwingStart, Vector::Zero(3));
    const double e0 = bullet.energy();
    for (int k = 0; k < 5000; ++k) bullet.step(Vector::Zero(3), 1e-3);
    return bullet.energy() - e0;
  };
  EXPECT_LE(std::abs(energy_change(0.0)), 2.5e-9);
  EXPECT_LT(energy_change(0.04), -0.2);
}

// Spinning the hanging arm about its vertical yaw axis at full torque (3.32 N m on
// M22 = izz of upper arm and forearm, 5.2e-3 kg m^2) passes 100 rad/s after ~0.16 s. The plant
// must follow the model there; Bullet's default clamp at 100 rad/s would not.
TEST(BulletPlant, NoVelocityClamp) {
  auto final_speed = [](double max_velocity) {
    BulletPlantOptions o = without_limits();
    o.non_physical.max_coordinate_velocity = max_velocity;
    BulletPlant bullet(pera(), o);
    bullet.reset(Vector::Zero(3), Vector::Zero(3));
    for (int k = 0; k < 250; ++k) bullet.step(v3(0.0, 3.32, 0.0), 1e-3);
    return bullet.velocities()(1);
  };
  ModelPlant model = reference_plant();
  model.reset(Vector::Zero(3), Vector::Zero(3));
  for (int k = 0; k < 250; ++k) model.step(v3(0.0, 3.32, 0.0), 1e-3);
  const double expected = model.velocities()(1);
  ASSERT_GT(expected, 150.0);  // measured 159.43 rad/s
  // A constant torque about a fixed vertical axis: both integrators are exact up to round-off
  // (measured 7e-15 relative after 250 steps; 250 steps of ~1 ulp each are 6e-14). Bound
  // 1e-12 relative: any physical effect (a clamp, a lost torque step) is percent-level.
  EXPECT_NEAR(final_speed(1e9), expected, 1e-12 * expected);
  EXPECT_NEAR(final_speed(100.0), 100.0, 1e-9);  // what the default would do
}

// With colliders, Bullet puts a multibody at rest to sleep after 2 s, and a sleeping body
// ignores joint torques. The plant's arm must always respond: rest 3 s, then push joint 1.
TEST(BulletPlant, ArmAtRestStillRespondsToTorque) {
  auto moved = [](bool can_sleep) {
    BulletPlantOptions o;
    o.collision_shapes = true;
    o.non_physical.can_sleep = can_sleep;
    BulletPlant bullet(pera(), o);
    bullet.reset(Vector::Zero(3), Vector::Zero(3));
    for (int k = 0; k < 3000; ++k) bullet.step(Vector::Zero(3), 1e-3);
    const double before = bullet.positions()(0);
    for (int k = 0; k < 100; ++k) bullet.step(v3(2.0, 0.0, 0.0), 1e-3);
    return std::abs(bullet.positions()(0) - before);
  };
  // 2 N m on joint 1 for 0.1 s: measured 0.0879 rad, as the model plant gives (0.0879 rad; the
  // free elbow swings back by 0.17 rad, so joint 1 sees less than M11 = 0.31 kg m^2). Asserted
  // above 0.04 rad: a sleeping or half-responding arm fails it.
  EXPECT_GT(moved(false), 0.04);
  EXPECT_LT(moved(true), 1e-9);  // the failure mode the defaults would cause
}

// tests/data/urdf/lumped.urdf has rotated joint frames, fixed links inside the chain and
// inertias that are not diagonal in the link axes, so the Bullet links sit on rotated principal
// frames: any error in those rotations or in the lumping shows up against the model (which
// uses the tensors as they are). Measured 1.47e-10 rad over 1 s (RK4 truncation, as for the
// PERA's free swing); bound 4e-10 rad (2.7x). Ignoring the products of inertia gives 1.7e-2.
TEST(BulletPlant, PrincipalFramesAndLumpedLinksMatchTheModel) {
  const RobotDescription d =
      RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/tests/data/urdf/lumped.urdf");
  // The eigenvector path is used, on a body that turns about two axes (body 0 turns about its
  // joint axis only, where products of inertia do not enter the dynamics).
  ASSERT_NE(d.chain_bodies()[1].inertial.inertia(0, 1), 0.0);
  BulletPlant bullet(d);
  ModelPlant model(std::make_shared<model::EquationsOfMotion>(urdf::make_urdf_robot_model(d)),
                   1e-4);
  const Vector start = (Vector(2) << 0.7, -0.4).finished();
  bullet.reset(start, Vector::Zero(2));
  model.reset(start, Vector::Zero(2));
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vector u = (Vector(2) << 0.3 * std::sin(2.0 * k * 1e-3), 0.1).finished();
    bullet.step(u, 1e-3);
    model.step(u, 1e-3);
    worst = std::max(worst, (bullet.positions() - model.positions()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 4e-10);
  EXPECT_GT((bullet.positions() - start).norm(), 0.1);  // measured 0.67 rad: it did move
  RecordProperty("deviation_rad", std::to_string(worst));
}

// Colliders change nothing while nothing touches: the links' own hulls do not collide (no
// self-collision), so the free swing is bit-for-bit the same with and without them.
TEST(BulletPlant, CollisionShapesLeaveTheFreeSwingUnchanged) {
  BulletPlantOptions with;
  with.collision_shapes = true;
  BulletPlant a(pera()), b(pera(), with);
  a.reset(kSwingStart, Vector::Zero(3));
  b.reset(kSwingStart, Vector::Zero(3));
  for (int k = 0; k < 2000; ++k) {
    a.step(kSine(k * 1e-3, a.positions(), a.velocities()), 1e-3);
    b.step(kSine(k * 1e-3, b.positions(), b.velocities()), 1e-3);
  }
  EXPECT_EQ(a.positions(), b.positions());
}

TEST(BulletPlant, StepsAWholeNumberOfPhysicsSteps) {
  BulletPlantOptions o;
  o.physics_step = 2.5e-4;
  BulletPlant bullet(pera(), o);
  EXPECT_EQ(bullet.substeps_for(1e-3), 4);
  EXPECT_EQ(bullet.substeps_for(2.5e-4), 1);
  EXPECT_THROW(bullet.substeps_for(1.1e-3), std::invalid_argument);
  EXPECT_THROW(bullet.substeps_for(1e-4), std::invalid_argument);
  for (int k = 0; k < 1000; ++k) bullet.step(Vector::Zero(3), 1e-3);
  EXPECT_EQ(bullet.time(), 1.0);  // 4000 * 2.5e-4 exactly: time counts steps, not sums
  // The same 1 s free swing at 1e-3 s physics steps differs by RK4's truncation at 1e-3 s
  // (the step is real, not ignored): measured 6.9e-11 rad (cf. 8.85e-11 rad against the 1e-4 s
  // model above); asserted within 2e-11..2e-10 (about 3x either way). One step alone differs by
  // 1e-16 only, which round-off could also explain.
  BulletPlant coarse(pera());
  bullet.reset(kSwingStart, Vector::Zero(3));
  coarse.reset(kSwingStart, Vector::Zero(3));
  for (int k = 0; k < 1000; ++k) {
    bullet.step(Vector::Zero(3), 1e-3);
    coarse.step(Vector::Zero(3), 1e-3);
  }
  const double difference = (bullet.positions() - coarse.positions()).cwiseAbs().maxCoeff();
  EXPECT_GT(difference, 2e-11);
  EXPECT_LT(difference, 2e-10);
}

TEST(BulletPlant, ActuatorsClampToTheEffortLimits) {
  BulletPlant bullet(pera());
  EXPECT_EQ(bullet.effort_limits(), v3(18.77, 3.32, 7.72));
  bullet.step(v3(100.0, -100.0, 1.0), 1e-3);
  EXPECT_EQ(bullet.applied_torque(), v3(18.77, -3.32, 1.0));
  EXPECT_EQ(bullet.clamped_steps(), 1);
  bullet.step(v3(1.0, 1.0, 1.0), 1e-3);
  EXPECT_EQ(bullet.clamped_steps(), 1);
  // The clamped command moves the arm exactly like the limit itself.
  BulletPlant at_limit(pera());
  at_limit.step(v3(18.77, -3.32, 1.0), 1e-3);
  bullet.reset(Vector::Zero(3), Vector::Zero(3));
  bullet.step(v3(100.0, -100.0, 1.0), 1e-3);
  EXPECT_EQ(bullet.positions(), at_limit.positions());

  BulletPlantOptions lower;
  lower.effort_limits = v3(10.0, 3.0, 7.0);
  EXPECT_EQ(BulletPlant(pera(), lower).effort_limits(), lower.effort_limits);
  BulletPlantOptions higher;
  higher.effort_limits = v3(10.0, 3.5, 7.0);
  EXPECT_THROW(BulletPlant(pera(), higher), std::invalid_argument);
}

TEST(JointFriction, OpposesTheVelocityWithTheConfiguredMagnitude) {
  JointFriction f;
  f.viscous = v3(0.1, 0.2, 0.0);
  f.coulomb = v3(0.5, 0.0, 0.3);
  f.coulomb_velocity = 0.01;
  const Vector v = v3(0.5, -2.0, -0.2);
  const Vector tau = f.torque(v);
  for (int i = 0; i < 3; ++i) EXPECT_LT(tau(i) * v(i), 0.0);
  // Far above v_s the Coulomb part is F_c to within 1 - tanh(20) = 8e-18.
  EXPECT_NEAR(tau(0), -(0.1 * 0.5 + 0.5), 1e-15);
  EXPECT_NEAR(tau(1), -(0.2 * -2.0), 1e-15);
  EXPECT_NEAR(tau(2), 0.3, 1e-15);
  EXPECT_EQ(f.torque(Vector::Zero(3)), Vector::Zero(3));  // smooth through zero: no chatter
  EXPECT_FALSE(JointFriction{}.active());
  JointFriction bad;
  bad.viscous = v3(0.1, -0.1, 0.0);
  EXPECT_THROW(bad.validate(3), std::invalid_argument);
}

// Through the plant: the hanging arm spinning about its vertical yaw axis feels no gravity, so
// Coulomb friction alone decelerates it at F_c / M22 (M22: the links' izz from the URDF).
TEST(BulletPlant, CoulombFrictionDeceleratesAtTheConfiguredRate) {
  BulletPlantOptions o;
  o.friction.coulomb = v3(0.0, 0.02, 0.0);
  BulletPlant bullet(pera(), o);
  bullet.reset(Vector::Zero(3), v3(0.0, 1.0, 0.0));
  for (int k = 0; k < 100; ++k) bullet.step(Vector::Zero(3), 1e-3);
  const double m22 = 0.0039766781310782515 + 0.0012293639174933656;
  // The torque is held over each 1 ms step from the step's initial velocity; v stays far above
  // v_s, so the rate is constant and the result exact up to round-off: measured 2.4e-15 rad/s
  // off after 100 steps. Bound 1e-13 (100 steps of ~1 ulp of the 0.6 rad/s); a wrong M22 or
  // a lost step is off by 1e-3 or more.
  EXPECT_NEAR(bullet.velocities()(1), 1.0 - 0.02 / m22 * 0.1, 1e-13);
}

// With friction on, the free swing can only lose energy. Friction is held over each physics
// step from the step's initial velocity, so within one step the power -tau_f v can change sign
// only where v crosses zero, where the torque is tiny; per step allow RK4's own error (the
// frictionless drift is 1.55e-9 J over 5000 steps, i.e. ~3e-13 J a step). Measured: it never
// rose (the largest step-to-step change is -1.8e-15 J); bound 1e-12 J. It lost 1.02 J over 5 s
// (asserted more than 0.4 J).
TEST(BulletPlant, FrictionNeverAddsEnergy) {
  BulletPlantOptions o;
  o.friction.viscous = v3(0.02, 0.01, 0.02);
  o.friction.coulomb = v3(0.05, 0.02, 0.05);
  BulletPlant bullet(pera(), o);
  bullet.reset(kSwingStart, Vector::Zero(3));
  double previous = bullet.energy();
  const double e0 = previous;
  double worst_rise = -1.0;
  for (int k = 0; k < 5000; ++k) {
    bullet.step(Vector::Zero(3), 1e-3);
    const double e = bullet.energy();
    worst_rise = std::max(worst_rise, e - previous);
    previous = e;
  }
  EXPECT_LE(worst_rise, 1e-12);
  EXPECT_LT(previous, e0 - 0.4);
}

}  // namespace
}  // namespace pera::plant
