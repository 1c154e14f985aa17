// A rigid-body model of a serial chain of revolute joints on a fixed base: M(q) by the
// composite-rigid-body method, V(q) and dV/dq(q) from the link COMs. Plain Eigen parameters
// (pera_urdf builds them from a URDF), written once over the scalar type so that the
// port-Hamiltonian tools get exact derivatives of M through AutoDiff.
//
// Frames: body i is the child frame of joint i. At q = 0 its pose in body i-1 (the base for
// i = 0) is `joint_origin`; at q it is joint_origin * Rot(axis, q_i), axis in body i's frame.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pera/model/robot_model.hpp"

namespace pera::model {

struct RigidBody {
  Eigen::Matrix3d joint_rotation = Eigen::Matrix3d::Identity();  ///< of joint_origin
  Eigen::Vector3d joint_translation = Eigen::Vector3d::Zero();   ///< of joint_origin [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();               ///< unit, body frame
  double mass = 0.0;                                             ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();                 ///< body frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, body axes [kg m^2]
};

/// Per-joint limits, in q order; empty vectors: none. Not used by the dynamics: they are the
/// robot's operating box (for validation, joint stops and torque certificates).
struct JointLimits {
  Vector lower;   ///< [rad]
  Vector upper;   ///< [rad]
  Vector effort;  ///< [N m]
};

struct RigidChainParameters {
  std::string name = "chain";
  std::vector<RigidBody> bodies;  ///< base to tip
  JointLimits limits;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -kStandardGravity);  ///< base frame [m/s^2]
};

class RigidChainModel final : public RobotModelBase<RigidChainModel> {
 public:
  /// Throws std::invalid_argument for no bodies or more than kMaxDof, a non-unit axis, a
  /// non-positive mass, a non-symmetric or non-positive-definite inertia, non-finite values.
  explicit RigidChainModel(RigidChainParameters parameters);

  int dof() const override { return static_cast<int>(p_.bodies.size()); }
  std::string name() const override { return p_.name; }
  double potential_energy(const Vector& q) const override;
  /// Any partial derivative (order >= 1) of a body's COM c_b with respect to joints j_1..j_r
  /// (all <= b) is a nested cross product of unit joint axes applied to a_m x (c_b - o_m), m the
  /// most distal of those joints (differentiating by a joint proximal to m turns part of the
  /// expression rigidly, by m or beyond replaces the innermost term:
  /// docs/torque_certificate.md). So it is at most rho_bm, the largest distance from joint m's
  /// axis to c_b, and |d^r V| <= |g| sum_{b >= m} m_b rho_bm. rho_bm is bounded by the triangle
  /// inequality over the fixed offsets: |axis_m x com_m| for b = m, else
  /// |axis_m x t_m+1| + |t_m+2| + ... + |t_b| + |com_b| (t the joint translations; the first term
  /// is exact since t_m+1 turns with joint m's axis). 0 when a joint differentiated is one of
  /// the leading joints that turn about gravity's direction exactly (V does not depend on them).
  double potential_derivative_bound(std::span<const int> joints) const override;
  /// Ball arithmetic over the chain, in each body's own frame (docs/torque_certificate.md,
  /// "The enclosure"): W_i = sum_{k >= i} m_k (c_k - o_i) from the tip in, and gravity G_i from
  /// the base out, each a centre and a radius, so that dV/dq_i = -G_i . (a_i x W_i) depends on
  /// two balls of independent joints. A joint turning by up to r moves a vector v by at most
  /// 2 sin(min(r, pi) / 2) |v perpendicular to its axis| (the chord), and a constant rotation
  /// keeps a ball a ball: no wrapping. Exact where the torque cannot change (a vertical base
  /// axis: value 0, spread only the round-off allowance).
  bool potential_gradient_enclosure(const Vector& centre, const Vector& half_width, Vector& value,
                                    Vector& spread) const noexcept override;
  /// Recursive Newton-Euler in the base frame: a forward pass carries each body's angular
  /// velocity and acceleration and its joint origin's linear acceleration out from the base
  /// (which accelerates at -g when gravity is included: the weights as inertial forces), a
  /// backward pass sums the bodies' inertial forces and moments in from the tip and projects the
  /// moment about each joint origin on its axis. O(n), plain doubles, on the stack; always true.
  bool fast_inverse_dynamics(const Vector& q, const Vector& v, const Vector& a, WithGravity gravity,
                             Vector& torque) const noexcept override;
  /// One kinematics pass for both: M by the composite-rigid-body method (mass_matrix_impl's,
  /// on doubles) and the bias by Newton-Euler with zero acceleration and gravity. Always true.
  bool fast_mass_matrix_and_bias(const Vector& q, const Vector& v, Matrix& mass_matrix,
                                 Vector& bias) const noexcept override;
  const RigidChainParameters& parameters() const { return p_; }

