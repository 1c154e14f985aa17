#include "pera/plant/model_plant.hpp"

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

namespace {

// x with M x = b for a symmetric positive definite M of at most kMaxDof rows: Cholesky
// M = L L^T and two substitutions, in plain loops on the stack. Eigen's LLT on the
// run-time-sized matrices took half the plant's arithmetic at three joints (its general
// blocked code, the triangular solves' dispatch). A pivot that is not positive (M not positive
// definite, or NaN) makes x NaN, for the runner's divergence check to report (Eigen's LLT
// left x unspecified there).
Vector solve_positive_definite(const Matrix& m, const Vector& b) {
  const Eigen::Index n = m.rows();
  Matrix l(n, n);
  Vector x(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = m(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(d > 0.0)) return Vector::Constant(n, std::nan(""));
    l(j, j) = std::sqrt(d);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = m(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s / l(j, j);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {  // L y = b
    double s = b(i);
    for (Eigen::Index k = 0; k < i; ++k) s -= l(i, k) * x(k);
    x(i) = s / l(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // L^T x = y
    double s = x(i);
    for (Eigen::Index k = i + 1; k < n; ++k) s -= l(k, i) * x(k);
    x(i) = s / l(i, i);
  }
  return x;
}

}  // namespace

Vector ModelPlant::acceleration(const Vector& q, const Vector& v, const Vector& u) const {
  Matrix m;
  Vector n;
  model_->evaluate(q, v, m, n);
  return solve_positive_definite(m, u - n);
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
