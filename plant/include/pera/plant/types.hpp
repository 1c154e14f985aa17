// Vector and matrix types of the plant library. They are the same Eigen types as the
// controller's (plant/ and controller/ do not include each other; app/ checks that they agree).
#pragma once

#include <Eigen/Core>

namespace pera::plant {

inline constexpr int kMaxDof = 7;

using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
using Matrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;

}  // namespace pera::plant