  /// Where the bodies are at q: rotation (body axes in the base frame), joint origin and world
  /// joint axis per body, in the base frame.
  template <typename Scalar>
  struct Kinematics {
    using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
    using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
    std::array<Mat3, kMaxDof> rotation;
    std::array<Vec3, kMaxDof> origin;  ///< joint origin [m]
    std::array<Vec3, kMaxDof> axis;    ///< unit joint axis
    std::array<Vec3, kMaxDof> com;     ///< body COM [m]
  };

  template <typename Scalar>
  Kinematics<Scalar> kinematics(const VectorX<Scalar>& q) const {
    using std::cos;
    using std::sin;
    using Mat3 = typename Kinematics<Scalar>::Mat3;
    using Vec3 = typename Kinematics<Scalar>::Vec3;
    // Products with the constant (double) frames are mixed-scalar: on AutoDiff they scale the
    // derivatives instead of applying the product rule, which is most of the cost saved.
    Kinematics<Scalar> k;
    Mat3 r = Mat3::Identity();
    Vec3 o = Vec3::Zero();
    for (std::size_t i = 0; i < p_.bodies.size(); ++i) {
      const RigidBody& b = p_.bodies[i];
      const Frame& f = frames_[i];
      o = o + r * b.joint_translation;
      if (!f.identity_rotation) r = (r * b.joint_rotation).eval();
      const Scalar s = sin(q(static_cast<Eigen::Index>(i)));
      const Scalar c = cos(q(static_cast<Eigen::Index>(i)));
      if (f.coordinate_axis >= 0) {
        // Rotation about a frame axis turns the other two columns in their plane.
        const int a = (f.coordinate_axis + 1) % 3, bcol = (f.coordinate_axis + 2) % 3;
        const Scalar ss = f.axis_sign * s;
        const Vec3 ca = r.col(a), cb = r.col(bcol);
        r.col(a) = c * ca + ss * cb;
        r.col(bcol) = c * cb - ss * ca;
      } else {
        // Rodrigues: r Rot(a, q) = r + sin q (r [a]x) + (1 - cos q) (r [a]x^2).
        const Mat3 rk = r * f.skew;
        const Mat3 rkk = r * f.skew2;
        r = r + s * rk + (Scalar(1.0) - c) * rkk;
      }
      k.rotation[i] = r;
      k.origin[i] = o;
      k.axis[i] = r * b.axis;
      k.com[i] = o + r * b.com;
    }
    return k;
  }

  /// dV/dq_i = -g . (a_i x sum_{k >= i} m_k (c_k - o_i)): joint i turns every body beyond it.
  template <typename Scalar>
  VectorX<Scalar> potential_gradient_impl(const VectorX<Scalar>& q) const {
    using Vec3 = typename Kinematics<Scalar>::Vec3;
    const Kinematics<Scalar> k = kinematics(q);
    const int n = dof();
    VectorX<Scalar> g(n);
    Vec3 first_moment = Vec3::Zero();  // sum_{k >= i} m_k c_k
    double mass = 0.0;
    for (int i = n - 1; i >= 0; --i) {
      const auto u = static_cast<std::size_t>(i);
      first_moment = first_moment + p_.bodies[u].mass * k.com[u];
      mass += p_.bodies[u].mass;
      const Vec3 arm = k.axis[u].cross(Vec3(first_moment - mass * k.origin[u]));
      g(i) = -(p_.gravity.x() * arm.x() + p_.gravity.y() * arm.y() + p_.gravity.z() * arm.z());
    }
    return g;
  }

