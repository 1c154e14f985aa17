// A closed loop of the paper's simulation written against the installed pera::model,
// pera::planning and pera::control only (what a robot's control computer links): the saturated
// law (Proposition 3) with the paper's simulation gains on the paper's analytic model,
// integrated here by RK4 with the torque held over each step.
//
// Exit code 0 when the tracking error after 5 s is below kMaxError, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <memory>

#include <Eigen/Cholesky>

#include "pera/control/passivity_controller.hpp"
#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/planning/circle_trajectory.hpp"

namespace {

constexpr double kStep = 1e-4;     // s: controller period and RK4 step
constexpr double kDuration = 5.0;  // s
// |q - q_d| at 5 s is the tail of the start-up transient from the arm hanging down (q_d(0) is
// 1.14 rad away on joint 3): this loop measures max 4.22e-3 rad (joint 2), the bench's model
// plant at 1 kHz 4.23e-3 rad (docs/install.md). 0.01 rad leaves a factor 2.4; with no torque
// the arm stays hanging and the error is 2.0 rad (q_d3(5 s) = pi/2 + asin(0.2 / 0.48)).
constexpr double kMaxError = 0.01;  // rad

pera::Vector vec3(double a, double b, double c) {
  pera::Vector v(3);
  v << a, b, c;
  return v;
}

struct State {
  pera::Vector q, v;
};

// q_ddot = M(q)^-1 (u - C(q, v) v - dV/dq(q)).
pera::Vector acceleration(const pera::model::EquationsOfMotion& eom, const pera::Vector& q,
                          const pera::Vector& v, const pera::Vector& u) {
  pera::Matrix m;
  pera::Vector n;
  eom.evaluate(q, v, m, n);
  return m.ldlt().solve(u - n);
}

State rk4(const pera::model::EquationsOfMotion& eom, const State& s, const pera::Vector& u,
          double h) {
  const pera::Vector a1 = acceleration(eom, s.q, s.v, u);
  const pera::Vector q2 = s.q + 0.5 * h * s.v, v2 = s.v + 0.5 * h * a1;
  const pera::Vector a2 = acceleration(eom, q2, v2, u);
  const pera::Vector q3 = s.q + 0.5 * h * v2, v3 = s.v + 0.5 * h * a2;
  const pera::Vector a3 = acceleration(eom, q3, v3, u);
  const pera::Vector q4 = s.q + h * v3, v4 = s.v + h * a3;
  const pera::Vector a4 = acceleration(eom, q4, v4, u);
  return {s.q + h / 6.0 * (s.v + 2.0 * v2 + 2.0 * v3 + v4),
          s.v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)};
}

}  // namespace

int main() {
  const auto model = std::make_shared<const pera::model::PaperModel>();
  const pera::model::EquationsOfMotion eom(model);
  const auto circle = std::make_shared<const pera::planning::CircleTrajectory>(
      0.2, 10.0, model->parameters().L2);  // r [m], T [s], L2 [m]

  pera::control::PassivityGains gains;
  gains.shaping = pera::control::PotentialShaping::kSaturated;
  gains.alpha = vec3(11.0, 1.7, 6.0);   // N m
  gains.beta = vec3(40.0, 30.0, 30.0);  // 1/rad
  gains.k_c = vec3(1.0, 2.0, 0.1);
  gains.r_c = vec3(0.4, 0.11, 0.5);
  const pera::Vector limits = vec3(18.77, 3.32, 7.72);  // N m: the PERA's motors
  pera::control::PassivityController controller(model, circle, gains, limits,
                                                pera::Vector::Zero(3));

  State s{pera::Vector::Zero(3), pera::Vector::Zero(3)};  // hanging down, at rest
  const long steps = std::lround(kDuration / kStep);
  for (long k = 0; k < steps; ++k) {
    const pera::Vector torque = controller.update(static_cast<double>(k) * kStep, s.q).torque;
    s = rk4(eom, s, torque, kStep);
  }

  const pera::Vector error = s.q - circle->sample(kDuration).q;
  const double worst = error.cwiseAbs().maxCoeff();
  std::printf("|q - q_d| at %.1f s: [%.3g, %.3g, %.3g] rad (max %.3g, bound %.3g)\n", kDuration,
              std::abs(error(0)), std::abs(error(1)), std::abs(error(2)), worst, kMaxError);
  return std::isfinite(worst) && worst < kMaxError ? 0 : 1;
}
