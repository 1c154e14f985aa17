// The model plant integrates the equations of motion it is given: checked with conserved
// energy and with the convergence order of RK4 (not with the integrator's own output alone).
#include "pera/plant/model_plant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/robot_dynamics.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::plant {

using namespace pera::model;  // the robot models and their dynamics
namespace {

std::shared_ptr<const EquationsOfMotion> paper_dynamics() {
  return std::make_shared<model::EquationsOfMotion>(std::make_shared<model::PaperModel>());
}

Vector start_q() {
  Vector q(3);
  q << 0.3, 0.2, 1.0;
  return q;
}

// Free swing (u = 0) from q = (0.3, 0.2, 1.0) at rest: total energy is conserved by the
// dynamics. RK4 at 1e-3 s on motions of ~1 Hz has a per-step error of ~(h w)^5 ~ 1e-14 of the
// energy, so 5 s may drift by ~1e-10 J of the ~1 J in play: measured largest drift 4.2e-10 J,
// bound 1e-9 J (2.4x). A wrong Coriolis term makes energy drift by percents within a second.
TEST(ModelPlant, FreeSwingConservesEnergy) {
  ModelPlant plant(paper_dynamics(), 1e-3);
  plant.reset(start_q(), Vector::Zero(3));
  const double e0 = plant.energy();
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    plant.step(Vector::Zero(3), 1e-3);
    worst = std::max(worst, std::abs(plant.energy() - e0));
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT((plant.positions() - start_q()).norm(), 0.1);  // it did swing: measured 1.49 rad
  EXPECT_NEAR(plant.time(), 5.0, 1e-9);
}

// RK4 is fourth order: halving the step divides the error at t = 1 s by ~16. Reference: the
// same plant at 1/64 of the coarse step. Measured ratio 12.8 (errors 5.95e-6 and 4.65e-7 rad);
// 12..20 allows for the higher-order terms at these steps (third order would give 8). The
// coarse error itself is bounded at 1.5e-5 rad (2.5x).
TEST(ModelPlant, ConvergesWithFourthOrder) {
  Vector u(3);
  u << 0.5, -0.2, 0.3;
  auto final_q = [&](double substep) {
    ModelPlant plant(paper_dynamics(), substep);
    plant.reset(start_q(), Vector::Zero(3));
    for (int k = 0; k < 100; ++k) plant.step(u, 0.01);
    return Vector(plant.positions());
  };
  const Vector reference = final_q(0.01 / 64);
  const double e1 = (final_q(0.01) - reference).norm();
  const double e2 = (final_q(0.005) - reference).norm();
  EXPECT_LE(e1, 1.5e-5);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

// The plant's stages take M and C v + dV/dq from the model's fast form and solve with their own
// small Cholesky kernel; before, from AutoDiff derivatives of M and Eigen's LLT. That computation
// is the reference here, in an RK4 of the test's own: over 3 s of a forced swing (1.6 rad and
// more on the paper's model) the two stay within 1e-12 rad, the project's bound on how far a
// rewrite of the plant's arithmetic may move a trajectory (measured: a few 1e-15 rad; a wrong
// term is off by order one within a step).
TEST(ModelPlant, StagesEqualTheAutoDiffEquationsOfMotion) {
  const auto reference_acceleration = [](const RobotModel& m, const Vector& q, const Vector& v,
                                         const Vector& u) {
    Matrix mass;
    Vector coriolis;
    mass_matrix_and_coriolis_forces(m, q, v, mass, coriolis);
    return Vector(Eigen::LLT<Matrix>(mass).solve(u - coriolis - m.potential_gradient(q)));
  };
  const std::shared_ptr<const RobotModel> models[] = {
      std::make_shared<PaperModel>(),
      urdf::make_urdf_robot_model(
          urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"))};
  for (const auto& m : models) {
    ModelPlant plant(std::make_shared<EquationsOfMotion>(m), 1e-3);
    Vector u(3);
    u << 0.5, -0.2, 0.3;
    Vector q = start_q(), v = Vector::Zero(3);
    plant.reset(q, v);
    double worst = 0.0;
    const double h = 1e-3;
    for (int k = 0; k < 3000; ++k) {
      plant.step(u, h);
      const Vector a1 = reference_acceleration(*m, q, v, u);
      const Vector v2 = v + 0.5 * h * a1;
      const Vector a2 = reference_acceleration(*m, q + 0.5 * h * v, v2, u);
      const Vector v3 = v + 0.5 * h * a2;
      const Vector a3 = reference_acceleration(*m, q + 0.5 * h * v2, v3, u);
      const Vector v4 = v + h * a3;
      const Vector a4 = reference_acceleration(*m, q + h * v3, v4, u);
      q += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
      v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      worst = std::max(worst, (plant.positions() - q).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-12) << m->name();
    EXPECT_GT((q - start_q()).norm(), 0.5) << m->name();  // it moved
  }
}

// step(u, dt) holds u over dt and takes ceil(dt / substep) equal steps: one step of 4e-3 s is
// bit-for-bit four steps of 1e-3 s (measured: identical; 4e-3 / 4 is exactly the 1e-3 double).
TEST(ModelPlant, SubstepsEvenlyWithTheTorqueHeld) {
  ModelPlant a(paper_dynamics(), 1e-3), b(paper_dynamics(), 1e-3);
  EXPECT_EQ(a.substeps_for(1e-3), 1);
  EXPECT_EQ(a.substeps_for(5e-3), 5);
  EXPECT_EQ(a.substeps_for(1.5e-3), 2);
  Vector u(3);
  u << 1.0, 0.1, -0.4;
  a.reset(start_q(), Vector::Zero(3));
  b.reset(start_q(), Vector::Zero(3));
  a.step(u, 4e-3);
  for (int k = 0; k < 4; ++k) b.step(u, 1e-3);
  EXPECT_EQ(a.positions(), b.positions());
  EXPECT_EQ(a.velocities(), b.velocities());
}

TEST(ModelPlant, RejectsBadInput) {
  EXPECT_THROW(ModelPlant(paper_dynamics(), 0.0), std::invalid_argument);
  EXPECT_THROW(ModelPlant(nullptr, 1e-3), std::invalid_argument);
  ModelPlant plant(paper_dynamics(), 1e-3);
  EXPECT_THROW(plant.reset(Vector::Zero(2), Vector::Zero(3)), std::invalid_argument);
  EXPECT_THROW(plant.step(Vector::Zero(2), 1e-3), std::invalid_argument);
  EXPECT_THROW(plant.step(Vector::Zero(3), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace pera::plant
