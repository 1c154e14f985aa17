#include "pera/model/rigid_chain_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace pera::model {

namespace {
[[noreturn]] void reject(std::size_t body, const std::string& what) {
  throw std::invalid_argument("rigid chain model: body " + std::to_string(body) + ": " + what);
}
}  // namespace

RigidChainModel::RigidChainModel(RigidChainParameters parameters) : p_(std::move(parameters)) {
  if (p_.bodies.empty() || p_.bodies.size() > static_cast<std::size_t>(kMaxDof)) {
    throw std::invalid_argument("rigid chain model: needs 1.." + std::to_string(kMaxDof) +
                                " bodies, got " + std::to_string(p_.bodies.size()));
  }
  if (!p_.gravity.allFinite()) throw std::invalid_argument("rigid chain model: gravity not finite");
  const auto n = static_cast<Eigen::Index>(p_.bodies.size());
  for (const Vector* v : {&p_.limits.lower, &p_.limits.upper, &p_.limits.effort}) {
    if (v->size() != 0 && v->size() != n) {
      throw std::invalid_argument("rigid chain model: joint limits need one entry per body");
    }
    if (v->hasNaN()) throw std::invalid_argument("rigid chain model: a joint limit is NaN");
  }
  if (p_.limits.lower.size() == n && p_.limits.upper.size() == n &&
      (p_.limits.lower.array() > p_.limits.upper.array()).any()) {
    throw std::invalid_argument("rigid chain model: a lower joint limit is above its upper one");
  }
  for (std::size_t i = 0; i < p_.bodies.size(); ++i) {
    const RigidBody& b = p_.bodies[i];
    if (!b.joint_rotation.allFinite() || !b.joint_translation.allFinite() || !b.axis.allFinite() ||
        !b.com.allFinite() || !b.inertia.allFinite()) {
      reject(i, "parameters must be finite");
    }
    // The frames feed products of many rotations: accept round-off, nothing more.
    if ((b.joint_rotation.transpose() * b.joint_rotation - Eigen::Matrix3d::Identity()).norm() >
            1e-12 ||
        b.joint_rotation.determinant() < 0.0) {
      reject(i, "joint_rotation is not a rotation");
    }
    if (std::abs(b.axis.norm() - 1.0) > 1e-12) reject(i, "axis must be a unit vector");
    if (!(b.mass > 0.0)) reject(i, "mass must be positive (not " + std::to_string(b.mass) + ")");
    if ((b.inertia - b.inertia.transpose()).norm() > 1e-12 * b.inertia.norm()) {
      reject(i, "inertia must be symmetric");
    }
    if (!(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.inertia).eigenvalues()(0) > 0.0)) {
      reject(i, "inertia must be positive definite");
    }
    Frame f;
    f.identity_rotation = b.joint_rotation == Eigen::Matrix3d::Identity();
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {1.0, -1.0}) {
        if (b.axis == sign * Eigen::Vector3d::Unit(axis)) {
          f.coordinate_axis = axis;
          f.axis_sign = sign;
        }
      }
    }
    f.skew << 0, -b.axis.z(), b.axis.y(), b.axis.z(), 0, -b.axis.x(), -b.axis.y(), b.axis.x(), 0;
    f.skew2 = f.skew * f.skew;
    frames_.push_back(f);
  }
  // The header derives the bound: sum over the bodies b at or beyond m of m_b rho_bm.
  const double g = p_.gravity.norm();
  for (std::size_t m = 0; m < p_.bodies.size(); ++m) {
    const Eigen::Vector3d& axis = p_.bodies[m].axis;
    double sum = p_.bodies[m].mass * axis.cross(p_.bodies[m].com).norm();
    for (std::size_t b = m + 1; b < p_.bodies.size(); ++b) {
      double rho = axis.cross(p_.bodies[m + 1].joint_translation).norm();
      for (std::size_t l = m + 2; l <= b; ++l) rho += p_.bodies[l].joint_translation.norm();
      rho += p_.bodies[b].com.norm();
      sum += p_.bodies[b].mass * rho;
    }
    derivative_bound_[m] = g * sum;
  }
}

double RigidChainModel::potential_energy(const Vector& q) const {
  const Kinematics<double> k = kinematics(q);
  double v = 0.0;
  for (std::size_t i = 0; i < p_.bodies.size(); ++i)
    v -= p_.bodies[i].mass * p_.gravity.dot(k.com[i]);
  return v;
}

double RigidChainModel::potential_derivative_bound(std::span<const int> joints) const {
  if (joints.empty()) return std::numeric_limits<double>::infinity();  // V itself: not needed
  const int m = *std::max_element(joints.begin(), joints.end());
  if (m < 0 || m >= dof()) throw std::out_of_range("rigid chain model: joint out of range");
  return derivative_bound_[static_cast<std::size_t>(m)];
}

}  // namespace pera::model
