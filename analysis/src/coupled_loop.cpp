#include "pera/analysis/coupled_loop.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

#include "pera/model/equations_of_motion.hpp"

namespace pera::analysis {
namespace {

// Relative step of the central differences: the tick map is smooth (tanh, the rigid body), so
// the truncation error ~eps^2 and the round-off ~1e-16 / eps balance near 1e-5.
constexpr double kStep = 1e-6;

using State = Eigen::VectorXd;
using Jacobian = Eigen::MatrixXd;

class TickMap {
 public:
  TickMap(std::shared_ptr<const model::RobotModel> controller_model,
          std::shared_ptr<const model::RobotModel> plant,
          std::shared_ptr<const planning::Trajectory> trajectory, const CoupledLoopRequest& r)
      : controller_model_(std::move(controller_model)),
        eom_(plant),
        trajectory_(std::move(trajectory)),
        r_(r),
        n_(plant->dof()),
        limits_(Vector::Constant(n_, INFINITY)),
        viscous_(r.viscous.size() ? r.viscous : Vector(Vector::Zero(n_))) {}

  int dim() const { return 3 * n_; }

  // The state at tick k (t = k h) to the state at tick k + 1. (3n numbers: more than a
  // pera::Vector's kMaxDof, hence Eigen's dynamic types for the state and its Jacobian.)
  State operator()(const State& s, long k) const {
    const Vector q = s.head(n_), v = s.segment(n_, n_), x = s.tail(n_);
    control::PassivityController law(controller_model_, trajectory_, r_.gains, limits_, x);
    const double t = static_cast<double>(k) * r_.period;
    const Vector u = law.update(t, q).command;
    Vector q1 = q, v1 = v;
    step_plant(q1, v1, u);
    law.update(t + r_.period, q1);
    State out(3 * n_);
    out << q1, v1, law.internal_state();
    return out;
  }

  Jacobian jacobian(const State& s, long k) const {
    Jacobian j(dim(), dim());
    for (int c = 0; c < dim(); ++c) {
      const double d = kStep * std::max(1.0, std::abs(s(c)));
      State plus = s, minus = s;
      plus(c) += d;
      minus(c) -= d;
      j.col(c) = ((*this)(plus, k) - (*this)(minus, k)) / (2.0 * d);
    }
    return j;
  }

 private:
  Vector acceleration(const Vector& q, const Vector& v, const Vector& u) const {
    Matrix m;
    Vector n;
    eom_.evaluate(q, v, m, n);  // M q_dd + n(q, q_dot) = u - b q_dot, as the model plant does
    return Eigen::LLT<Matrix>(m).solve(u - n - viscous_.cwiseProduct(v));
  }

  void step_plant(Vector& q, Vector& v, const Vector& u) const {
    const int steps = std::max(1, static_cast<int>(std::ceil(r_.period / r_.plant_substep - 1e-9)));
    const double h = r_.period / steps;
    for (int s = 0; s < steps; ++s) {
      const Vector a1 = acceleration(q, v, u);
      const Vector v2 = v + 0.5 * h * a1;
      const Vector a2 = acceleration(q + 0.5 * h * v, v2, u);
      const Vector v3 = v + 0.5 * h * a2;
      const Vector a3 = acceleration(q + 0.5 * h * v2, v3, u);
      const Vector v4 = v + h * a3;
      const Vector a4 = acceleration(q + h * v3, v4, u);
      q += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
      v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
  }

  std::shared_ptr<const model::RobotModel> controller_model_;
  model::EquationsOfMotion eom_;
  std::shared_ptr<const planning::Trajectory> trajectory_;
  CoupledLoopRequest r_;
  int n_;
  Vector limits_, viscous_;
};

}  // namespace

CoupledLoop coupled_loop(std::shared_ptr<const model::RobotModel> controller_model,
                         std::shared_ptr<const model::RobotModel> plant_model,
                         std::shared_ptr<const planning::Trajectory> trajectory,
                         const CoupledLoopRequest& r) {
  if (!plant_model) throw std::invalid_argument("coupled loop: no plant model");
  const int n = plant_model->dof();
  if (!controller_model || !trajectory || controller_model->dof() != n || r.q0.size() != n ||
      r.q_dot0.size() != n || r.x_c0.size() != n || !(r.period > 0.0) || !(r.plant_substep > 0.0) ||
      !(r.duration > 0.0) || (r.viscous.size() != 0 && r.viscous.size() != n) ||
      (r.window == CoupledWindow::kPeriod && !(r.trajectory_period > 0.0))) {
    throw std::invalid_argument("coupled loop: bad sizes or values");
  }
  const TickMap map(controller_model, plant_model, trajectory, r);
  const long last = static_cast<long>(std::floor(r.duration / r.period + 1e-9));
  long first = last - 1;  // kFixedPoint: the last tick's map
  if (r.window == CoupledWindow::kPeriod) {
    first = std::max(0L, last - std::lround(r.trajectory_period / r.period));
  } else if (r.window == CoupledWindow::kAfterSettle) {
    first = std::min(last - 1, static_cast<long>(std::ceil(r.settle_time / r.period - 1e-9)));
  }
  State s(3 * n);
  s << r.q0, r.q_dot0, r.x_c0;
  for (long k = 0; k < first; ++k) s = map(s, k);
  if (!s.allFinite()) throw std::runtime_error("coupled loop: the orbit diverged");
  CoupledLoop out;
  out.window = r.window;
  out.ticks = last - first;
  if (r.window == CoupledWindow::kFixedPoint) {
    out.rho = map.jacobian(s, first).eigenvalues().cwiseAbs().maxCoeff();
    return out;
  }
  Jacobian q = Jacobian::Identity(3 * n, 3 * n);
  State log_growth = State::Zero(3 * n);
  for (long k = first; k < last; ++k) {
    const Eigen::HouseholderQR<Jacobian> qr(map.jacobian(s, k) * q);
    q = qr.householderQ();
    log_growth += qr.matrixQR().diagonal().cwiseAbs().array().log().matrix();
    s = map(s, k);
    if (!s.allFinite()) throw std::runtime_error("coupled loop: the orbit diverged");
  }
  out.rho = std::exp(log_growth.maxCoeff() / static_cast<double>(out.ticks));
  return out;
}

}  // namespace pera::analysis
