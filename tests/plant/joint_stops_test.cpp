// The joint stops (URDF position limits as stiff, damped end-stop torques) on both plants: the
// elbow driven into its 2.8 rad stop at full effort, the same with the limits off, a motion
// that never reaches a limit (untouched to the bit), and free falls into the stops (no energy
// created). The reference inertia and the stability argument are checked against the URDF's
// rigid-body model. Physics step 1 ms, Bullet with RK4, as the Bullet scenarios run.
#include "pera/plant/joint_stops.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <memory>

#include "pera/model/equations_of_motion.hpp"
#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/plant/sensed_plant.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::plant {
namespace {

using namespace pera::model;  // the robot models and their dynamics
using urdf::RobotDescription;

constexpr double kStep = 1e-3;
constexpr double kPi = 3.141592653589793;
constexpr int kElbow = 2;

const RobotDescription& pera() {
  static const RobotDescription d =
      RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf");
  return d;
}

std::shared_ptr<const model::EquationsOfMotion> urdf_dynamics() {
  return std::make_shared<model::EquationsOfMotion>(urdf::make_urdf_robot_model(pera()));
}

Vector v3(double a, double b, double c) { return (Vector(3) << a, b, c).finished(); }

JointStops pera_stops() { return JointStops::from_description(pera(), kStep); }

// A plant with the same stops as the Bullet plant: the URDF model, RK4 at the same step.
ModelPlant model_plant(bool with_stops) {
  return ModelPlant(urdf_dynamics(), kStep,
                    with_stops ? std::optional<JointStops>(pera_stops()) : std::nullopt);
}

BulletPlant bullet_plant(bool with_stops) {
  BulletPlantOptions o;
  o.joint_limits = with_stops;
  return BulletPlant(pera(), o);
}

TEST(JointStops, TakesTheUrdfLimitsAndTheForearmInertia) {
  const JointStops s = pera_stops();
  ASSERT_EQ(s.dof(), 3);
  EXPECT_EQ(s.lower, v3(-kPi, -kPi, -2.8));
  EXPECT_EQ(s.upper, v3(kPi, kPi, 2.8));
  // The elbow is the last joint: its bound is the forearm about the elbow axis, exactly
  // (URDF: iyy 0.027563624779502627 kg m^2 about the COM, 1 kg at 0.16 m from the axis).
  const Vector inertia = JointStops::effective_inertia_bound(pera());
  EXPECT_NEAR(inertia(kElbow), 0.027563624779502627 + 0.16 * 0.16, 1e-15);
  const double omega = JointStops::kOmegaStep / kStep;
  EXPECT_NEAR(s.stiffness(kElbow), inertia(kElbow) * omega * omega, 1e-9);
  EXPECT_NEAR(s.damping(kElbow), 2.0 * inertia(kElbow) * omega, 1e-12);
  std::printf("stops: I_eff [%.4g %.4g %.4g] kg m^2, k [%.4g %.4g %.4g] N m/rad\n", inertia(0),
              inertia(1), inertia(2), s.stiffness(0), s.stiffness(1), s.stiffness(2));
}

// The stop only pushes outwards, damps only while beyond the limit, and is exactly zero inside.
TEST(JointStops, PushesOutOnlyBeyondALimit) {
  JointStops s = JointStops::for_inertia(v3(-1, -1, -1), v3(1, 1, 1), v3(1, 1, 1), 0.1);
  s.stiffness = v3(100, 100, 100);
  s.damping = v3(10, 10, 10);
  // Inside, even when moving fast: nothing.
  EXPECT_EQ(s.torque(v3(0.999, -0.999, 0.0), v3(50, -50, 5)), Vector::Zero(3));
  // Beyond the upper limit by 0.01, moving in at 1 rad/s: -k p - d v = -1 - 10.
  EXPECT_NEAR(s.torque(v3(1.01, 0, 0), v3(1, 0, 0))(0), -11.0, 1e-12);
  // Beyond the lower limit, moving in: positive.
  EXPECT_NEAR(s.torque(v3(0, -1.01, 0), v3(0, -1, 0))(1), 11.0, 1e-12);
  // Leaving fast (the damping would pull it in): clamped to zero, never pulling.
  EXPECT_EQ(s.torque(v3(1.01, -1.01, 0), v3(-2, 2, 0)), Vector::Zero(3));
  EXPECT_EQ(s.penetration(v3(1.01, -1.02, 0.5)), v3(1.01 - 1.0, -1.02 + 1.0, 0.0));
}

TEST(JointStops, RejectsBadInput) {
  EXPECT_THROW(JointStops::for_inertia(v3(0, 0, 0), v3(1, 1, 1), v3(1, 0, 1), 1e-3),
               std::invalid_argument);
  EXPECT_THROW(JointStops::for_inertia(v3(2, 0, 0), v3(1, 1, 1), v3(1, 1, 1), 1e-3),
               std::invalid_argument);
  EXPECT_THROW(JointStops::for_inertia(v3(0, 0, 0), v3(1, 1, 1), v3(1, 1, 1), 0.0),
               std::invalid_argument);
  BulletPlantOptions o;
  o.joint_stops = JointStops::for_inertia(Vector::Zero(2), Vector::Ones(2), Vector::Ones(2), 1e-3);
  EXPECT_THROW(BulletPlant(pera(), o), std::invalid_argument);
}

// The header's sampled-data argument: with the torque held over the step, the stop's step
// matrix has spectral radius < 1 for every true inertia from I_eff / 1.9 up (the bound is
// I_eff / 2), and > 1 below I_eff / 2 (the argument is tight, so the test can fail).
TEST(JointStops, HeldStopIsStableForEveryInertiaAboveHalfTheBound) {
  const double h = kStep, i_eff = 0.05;
  const JointStops s =
      JointStops::for_inertia(Vector::Zero(1), Vector::Ones(1), Vector::Constant(1, i_eff), h);
  auto radius = [&](double inertia) {
    const double a = s.stiffness(0) / inertia, b = s.damping(0) / inertia;
    Eigen::Matrix2d m;
    m << 1.0 - a * h * h / 2.0, h - b * h * h / 2.0, -a * h, 1.0 - b * h;
    return m.eigenvalues().cwiseAbs().maxCoeff();
  };
  for (double ratio : {1.0 / 1.9, 1.0, 3.0, 30.0, 1000.0}) {
    EXPECT_LT(radius(ratio * i_eff), 1.0) << "I / I_eff = " << ratio;
  }
  EXPECT_GT(radius(i_eff / 2.1), 1.0);
}

// I_eff must be below M_ii at every configuration (it bounds the inertia with the other joints
// locked), and within the factor 2 of the stability argument of the inertia the joint's torque
// really sees with the other joints free, 1 / (M^-1)_ii, wherever the joint is at a limit.
// Sampled on a grid (joint i at its limits, the others over their range): the bound of M_ii is
// rigorous by construction, this checks it and measures how conservative it is.
TEST(JointStops, InertiaBoundIsBelowTheArmsInertiaAtTheLimits) {
  const auto dynamics = urdf_dynamics();
  const JointStops s = pera_stops();
  const Vector bound = JointStops::effective_inertia_bound(pera());
  for (int i = 0; i < 3; ++i) {
    double min_mii = 1e9, min_articulated = 1e9;
    for (int a = 0; a <= 24; ++a) {
      for (int b = 0; b <= 24; ++b) {
        for (double side : {-1.0, 1.0}) {
          Vector q(3);
          int other = 0;
          for (int j = 0; j < 3; ++j) {
            if (j == i) {
              q(j) = side > 0 ? s.upper(j) : s.lower(j);
            } else {
              const double f = (other++ == 0 ? a : b) / 24.0;
              q(j) = s.lower(j) + f * (s.upper(j) - s.lower(j));
            }
          }
          const Matrix m = dynamics->mass_matrix(q);
          const Matrix m_inv = Eigen::LLT<Matrix>(m).solve(Matrix::Identity(3, 3));
          min_mii = std::min(min_mii, m(i, i));
          min_articulated = std::min(min_articulated, 1.0 / m_inv(i, i));
        }
      }
    }
    std::printf("joint %d: I_eff %.4g, min M_ii %.4g, min 1/(M^-1)_ii %.4g at its limits\n", i,
                bound(i), min_mii, min_articulated);
    EXPECT_LE(bound(i), min_mii * (1.0 + 1e-12));
    EXPECT_LT(bound(i), 2.0 * min_articulated);
  }
}

// The elbow driven by its full effort (+7.72 N m) from 2.0 rad at rest into its 2.8 rad stop,
// the shoulder held at 0 by a PD with gravity compensation (kp 60, kd 4, as in the Bullet plant
// tests: stable at 1 kHz), 1 s at 1 kHz.
struct StopRun {
  double max_penetration = 0.0;     ///< elbow, beyond 2.8 [rad]
  double max_q = -1e9;              ///< elbow [rad]
  double speed_before = 0.0;        ///< elbow velocity at the last tick before contact [rad/s]
  double penetration_before = 0.0;  ///< q3 - 2.8 then (< 0) [rad]
  double gravity_before = 0.0;      ///< dV/dq3 then [N m]
  double rest_penetration = 0.0;    ///< at the end [rad]
  double rest_velocity = 0.0;       ///< |elbow velocity| at the end [rad/s]
  double rest_gravity = 0.0;        ///< dV/dq3 at the end [N m]
  double settle_time = -1.0;        ///< from the first contact to within 5% of the rest value [s]
  Vector final_q;
};

StopRun drive_elbow_into_stop(Plant& plant, double duration = 1.0) {
  const auto model = urdf::make_urdf_robot_model(pera());
  const double effort = pera().effort_limits()(kElbow), upper = 2.8;
  plant.reset(v3(0.0, 0.0, 2.0), Vector::Zero(3));
  StopRun r;
  std::vector<double> penetration;
  long first_contact = -1;
  const long ticks = std::lround(duration / kStep);
  for (long k = 0; k < ticks; ++k) {
    const Vector& q = plant.positions();
    const Vector& v = plant.velocities();
    const Vector g = model->potential_gradient(q);
    Vector u(3);
    u(0) = g(0) - 60.0 * q(0) - 4.0 * v(0);
    u(1) = g(1) - 10.0 * q(1) - 0.5 * v(1);
    u(2) = effort;
    if (first_contact < 0) {
      r.speed_before = v(kElbow);
      r.penetration_before = q(kElbow) - upper;
      r.gravity_before = g(kElbow);
    }
    plant.step(u, kStep);
    const double p = plant.positions()(kElbow) - upper;
    if (p > 0.0 && first_contact < 0) first_contact = k;
    penetration.push_back(p);
    r.max_penetration = std::max(r.max_penetration, p);
    r.max_q = std::max(r.max_q, plant.positions()(kElbow));
  }
  r.final_q = plant.positions();
  r.rest_penetration = penetration.back();
  r.rest_velocity = std::abs(plant.velocities()(kElbow));
  r.rest_gravity = model->potential_gradient(plant.positions())(kElbow);
  if (first_contact >= 0) {
    long last_outside = first_contact;
    for (long k = first_contact; k < ticks; ++k) {
      const double off = std::abs(penetration[static_cast<std::size_t>(k)] - r.rest_penetration);
      if (off > 0.05 * std::abs(r.rest_penetration)) last_outside = k;
    }
    r.settle_time = static_cast<double>(last_outside - first_contact) * kStep;
  }
  return r;
}

void print_run(const char* name, const StopRun& r) {
  std::printf(
      "%s: elbow max overshoot %.4g rad (speed in %.3g rad/s), at rest %.6g rad (|v| %.2g), "
      "settled to 5%% in %.3g s\n",
      name, r.max_penetration, r.speed_before, r.rest_penetration, r.rest_velocity, r.settle_time);
}

// The stop's physics, 1-DoF: the elbow alone with the design inertia I_eff (the forearm about
// its axis, exactly; with the shoulder free it is 0.4% lower at the folded elbow, see
// InertiaBoundIsBelowTheArmsInertiaAtTheLimits), pushed by F = effort - dV/dq3 (gravity at
// the contact), the stop torque held over each 1 ms step as the plants do. Starting from the
// plant's last tick before the contact, the peak of this sampled model is the prediction;
// an analytic bound of it: the joint may enter by v h during the step in which the stop is not
// yet seen, then a critically damped stop peaks below F / k + v / (e omega) beyond that (step
// response below F / k, impulse response v t e^{-omega t} <= v / (e omega)).
double sampled_stop_peak(const JointStops& stops, double p, double v, double force) {
  const double k = stops.stiffness(kElbow), d = stops.damping(kElbow);
  const double inertia = JointStops::effective_inertia_bound(pera())(kElbow), h = kStep;
  double peak = p;
  for (int n = 0; n < 1000; ++n) {
    const double tau = p > 0.0 ? std::min(0.0, -k * p - d * v) : 0.0;
    const double a = (force + tau) / inertia;
    p += v * h + 0.5 * a * h * h;
    v += a * h;
    peak = std::max(peak, p);
  }
  return peak;
}

void expect_stop_physics(const StopRun& r, const JointStops& stops) {
  const double k = stops.stiffness(kElbow), omega = JointStops::kOmegaStep / kStep;
  const double effort = pera().effort_limits()(kElbow);
  const double force = effort - r.gravity_before;
  const double predicted = sampled_stop_peak(stops, r.penetration_before, r.speed_before, force);
  const double bound =
      r.speed_before * kStep + effort / k + r.speed_before / (std::exp(1.0) * omega);
  std::printf(
      "  predicted by the 1-DoF sampled stop %.4g rad; analytic bound %.4g = entry %.4g + static "
      "%.4g + dynamic %.4g; at rest expected %.6g rad\n",
      predicted, bound, r.speed_before * kStep, effort / k,
      r.speed_before / (std::exp(1.0) * omega), (effort - r.rest_gravity) / k);
  EXPECT_GT(r.max_penetration, 0.0);  // it did reach the stop
  EXPECT_LT(r.max_penetration, bound);
  // Measured 0.01679 rad against 0.01682 predicted (0.2%: the arm's coupling, the gravity change
  // over the contact); 3% still separates it from a stop one step late (+~0.014 rad) or of
  // another stiffness.
  EXPECT_NEAR(r.max_penetration, predicted, 0.03 * predicted);
  // At rest the stop balances the motor against gravity: p = (effort - dV/dq3) / k. Measured
  // 5.41348e-4 rad, equal to 6 digits, with |v| 3.7e-11 rad/s after 1 s; 1e-4 relative leaves
  // room for the damping term d |v| and the shoulder's residual motion.
  EXPECT_NEAR(r.rest_penetration, (effort - r.rest_gravity) / k,
              1e-4 * (effort - r.rest_gravity) / k);
  EXPECT_LT(r.rest_velocity, 1e-6);
  // Critically damped at omega = 500 rad/s the stop itself settles in ~0.01 s; the held
  // shoulder (its PD is far slower) keeps the reaction torque moving longer. Measured 0.07 s;
  // a stop with zeta = 0.1 would still ring above 5% for ~0.13 s (ln(31 / 0.05) / (zeta omega)).
  EXPECT_LT(r.settle_time, 0.1);
}

TEST(BulletPlantJointStops, ElbowAtFullEffortStopsAtItsLimit) {
  BulletPlant bullet = bullet_plant(true);
  const StopRun r = drive_elbow_into_stop(bullet);
  print_run("Bullet RK4, stops on", r);
  expect_stop_physics(r, *bullet.joint_stops());
  const LimitContacts c = bullet.limit_contacts();
  ASSERT_EQ(c.steps.size(), 3u);
  EXPECT_EQ(c.steps[0], 0);
  EXPECT_EQ(c.steps[1], 0);
  EXPECT_GT(c.steps[kElbow], 800);  // pressed into the stop from ~0.17 s to the end of 1 s
  EXPECT_NEAR(c.max_penetration(kElbow), r.max_penetration, 1e-15);
}

// The runner sees the plant through the sensor decorator: the contacts must come through it.
TEST(BulletPlantJointStops, SensedPlantReportsItsPlantsContacts) {
  SensorOptions encoders;
  encoders.counts_per_revolution = 65536;
  SensedPlant sensed(std::make_unique<BulletPlant>(pera()), encoders);
  drive_elbow_into_stop(sensed, 0.3);
  const LimitContacts c = sensed.limit_contacts();
  const LimitContacts inner = sensed.inner().limit_contacts();
  ASSERT_EQ(c.steps.size(), 3u);
  EXPECT_GT(c.steps[kElbow], 0);
  EXPECT_EQ(c.steps, inner.steps);
  EXPECT_EQ(c.max_penetration, inner.max_penetration);
}

TEST(BulletPlantJointStops, WithoutLimitsTheElbowPassesItsStop) {
  BulletPlant bullet = bullet_plant(false);
  const StopRun r = drive_elbow_into_stop(bullet);
  std::printf("Bullet RK4, stops off: elbow reaches %.3g rad\n", r.max_q);
  EXPECT_GT(r.max_q, 2.8 + 1.0);  // 7.72 N m keeps accelerating it through the fold
  EXPECT_TRUE(bullet.limit_contacts().steps.empty());
}

TEST(ModelPlantJointStops, ElbowAtFullEffortStopsAtItsLimit) {
  ModelPlant plant = model_plant(true);
  const StopRun r = drive_elbow_into_stop(plant);
  print_run("Model plant, stops on", r);
  expect_stop_physics(r, *plant.joint_stops());
  EXPECT_GT(plant.limit_contacts().steps[kElbow], 800);
  ModelPlant free = model_plant(false);
  EXPECT_GT(drive_elbow_into_stop(free).max_q, 2.8 + 1.0);
}

// Both plants hold the same stop torque over the same 1 ms steps: through the contact they stay
// together as closely as the two integrators do without it (1.5e-9 rad after 1 s of free swing).
TEST(BulletPlantJointStops, AgreesWithTheModelPlantThroughTheContact) {
  BulletPlant bullet = bullet_plant(true);
  ModelPlant model = model_plant(true);
  const StopRun a = drive_elbow_into_stop(bullet), b = drive_elbow_into_stop(model);
  std::printf("Bullet vs model plant through the stop: overshoot %.10g vs %.10g rad\n",
              a.max_penetration, b.max_penetration);
  EXPECT_NEAR(a.max_penetration, b.max_penetration, 1e-6);
}

// A motion that never reaches a limit is the unlimited one, to the bit: inside the limits the
// stop torque is exactly 0.0 and adding it changes no bit of the torque.
template <class MakePlant>
void expect_untouched(MakePlant make) {
  auto on = make(true), off = make(false);
  const Vector q0 = v3(0.3, 0.2, 1.0);  // the Bullet plant tests' free-swing start
  on.reset(q0, Vector::Zero(3));
  off.reset(q0, Vector::Zero(3));
  const JointStops stops = pera_stops();
  double closest = 1e9;
  for (int k = 0; k < 1000; ++k) {
    on.step(Vector::Zero(3), kStep);
    off.step(Vector::Zero(3), kStep);
    ASSERT_EQ(on.positions(), off.positions()) << "tick " << k;
    ASSERT_EQ(on.velocities(), off.velocities()) << "tick " << k;
    closest = std::min(closest, std::min((stops.upper - on.positions()).minCoeff(),
                                         (on.positions() - stops.lower).minCoeff()));
  }
  std::printf("free swing: closest approach to a limit %.3g rad\n", closest);
  EXPECT_GT(closest, 0.0);  // the premise: no limit reached
  EXPECT_EQ(on.limit_contacts().steps, std::vector<long>(3, 0));
}

TEST(BulletPlantJointStops, MotionInsideTheLimitsIsUntouched) {
  expect_untouched([](bool with) { return bullet_plant(with); });
}

TEST(ModelPlantJointStops, MotionInsideTheLimitsIsUntouched) {
  expect_untouched([](bool with) { return model_plant(with); });
}

// Free fall into the stops: upper arm horizontal, forearm folded past the vertical (2.5 rad), at
// rest, no torque: the forearm falls into the elbow's 2.8 rad stop, swings through and hits
// the -2.8 rad one, and so on for 3 s. The mechanical energy (kinetic + gravity) must never
// rise above its start: the stop's damping and clamp only take energy out. (Its elastic
// energy k p^2 / 2 is no storage function of the sampled stop: the joint crosses the limit
// during a step in which the stop does not push yet, so at that tick k p^2 / 2 appears on top
// of a kinetic energy not yet spent; what bounds the mechanical energy is the start.)
template <class P>
double energy_rise_in_free_fall(P& plant, long& contacts, double& loss) {
  plant.reset(v3(kPi / 2.0, 0.0, 2.5), Vector::Zero(3));
  const double e0 = plant.energy();
  double rise = -1e9;
  for (int k = 0; k < 3000; ++k) {
    plant.step(Vector::Zero(3), kStep);
    rise = std::max(rise, plant.energy() - e0);
  }
  loss = e0 - plant.energy();
  const LimitContacts c = plant.limit_contacts();
  contacts = c.steps[0] + c.steps[1] + c.steps[2];
  return rise;
}

TEST(BulletPlantJointStops, FreeFallIntoTheStopCreatesNoEnergy) {
  BulletPlant bullet = bullet_plant(true);
  long contacts = 0;
  double loss = 0.0;
  const double rise = energy_rise_in_free_fall(bullet, contacts, loss);
  std::printf(
      "Bullet free fall into the stops: %ld contact ticks, energy rise %.3g J, lost %.3g J\n",
      contacts, rise, loss);
  EXPECT_GT(contacts, 0);
  // Without contact the RK4 chain drifts ~1e-9 J in 5 s; 1e-6 J is the free swing's bound.
  EXPECT_LT(rise, 1e-6);
  EXPECT_GT(loss, 0.1);  // the contacts did dissipate
}

TEST(ModelPlantJointStops, FreeFallIntoTheStopCreatesNoEnergy) {
  ModelPlant plant = model_plant(true);
  long contacts = 0;
  double loss = 0.0;
  const double rise = energy_rise_in_free_fall(plant, contacts, loss);
  std::printf(
      "Model plant free fall into the stops: %ld contact ticks, energy rise %.3g J, lost %.3g J\n",
      contacts, rise, loss);
  EXPECT_GT(contacts, 0);
  EXPECT_LT(rise, 1e-6);
  EXPECT_GT(loss, 0.1);
}

}  // namespace
}  // namespace pera::plant
