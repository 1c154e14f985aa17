#include "pera/analysis/joint_loop_stability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace pera::analysis {

JointLoopStability sampled_loop_stability(const JointLoop& l) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(l.stiffness) || !positive(l.inertia) || !positive(l.k_c) || !positive(l.r_c) ||
      !positive(l.period) || !(std::isfinite(l.viscous) && l.viscous >= 0.0) || l.delay_ticks < 0 ||
      l.delay_ticks > kMaxAnalysedDelayTicks || l.x_c_substeps < 0) {
    throw std::invalid_argument(
        "joint loop: gains, inertia and period must be positive and finite");
  }
  const double h = l.period, k = l.stiffness, m = l.inertia;
  // The plant over one period under a held torque u: e' = e + g1 v + g2 u/m, v' = E v + g1 u/m,
  // with E = exp(-c h), g1 = (1 - E)/c, g2 = (h - g1)/c, c = b/m (their limits h, h^2/2 as c->0;
  // expm1 keeps them accurate for small c h).
  const double c = l.viscous / m;
  const double ch = c * h;
  const double e_decay = std::exp(-ch);
  const double g1 = ch > 1e-8 ? -std::expm1(-ch) / c : h * (1.0 - ch / 2.0);
  const double g2 = ch > 1e-8 ? (h - g1) / c : h * h * (0.5 - ch / 6.0);
  // x_c over one period with the error held: x' = a x + b e. On x_c' = lambda (x_c + e k/(k +
  // K_c)), lambda = -R_c (k + K_c), RK4 multiplies x_c + e k/(k + K_c) by its stability
  // polynomial R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 a substep, as the exponential does by e^z.
  const double z = -l.r_c * (k + l.k_c) * h;
  double a = std::exp(z);
  double a_minus_1 = std::expm1(z);
  if (l.x_c_substeps > 0) {
    const double zs = z / l.x_c_substeps;
    const double r = 1.0 + zs * (1.0 + zs * (0.5 + zs * (1.0 / 6.0 + zs / 24.0)));
    a = std::pow(r, l.x_c_substeps);
    a_minus_1 = a - 1.0;
  }
  const double b = a_minus_1 * k / (k + l.k_c);
  // State: e, v, x_c, then the d older errors e_{k-1} .. e_{k-d}; the law uses the oldest.
  const int d = l.delay_ticks;
  const int n = 3 + d;
  const int used = d == 0 ? 0 : 2 + d;  // index of the error the controller reads
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(n, n);
  // u = -k (e_used + x)
  map(0, 0) += 1.0;
  map(0, 1) += g1;
  map(0, used) += -k * g2 / m;
  map(0, 2) += -k * g2 / m;
  map(1, 1) += e_decay;
  map(1, used) += -k * g1 / m;
  map(1, 2) += -k * g1 / m;
  map(2, 2) += a;
  map(2, used) += b;
  if (d > 0) {
    map(3, 0) = 1.0;  // e_{k} becomes e_{(k+1)-1}
    for (int j = 4; j < n; ++j) map(j, j - 1) = 1.0;
  }
  const Eigen::VectorXcd eigenvalues = map.eigenvalues();
  return {eigenvalues.cwiseAbs().maxCoeff(), std::sqrt(k / m) * h};
}

}  // namespace pera::analysis
