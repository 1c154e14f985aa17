#include "pera/controller/robot_dynamics.hpp"

namespace pera::control {

Vector coriolis_forces(const RobotModel& model, const Vector& q, const Vector& v) {
  const Eigen::Index n = q.size();
  const AutoDiffMatrix m = model.mass_matrix_autodiff(seed_autodiff(q));
  // dm[k](i, j) = dM_ij/dq_k.
  std::array<Matrix, kMaxDof> dm;
  for (Eigen::Index k = 0; k < n; ++k) {
    Matrix& dmk = dm[static_cast<std::size_t>(k)];
    dmk.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        const auto& der = m(i, j).derivatives();
        dmk(i, j) = der.size() > 0 ? der(k) : 0.0;
      }
  }
  // (C v)_i = sum_jk c_ijk v_j v_k with c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i).
  Vector c = Vector::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = 0; k < n; ++k) {
        const double christoffel =
            0.5 * (dm[static_cast<std::size_t>(k)](i, j) + dm[static_cast<std::size_t>(j)](i, k) -
                   dm[static_cast<std::size_t>(i)](j, k));
        s += christoffel * v(j) * v(k);
      }
    c(i) = s;
  }
  return c;
}

Vector inverse_dynamics(const RobotModel& model, const Vector& q, const Vector& v,
                        const Vector& a) {
  return model.mass_matrix(q) * a + coriolis_forces(model, q, v) + model.potential_gradient(q);
}

double kinetic_energy(const RobotModel& model, const Vector& q, const Vector& v) {
  return 0.5 * v.dot(model.mass_matrix(q) * v);
}

}  // namespace pera::control
