#include "pera/plant/sensed_plant.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace pera::plant {

SensedPlant::SensedPlant(std::unique_ptr<Plant> plant, const SensorOptions& options)
    : plant_(std::move(plant)), options_(options) {
  if (!plant_) throw std::invalid_argument("sensors: no plant");
  if (options_.counts_per_revolution < 0) {
    throw std::invalid_argument("sensors: counts per revolution must not be negative");
  }
  if (options_.delay_ticks < 0) throw std::invalid_argument("sensors: delay must not be negative");
  if (options_.noise_std.size() != 0) {
    if (options_.noise_std.size() != plant_->dof()) {
      throw std::invalid_argument("sensors: noise_std must have " + std::to_string(plant_->dof()) +
                                  " entries");
    }
    if (!(options_.noise_std.array() >= 0.0).all() || !options_.noise_std.allFinite()) {
      throw std::invalid_argument("sensors: noise_std must be >= 0 and finite");
    }
  }
  if (options_.counts_per_revolution > 0) {
    resolution_ = 2.0 * std::numbers::pi / static_cast<double>(options_.counts_per_revolution);
  }
  readings_.resize(static_cast<std::size_t>(options_.delay_ticks) + 1);
  reset(plant_->positions(), plant_->velocities());
}

Vector SensedPlant::sample() {
  Vector q = plant_->positions();
  if (options_.noise_std.size() > 0) {
    for (Eigen::Index i = 0; i < q.size(); ++i) q(i) += options_.noise_std(i) * normal_(rng_);
  }
  if (resolution_ > 0.0) {
    for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = std::floor(q(i) / resolution_) * resolution_;
  }
  return q;
}

void SensedPlant::reset(const Vector& q0, const Vector& v0) {
  plant_->reset(q0, v0);
  rng_.seed(options_.seed);
  normal_.reset();
  // Before the first tick the sensor has seen the arm at rest at q0 for as long as the delay.
  const Vector first = sample();
  for (auto& r : readings_) r = first;
  newest_ = 0;
}

void SensedPlant::step(const Vector& u, double dt) {
  plant_->step(u, dt);
  newest_ = (newest_ + 1) % readings_.size();
  readings_[newest_] = sample();
}

Vector SensedPlant::measured_positions() const {
  // The oldest of delay + 1 samples is the one taken delay ticks ago.
  return readings_[(newest_ + 1) % readings_.size()];
}

}  // namespace pera::plant
