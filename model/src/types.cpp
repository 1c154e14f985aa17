#include "pera/model/types.hpp"

namespace pera {

AutoDiffVector seed_autodiff(const Vector& q) {
  const Eigen::Index n = q.size();
  AutoDiffVector x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = AutoDiff(q(i), kMaxDof, i);
  return x;
}

}  // namespace pera
