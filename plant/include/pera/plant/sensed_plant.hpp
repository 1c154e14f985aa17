// Joint-angle sensors with the effects of a real arm's encoders, around any Plant (a
// decorator): what measured_positions() reports is
//   quantize(q(t_{k-d}) + noise),  quantize(x) = floor(x / res) * res,  res = 2 pi / counts,
// sampled once per step (one control tick), delayed by d whole ticks. The ground truth
// (positions(), velocities()) is passed through untouched for logging and metrics.
//
// Why it matters: a tick of delay makes the error the controller sees stale by about
// q_d_dot h, which the saturated law amplifies like the sampling misalignment of
// docs/control_law.md ("Sampling alignment").
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "pera/plant/plant.hpp"

namespace pera::plant {

struct SensorOptions {
  /// Encoder counts per revolution; 0: no quantization. The reading is the last whole count
  /// passed (floor), as a counter reports it.
  long counts_per_revolution = 0;
  Vector noise_std;        ///< Gaussian noise per joint [rad], before quantization; empty: none
  std::uint64_t seed = 1;  ///< of the noise; the same seed gives the same readings
  int delay_ticks = 0;     ///< whole control ticks (steps) between sampling and reporting

  bool active() const {
    return counts_per_revolution > 0 || noise_std.size() > 0 || delay_ticks > 0;
  }
};

class SensedPlant final : public Plant {
 public:
  /// Throws std::invalid_argument for a null plant, negative counts or delay, a noise vector of
  /// another size than the plant's dof or with negative entries.
  SensedPlant(std::unique_ptr<Plant> plant, const SensorOptions& options);

  int dof() const override { return plant_->dof(); }
  void reset(const Vector& q0, const Vector& v0) override;
  void step(const Vector& u, double dt) override;
  Vector measured_positions() const override;
  const Vector& positions() const override { return plant_->positions(); }
  const Vector& velocities() const override { return plant_->velocities(); }
  double time() const override { return plant_->time(); }
  LimitContacts limit_contacts() const override { return plant_->limit_contacts(); }

  /// Encoder resolution [rad]; 0 without quantization.
  double resolution() const { return resolution_; }
  Plant& inner() { return *plant_; }
  const Plant& inner() const { return *plant_; }

 private:
  Vector sample();

  std::unique_ptr<Plant> plant_;
  SensorOptions options_;
  double resolution_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Vector> readings_;  ///< ring buffer of delay_ticks + 1 samples
  std::size_t newest_ = 0;
};

}  // namespace pera::plant
