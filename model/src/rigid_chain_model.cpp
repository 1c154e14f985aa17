#include "pera/model/rigid_chain_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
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
  // The leading joints that never change gravity's direction in their body: each turns about
  // gravity's own direction, exactly (a vertical base axis, a SCARA's first joints). V does not
  // depend on their angles at all, so its derivatives by them are 0. An axis off the vertical by
  // round-off is not counted: its derivatives are small, not 0.
  Eigen::Vector3d down = p_.gravity;
  for (std::size_t u = 0; u < p_.bodies.size(); ++u) {
    const Eigen::Vector3d h = p_.bodies[u].joint_rotation.transpose() * down;
    // Exactly along the axis, decided without rounding: a coordinate axis and gravity with no
    // component across it (a general axis's cross product may round to 0 when it is not).
    const int a = frames_[u].coordinate_axis;
    if (a < 0 || h(a) == 0.0 || h((a + 1) % 3) != 0.0 || h((a + 2) % 3) != 0.0) break;
    down = h;
    ++gravity_free_joints_;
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

bool RigidChainModel::fast_inverse_dynamics(const Vector& q, const Vector& v, const Vector& a,
                                            WithGravity gravity, Vector& torque) const noexcept {
  inverse_dynamics_of(kinematics(q), v, a, gravity, torque);
  return true;
}

bool RigidChainModel::fast_mass_matrix_and_bias(const Vector& q, const Vector& v,
                                                Matrix& mass_matrix, Vector& bias) const noexcept {
  const Kinematics<double> k = kinematics(q);
  mass_matrix = mass_matrix_of(k);
  inverse_dynamics_of(k, v, Vector::Zero(dof()), WithGravity::kYes, bias);
  return true;
}

void RigidChainModel::inverse_dynamics_of(const Kinematics<double>& k, const Vector& v,
                                          const Vector& a, WithGravity gravity,
                                          Vector& torque) const noexcept {
  using Eigen::Vector3d;
  const int n = dof();
  // Forward pass, base to tip, all in base coordinates. Joint i turns body i about k.axis[i]
  // through k.origin[i], a point fixed in body i-1: so that origin moves with body i-1.
  std::array<Vector3d, kMaxDof> omega, omega_dot, force;
  Vector3d w = Vector3d::Zero(), w_dot = Vector3d::Zero();
  Vector3d origin_acc = gravity == WithGravity::kYes ? Vector3d(-p_.gravity) : Vector3d::Zero();
  Vector3d previous_origin = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const Vector3d r = k.origin[u] - previous_origin;
    origin_acc += w_dot.cross(r) + w.cross(w.cross(r));  // with body i-1's w, w_dot
    const Vector3d spin = k.axis[u] * v(i);
    w_dot += k.axis[u] * a(i) + w.cross(spin);
    w += spin;
    omega[u] = w;
    omega_dot[u] = w_dot;
    const Vector3d c = k.com[u] - k.origin[u];
    force[u] = p_.bodies[u].mass * (origin_acc + w_dot.cross(c) + w.cross(w.cross(c)));
    previous_origin = k.origin[u];
  }
  // Backward pass, tip to base: f the force and m the moment about joint i's origin that body
  // i-1 exerts on the bodies i..n-1 (what it takes to give them their accelerations).
  Vector3d f = Vector3d::Zero(), m = Vector3d::Zero();
  torque.resize(n);
  for (int i = n - 1; i >= 0; --i) {
    const auto u = static_cast<std::size_t>(i);
    if (i < n - 1) m += (k.origin[u + 1] - k.origin[u]).cross(f);  // move m to this origin
    // I w_dot + w x I w about the COM, with I = R I_body R^T applied as R (I_body (R^T x)).
    const Eigen::Matrix3d& rot = k.rotation[u];
    const Eigen::Matrix3d& inertia = p_.bodies[u].inertia;
    const Vector3d i_w = rot * (inertia * (rot.transpose() * omega[u]));
    const Vector3d i_w_dot = rot * (inertia * (rot.transpose() * omega_dot[u]));
    m += i_w_dot + omega[u].cross(i_w) + (k.com[u] - k.origin[u]).cross(force[u]);
    f += force[u];
    torque(i) = k.axis[u].dot(m);
  }
}