  /// Composite-rigid-body method: with every body beyond joint j rigidly attached, a unit rate of
  /// joint j gives that composite the momentum whose moment about joint i's axis is M_ij.
  template <typename Scalar>
  MatrixX<Scalar> mass_matrix_impl(const VectorX<Scalar>& q) const {
    return mass_matrix_of(kinematics(q));
  }

 private:
  template <typename Scalar>
  MatrixX<Scalar> mass_matrix_of(const Kinematics<Scalar>& k) const {
    using Mat3 = typename Kinematics<Scalar>::Mat3;
    using Vec3 = typename Kinematics<Scalar>::Vec3;
    const int n = dof();
    // Composite body j..n-1: mass, COM, inertia about that COM (base axes).
    std::array<double, kMaxDof> mc{};
    std::array<Vec3, kMaxDof> cc;
    std::array<Mat3, kMaxDof> ic;
    for (int j = n - 1; j >= 0; --j) {
      const auto u = static_cast<std::size_t>(j);
      const RigidBody& b = p_.bodies[u];
      const Mat3 own = rotated_inertia(k.rotation[u], b.inertia);
      if (j == n - 1) {
        mc[u] = b.mass;
        cc[u] = k.com[u];
        ic[u] = own;
        continue;
      }
      const double m_out = mc[u + 1];
      mc[u] = b.mass + m_out;
      cc[u] = (b.mass * k.com[u] + m_out * cc[u + 1]) / mc[u];
      ic[u] = own + shifted(b.mass, Vec3(k.com[u] - cc[u])) + ic[u + 1] +
              shifted(m_out, Vec3(cc[u + 1] - cc[u]));
    }
    MatrixX<Scalar> m(n, n);
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const Vec3 linear = mc[uj] * k.axis[uj].cross(cc[uj] - k.origin[uj]);
      const Vec3 angular = ic[uj] * k.axis[uj];  // about the composite's COM
      for (int i = 0; i <= j; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        m(i, j) = k.axis[ui].dot(angular + (cc[uj] - k.origin[ui]).cross(linear));
        m(j, i) = m(i, j);
      }
    }
    return m;
  }

  /// fast_inverse_dynamics's Newton-Euler passes at given kinematics.
  void inverse_dynamics_of(const Kinematics<double>& k, const Vector& v, const Vector& a,
                           WithGravity gravity, Vector& torque) const noexcept;

  // Per body, what kinematics() needs besides the parameters.
  struct Frame {
    bool identity_rotation = false;  ///< joint_rotation is exactly I: skip the product
    int coordinate_axis = -1;        ///< axis is +-e_k: k, else -1
    double axis_sign = 1.0;
    Eigen::Matrix3d skew, skew2;  ///< [a]x and [a]x^2
  };

  // R I R^T for a constant I, only the six distinct entries formed.
  template <typename Mat3>
  static Mat3 rotated_inertia(const Mat3& r, const Eigen::Matrix3d& inertia) {
    const Mat3 ri = r * inertia;
    Mat3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        out(i, j) = ri.row(i).dot(r.row(j));
        out(j, i) = out(i, j);
      }
    return out;
  }

  // Parallel-axis term: inertia of a point mass m at offset d.
  template <typename Vec3>
  static auto shifted(double m, const Vec3& d) {
    using Scalar = typename Vec3::Scalar;
    using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
    const Vec3 md = m * d;
    const Scalar md2 = md.dot(d);
    Mat3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        out(i, j) = -md(i) * d(j);
        out(j, i) = out(i, j);
      }
    for (int i = 0; i < 3; ++i) out(i, i) += md2;
    return out;
  }

  RigidChainParameters p_;
  std::vector<Frame> frames_;
  /// potential_derivative_bound by the most distal joint m differentiated.
  std::array<double, kMaxDof> derivative_bound_{};
  /// How many leading joints turn about gravity's direction (exactly, in every configuration).
  int gravity_free_joints_ = 0;
};

}  // namespace pera::model
