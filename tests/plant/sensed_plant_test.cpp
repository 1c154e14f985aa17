// The encoder effects of SensedPlant, on a ModelPlant (any Plant works: it is a decorator).
#include "pera/plant/sensed_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/plant/model_plant.hpp"

namespace pera::plant {

using namespace pera::model;  // the robot models and their dynamics
namespace {

std::unique_ptr<Plant> swinging_arm() {
  auto p = std::make_unique<ModelPlant>(
      std::make_shared<model::EquationsOfMotion>(std::make_shared<model::PaperModel>()), 1e-3);
  return p;
}

const Vector kStart = (Vector(3) << 0.3, 0.2, 1.0).finished();

TEST(SensedPlant, WithoutEffectsReportsTheTruth) {
  SensedPlant p(swinging_arm(), {});
  p.reset(kStart, Vector::Zero(3));
  for (int k = 0; k < 100; ++k) {
    p.step(Vector::Zero(3), 1e-3);
    EXPECT_EQ(p.measured_positions(), p.positions());
  }
}

// Readings are whole counts: multiples of 2 pi / counts, at most one count below the truth.
TEST(SensedPlant, QuantizesToWholeCounts) {
  SensorOptions o;
  o.counts_per_revolution = 1 << 12;
  SensedPlant p(swinging_arm(), o);
  const double res = 2.0 * std::numbers::pi / 4096.0;
  EXPECT_DOUBLE_EQ(p.resolution(), res);
  p.reset(kStart, Vector::Zero(3));
  double largest_gap = 0.0;
  for (int k = 0; k < 1000; ++k) {
    p.step(Vector::Zero(3), 1e-3);
    const Vector m = p.measured_positions();
    for (int i = 0; i < 3; ++i) {
      const double counts = m(i) / res;
      // floor(x / res) * res / res is an integer up to one rounding of the product.
      EXPECT_NEAR(counts, std::round(counts), 1e-9);
      const double gap = p.positions()(i) - m(i);
      EXPECT_GE(gap, 0.0);
      EXPECT_LT(gap, res);
      largest_gap = std::max(largest_gap, gap);
    }
  }
  EXPECT_GT(largest_gap, 0.5 * res);  // it did quantize
}

// A delay of d ticks reports exactly the truth of d steps before (q0 before the start).
TEST(SensedPlant, DelaysByWholeTicks) {
  SensorOptions o;
  o.delay_ticks = 2;
  SensedPlant p(swinging_arm(), o);
  p.reset(kStart, Vector::Zero(3));
  std::vector<Vector> truth{p.positions()};
  EXPECT_EQ(p.measured_positions(), kStart);
  for (int k = 1; k <= 200; ++k) {
    p.step(Vector::Zero(3), 1e-3);
    truth.push_back(p.positions());
    const int seen = std::max(0, k - 2);
    EXPECT_EQ(p.measured_positions(), truth[static_cast<std::size_t>(seen)]) << "tick " << k;
  }
}

// Seeded Gaussian noise: the same seed gives the same readings after a reset; the sample
// standard deviation over 4000 readings is within 10% of the configured one (its own relative
// spread is 1/sqrt(2 N) = 1.1%); the truth is not touched.
TEST(SensedPlant, SeededGaussianNoise) {
  SensorOptions o;
  o.noise_std = (Vector(3) << 1e-3, 2e-3, 0.0).finished();
  o.seed = 42;
  SensedPlant p(swinging_arm(), o);
  auto run = [&] {
    p.reset(Vector::Zero(3), Vector::Zero(3));  // at rest hanging: the truth stays 0
    std::vector<Vector> readings;
    for (int k = 0; k < 4000; ++k) {
      p.step(Vector::Zero(3), 1e-3);
      readings.push_back(p.measured_positions());
    }
    return readings;
  };
  const auto a = run();
  const auto b = run();
  EXPECT_EQ(a, b);
  EXPECT_EQ(p.positions(), Vector::Zero(3));
  for (int i = 0; i < 3; ++i) {
    double sum_sq = 0.0;
    for (const auto& r : a) sum_sq += r(i) * r(i);
    const double std = std::sqrt(sum_sq / static_cast<double>(a.size()));
    if (o.noise_std(i) == 0.0) {
      EXPECT_EQ(std, 0.0);
    } else {
      EXPECT_NEAR(std, o.noise_std(i), 0.1 * o.noise_std(i));
    }
  }
}

TEST(SensedPlant, RejectsBadOptions) {
  SensorOptions o;
  o.delay_ticks = -1;
  EXPECT_THROW(SensedPlant(swinging_arm(), o), std::invalid_argument);
  o = {};
  o.noise_std = Vector::Constant(2, 1e-3);
  EXPECT_THROW(SensedPlant(swinging_arm(), o), std::invalid_argument);
  EXPECT_THROW(SensedPlant(nullptr, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pera::plant