namespace {

// A joint turning by up to r (r >= 0) moves a vector v by at most chord(r) |v_perp|.
double chord(double r) { return 2.0 * std::sin(0.5 * std::min(r, std::numbers::pi)); }

double perpendicular_norm(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return (v - axis.dot(v) * axis).norm();
}

}  // namespace

bool RigidChainModel::potential_gradient_enclosure(const Vector& centre, const Vector& half_width,
                                                   Vector& value, Vector& spread) const noexcept {
  const int n = dof();
  if (centre.size() != n || half_width.size() != n) return false;
  value.resize(n);  // within kMaxDof: no allocation
  spread.resize(n);
  // W_i (body i's frame): centre w[i], radius wr[i]; the mass beyond joint i.
  std::array<Eigen::Vector3d, kMaxDof> w;
  std::array<double, kMaxDof> wr{};
  Eigen::Vector3d next = Eigen::Vector3d::Zero();  // J_{i+1} Rot(a_{i+1}, q_{i+1}) W_{i+1}
  double next_r = 0.0, beyond = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    const auto u = static_cast<std::size_t>(i);
    const RigidBody& b = p_.bodies[u];
    w[u] = b.mass * b.com + next;
    wr[u] = next_r;
    if (i + 1 < n) w[u] += beyond * p_.bodies[u + 1].joint_translation;
    beyond += b.mass;
    // Into body i-1's frame: turn by joint i (about its axis, by q_i +- r_i), then its origin.
    const Eigen::AngleAxisd turn(centre(i), b.axis);
    next_r = wr[u] + chord(std::abs(half_width(i))) * perpendicular_norm(w[u], b.axis);
    next = b.joint_rotation * (turn * w[u]);
  }
  // G_i = Rot(a_i, q_i)^T J_i^T G_{i-1}, from the base's gravity (exact) out.
  Eigen::Vector3d g = p_.gravity;
  double gr = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const RigidBody& b = p_.bodies[u];
    const Eigen::Vector3d h = b.joint_rotation.transpose() * g;
    gr += chord(std::abs(half_width(i))) * perpendicular_norm(h, b.axis);
    g = Eigen::AngleAxisd(-centre(i), b.axis) * h;
    // -G.(a x W) = -(G0 + e_g).(a x (W0 + e_w)): the centre's value, then the three cross
    // terms bounded by |e_w| |G0 x a| + |e_g| |a x W0| + |e_g| |e_w|.
    const Eigen::Vector3d aw = b.axis.cross(w[u]);
    value(i) = -g.dot(aw);
    const double terms = wr[u] * g.cross(b.axis).norm() + gr * aw.norm() + gr * wr[u];
    // Round-off of these few dozen operations a joint: far below 1e-12 of the largest product
    // they could form (thousands of ulps).
    // The sums W and G are formed from terms that may nearly cancel (a counterbalanced link):
    // the allowance also scales with derivative_bound_[i] = |g| sum m rho, their magnitudes.
    spread(i) = terms + 1e-12 * ((g.norm() + gr) * (w[u].norm() + wr[u]) + derivative_bound_[u]);
  }
  return std::isfinite(value.sum()) && std::isfinite(spread.sum());
}

double RigidChainModel::potential_derivative_bound(std::span<const int> joints) const {
  if (joints.empty()) return std::numeric_limits<double>::infinity();  // V itself: not needed
  const auto [lowest, highest] = std::minmax_element(joints.begin(), joints.end());
  const int m = *highest;
  if (*lowest < 0 || m >= dof()) throw std::out_of_range("rigid chain model: joint out of range");
  if (*lowest < gravity_free_joints_) return 0.0;
  return derivative_bound_[static_cast<std::size_t>(m)];
}

}  // namespace pera::model
