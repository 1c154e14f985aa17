#include "pera/analysis/coupled_loop.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pera/analysis/joint_loop_stability.hpp"
#include "pera/model/equations_of_motion.hpp"

namespace pera::analysis {
namespace {

// Relative step of the central differences: the tick map is smooth (tanh, the rigid body), so
// the truncation error ~eps^2 and the round-off ~1e-16 / eps balance near 1e-5.
constexpr double kStep = 1e-6;

// A hold's run is at rest at its point when one more tick moves its state by less than this
// (relative to the state): far above a tick's round-off (~1e-15), far below any motion a limit
// cycle or an unsettled loop keeps.
constexpr double kAtRest = 1e-9;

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
        d_(r.delay_ticks),
        limits_(Vector::Constant(n_, INFINITY)),
        viscous_(r.viscous.size() ? r.viscous : Vector(Vector::Zero(n_))) {}

  int dim() const { return (3 + d_) * n_; }

  // The start: at rest at q0 for as long as the delay (the sensor's first readings).
  State start() const {
    State s(dim());
    s.head(3 * n_) << r_.q0, r_.q_dot0, r_.x_c0;
    for (int j = 0; j < d_; ++j) s.segment(line(j), n_) = r_.q0;
    return s;
  }

  // The state at tick k (t = k h) to the state at tick k + 1. (More numbers than a
  // pera::Vector's kMaxDof, hence Eigen's dynamic types for the state and its Jacobian.)
  State operator()(const State& s, long k) const {
    const Vector q = s.head(n_), v = s.segment(n_, n_), x = s.segment(2 * n_, n_);
    control::PassivityController law(controller_model_, trajectory_, r_.gains, limits_, x);
    const double t = static_cast<double>(k) * r_.period;
    // What the law reads at tick k: q_k-d, the oldest angle of the line.
    const Vector u = law.update(t, d_ == 0 ? q : Vector(s.segment(line(d_ - 1), n_))).command;
    Vector q1 = q, v1 = v;
    step_plant(q1, v1, u);
    // ... and at tick k + 1 (where it advances x_c): q_k+1-d.
    const Vector next = d_ == 0 ? q1 : d_ == 1 ? q : Vector(s.segment(line(d_ - 2), n_));
    law.update(t + r_.period, next);
    State out(dim());
    out.head(3 * n_) << q1, v1, law.internal_state();
    if (d_ > 0) {
      out.segment(line(0), n_) = q;
      out.segment(line(1), (d_ - 1) * n_) = s.segment(line(0), (d_ - 1) * n_);
    }
    return out;
  }

  Jacobian jacobian(const State& s, long k) const {
    Jacobian j = Jacobian::Zero(dim(), dim());
    for (int c = 0; c < dim(); ++c) {
      const int entry = c < 3 * n_ ? -1 : (c - 3 * n_) / n_;  // the delay line's, or none
      if (entry >= 0 && entry < d_ - 2) {
        // Neither read by the law at tick k nor at k + 1: only shifted one place down the line.
        j(c + n_, c) = 1.0;
        continue;
      }
      const double step = kStep * std::max(1.0, std::abs(s(c)));
      State plus = s, minus = s;
      plus(c) += step;
      minus(c) -= step;
      j.col(c) = ((*this)(plus, k) - (*this)(minus, k)) / (2.0 * step);
    }
    return j;
  }

 private:
  // Where delay-line entry j (q_k-1-j) starts in the state.
  int line(int j) const { return (3 + j) * n_; }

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
  int n_, d_;
  Vector limits_, viscous_;
};

// The walk's stop flag and progress: checked every 64 ticks; shown once it has taken a second.
class Walk {
 public:
  Walk(const CoupledLoopRequest& r, long total) : r_(r), total_(total) {}
  // False: stopped.
  bool tick(long done) {
    if (done % 64 != 0) return true;
    if (r_.stop && r_.stop->load(std::memory_order_relaxed)) return false;
    if (r_.progress && std::chrono::steady_clock::now() - start_ >= std::chrono::seconds(1)) {
      r_.progress(done, total_);
    }
    return true;
  }
  // The walk is done: a progress shown ends at the total.
  void finish() {
    if (r_.progress && std::chrono::steady_clock::now() - start_ >= std::chrono::seconds(1)) {
      r_.progress(total_, total_);
    }
  }

 private:
  const CoupledLoopRequest& r_;
  long total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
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
      r.delay_ticks < 0 || r.delay_ticks > kMaxAnalysedDelayTicks ||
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
  CoupledLoop out;
  out.window = r.window;
  out.ticks = last - first;
  out.dimension = map.dim();
  out.delay_ticks = r.delay_ticks;
  const auto stopped = [&out] {
    out.rho = std::numeric_limits<double>::quiet_NaN();
    out.interrupted = true;
    return out;
  };
  Walk walk(r, last);
  State s = map.start();
  for (long k = 0; k < first; ++k) {
    if (!walk.tick(k)) return stopped();
    s = map(s, k);
  }
  if (!s.allFinite()) throw std::runtime_error("coupled loop: the orbit diverged");
  if (r.window == CoupledWindow::kFixedPoint) {
    // A held point's figure is its Jacobian's only where the run has come to rest there; an
    // orbit still moving at the end (a limit cycle in tanh's saturation, or a loop too slow to
    // have settled) is measured as any other, over the ticks after the settle time.
    const State residual = map(s, first) - s;
    if (residual.lpNorm<Eigen::Infinity>() <=
        kAtRest * std::max(1.0, s.lpNorm<Eigen::Infinity>())) {
      out.rho = map.jacobian(s, first).eigenvalues().cwiseAbs().maxCoeff();
      walk.finish();
      return out;
    }
    out.window = CoupledWindow::kAfterSettle;
    out.hold_at_rest = false;
    first = std::min(last - 1, static_cast<long>(std::ceil(r.settle_time / r.period - 1e-9)));
    out.ticks = last - first;
    s = map.start();
    for (long k = 0; k < first; ++k) {
      if (!walk.tick(k)) return stopped();
      s = map(s, k);
    }
  }
  Jacobian q = Jacobian::Identity(map.dim(), map.dim());
  State log_growth = State::Zero(map.dim());
  for (long k = first; k < last; ++k) {
    if (!walk.tick(k)) return stopped();
    const Eigen::HouseholderQR<Jacobian> qr(map.jacobian(s, k) * q);
    q = qr.householderQ();
    log_growth += qr.matrixQR().diagonal().cwiseAbs().array().log().matrix();
    s = map(s, k);
    if (!s.allFinite()) throw std::runtime_error("coupled loop: the orbit diverged");
  }
  out.rho = std::exp(log_growth.maxCoeff() / static_cast<double>(out.ticks));
  walk.finish();
  return out;
}

}  // namespace pera::analysis
