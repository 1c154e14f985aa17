#include "pera/plant/joint_stops.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pera/urdf/robot_description.hpp"

namespace pera::plant {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_size(const Vector& v, int dof, const char* name) {
  if (v.size() != dof) {
    throw std::invalid_argument(std::string("joint stops: ") + name + " has " +
                                std::to_string(v.size()) + " entries, expected " +
                                std::to_string(dof));
  }
}

// The description marks a missing limit with +-1e300; the stops with +-inf.
double limit_or_inf(double limit) {
  if (limit >= 1e300) return kInf;
  if (limit <= -1e300) return -kInf;
  return limit;
}

}  // namespace

JointStops JointStops::for_inertia(const Vector& lower, const Vector& upper,
                                   const Vector& inertia_lower_bound, double step) {
  const int n = static_cast<int>(lower.size());
  check_size(upper, n, "upper");
  check_size(inertia_lower_bound, n, "inertia bound");
  if (!(step > 0.0) || !std::isfinite(step)) {
    throw std::invalid_argument("joint stops: step must be positive");
  }
  const double omega = kOmegaStep / step;
  JointStops s;
  s.lower = lower;
  s.upper = upper;
  s.stiffness.resize(n);
  s.damping.resize(n);
  for (int i = 0; i < n; ++i) {
    const double inertia = inertia_lower_bound(i);
    if (!(inertia > 0.0) || !std::isfinite(inertia)) {
      throw std::invalid_argument("joint stops: inertia bound " + std::to_string(i) +
                                  " must be positive");
    }
    s.stiffness(i) = inertia * omega * omega;
    s.damping(i) = 2.0 * kDampingRatio * inertia * omega;
  }
  s.validate(n);
  return s;
}

JointStops JointStops::from_description(const urdf::RobotDescription& description, double step) {
  const int n = description.dof();
  Vector lower(n), upper(n);
  for (int i = 0; i < n; ++i) {
    const urdf::Joint& j = description.joints()[static_cast<std::size_t>(
        description.moving_joints()[static_cast<std::size_t>(i)])];
    const bool limited = j.type == urdf::JointType::kRevolute;
    lower(i) = limited ? limit_or_inf(j.lower) : -kInf;
    upper(i) = limited ? limit_or_inf(j.upper) : kInf;
  }
  return for_inertia(lower, upper, effective_inertia_bound(description), step);
}

Vector JointStops::effective_inertia_bound(const urdf::RobotDescription& description) {
  const std::vector<urdf::ChainBody> bodies = description.chain_bodies();
  const int n = static_cast<int>(bodies.size());
  // Smallest principal moment of every body about its own COM.
  Vector smallest(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Matrix3d& inertia = bodies[static_cast<std::size_t>(j)].inertial.inertia;
    smallest(j) = std::max(
        0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly)
                 .eigenvalues()(0));
  }
  Vector bound(n);
  for (int i = 0; i < n; ++i) {
    const urdf::ChainBody& b = bodies[static_cast<std::size_t>(i)];
    // The axis passes through the body frame's origin (the body frame is the joint's child link
    // frame): inertia about it = a^T I_c a + m (|c|^2 - (a . c)^2).
    const Eigen::Vector3d& a = b.axis;
    const Eigen::Vector3d& c = b.inertial.com;
    const double along = a.dot(c);
    double m_ii = a.dot(b.inertial.inertia * a) +
                  b.inertial.mass * std::max(0.0, c.squaredNorm() - along * along);
    for (int j = i + 1; j < n; ++j) m_ii += smallest(j);
    bound(i) = m_ii;
  }
  return bound;
}

void JointStops::validate(int dof) const {
  check_size(lower, dof, "lower");
  check_size(upper, dof, "upper");
  check_size(stiffness, dof, "stiffness");
  check_size(damping, dof, "damping");
  for (int i = 0; i < dof; ++i) {
    if (!(lower(i) <= upper(i))) {
      throw std::invalid_argument("joint stops: joint " + std::to_string(i) +
                                  " needs lower <= upper");
    }
    if (!(stiffness(i) >= 0.0) || !std::isfinite(stiffness(i)) || !(damping(i) >= 0.0) ||
        !std::isfinite(damping(i))) {
      throw std::invalid_argument("joint stops: joint " + std::to_string(i) +
                                  " needs finite stiffness and damping >= 0");
    }
  }
}

Vector JointStops::penetration(const Vector& q) const {
  Vector p = Vector::Zero(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (q(i) > upper(i)) {
      p(i) = q(i) - upper(i);
    } else if (q(i) < lower(i)) {
      p(i) = q(i) - lower(i);
    }
  }
  return p;
}

Vector JointStops::torque(const Vector& q, const Vector& v) const {
  Vector tau = Vector::Zero(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (q(i) > upper(i)) {
      // Only outwards (<= 0): leaving the stop fast, the damping would otherwise pull it back in.
      tau(i) = std::min(0.0, -stiffness(i) * (q(i) - upper(i)) - damping(i) * v(i));
    } else if (q(i) < lower(i)) {
      tau(i) = std::max(0.0, -stiffness(i) * (q(i) - lower(i)) - damping(i) * v(i));
    }
  }
  return tau;
}

}  // namespace pera::plant
