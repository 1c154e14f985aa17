#include "pera/model/robot_dynamics.hpp"

namespace pera::model {

void mass_matrix_and_coriolis_forces(const RobotModel& model, const Vector& q, const Vector& v,
                                     Matrix& mass_matrix, Vector& coriolis) {
  const Eigen::Index n = q.size();
  const AutoDiffMatrix m = model.mass_matrix_autodiff(seed_autodiff(q));
  // The derivative vector of entry (i, j) holds dM_ij/dq_k for k < n (zeros past n).
  // (C v)_i = sum_jk c_ijk v_j v_k with c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i);
  // the first two terms are equal after summing over j and k, so
  //   (C v)_i = sum_j (dM_ij/dq . v) v_j - 1/2 sum_jk v_j v_k dM_jk/dq_i.
  using Derivatives = AutoDiff::DerType;
  Derivatives v_padded = Derivatives::Zero();
  v_padded.head(n) = v;
  Derivatives gradient_of_vmv = Derivatives::Zero();  // d(v^T M v)/dq
  mass_matrix.resize(n, n);
  coriolis = Vector::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const Derivatives& dmij = m(i, j).derivatives();
      mass_matrix(i, j) = m(i, j).value();
      coriolis(i) += dmij.dot(v_padded) * v(j);
      gradient_of_vmv += (v(i) * v(j)) * dmij;
    }
  }
  coriolis -= 0.5 * gradient_of_vmv.head(n);
}

Vector coriolis_forces(const RobotModel& model, const Vector& q, const Vector& v) {
  Matrix m;
  Vector c;
  mass_matrix_and_coriolis_forces(model, q, v, m, c);
  return c;
}

Vector inverse_dynamics(const RobotModel& model, const Vector& q, const Vector& v,
                        const Vector& a) {
  return model.mass_matrix(q) * a + coriolis_forces(model, q, v) + model.potential_gradient(q);
}

double kinetic_energy(const RobotModel& model, const Vector& q, const Vector& v) {
  return 0.5 * v.dot(model.mass_matrix(q) * v);
}

}  // namespace pera::model
