// The model plant integrates the equations of motion it is given: checked with conserved
// energy and with the convergence order of RK4 (not with the integrator's own output alone).
#include "pera/plant/model_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"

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
