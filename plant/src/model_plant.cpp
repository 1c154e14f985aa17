#include "pera/plant/model_plant.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace pera::plant {

ModelPlant::ModelPlant(std::shared_ptr<const model::EquationsOfMotion> model, double max_substep,
                       std::optional<JointStops> stops)
    : model_(std::move(model)), max_substep_(max_substep), stops_(std::move(stops)) {
  if (!model_) throw std::invalid_argument("model plant: no equations of motion");
  if (!(max_substep_ > 0.0) || !std::isfinite(max_substep_)) {
    throw std::invalid_argument("model plant: substep must be positive (not " +
                                std::to_string(max_substep_) + ")");
  }
  if (stops_) stops_->validate(model_->dof());
  reset(Vector::Zero(model_->dof()), Vector::Zero(model_->dof()));
}

void ModelPlant::reset(const Vector& q0, const Vector& v0) {
  const int n = model_->dof();
  if (q0.size() != n || v0.size() != n) {
    throw std::invalid_argument("model plant: initial state must have " + std::to_string(n) +
                                " entries");
  }
  q_ = q0;
  v_ = v0;
  t_ = 0.0;
  contacts_.reset(n);
}

int ModelPlant::substeps_for(double dt) const {
  // The 1e-9 keeps dt = k * max_substep (up to round-off) at exactly k steps.
  return std::max(1, static_cast<int>(std::ceil(dt / max_substep_ - 1e-9)));
}

Vector ModelPlant::acceleration(const Vector& q, const Vector& v, const Vector& u) const {
  Matrix m;
  Vector n;
  model_->evaluate(q, v, m, n);
  return Eigen::LLT<Matrix>(m).solve(u - n);
}

void ModelPlant::step(const Vector& u, double dt) {
  if (u.size() != model_->dof()) {
    throw std::invalid_argument("model plant: torque has " + std::to_string(u.size()) +
                                " entries, expected " + std::to_string(model_->dof()));
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("model plant: step must be positive");
  }
  const int steps = substeps_for(dt);
  const double h = dt / steps;
  contacts_.begin_step();
  for (int s = 0; s < steps; ++s) {
    Vector u_step = u;
    if (stops_) {
      u_step += stops_->torque(q_, v_);
      contacts_.record(stops_->penetration(q_));
    }
    const Vector a1 = acceleration(q_, v_, u_step);
    const Vector v2 = v_ + 0.5 * h * a1;
    const Vector a2 = acceleration(q_ + 0.5 * h * v_, v2, u_step);
    const Vector v3 = v_ + 0.5 * h * a2;
    const Vector a3 = acceleration(q_ + 0.5 * h * v2, v3, u_step);
    const Vector v4 = v_ + h * a3;
    const Vector a4 = acceleration(q_ + h * v3, v4, u_step);
    q_ += h / 6.0 * (v_ + 2.0 * v2 + 2.0 * v3 + v4);
    v_ += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  contacts_.end_step();
  t_ += dt;
}

}  // namespace pera::plant
