// The position of a robot's tool frame as a function of its joint angles, and the exact 3 x n
// Jacobian of it (AutoDiff): what inverse kinematics of a Cartesian path needs
// (cartesian_circle_trajectory.hpp). Two kinds of arm:
//  - PaperToolKinematics: the paper's PERA, whose tip is (docs/pera_models.md)
//      R1 = Ry(q1), R2 = R1 Rz(q2), R3 = R2 Ry(q3), tip = R2 (0, 0, -L1) + R3 (0, 0, -L2);
//  - ChainToolKinematics: a serial chain of revolute joints (a URDF robot:
//  urdf_tool_kinematics.hpp),
//    a point fixed in one of its bodies.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "pera/model/types.hpp"

namespace pera::model {

using PositionJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof>;

class ToolKinematics {
 public:
  virtual ~ToolKinematics() = default;
  virtual int dof() const = 0;
  /// The tool frame's origin in the robot's base frame [m].
  virtual Eigen::Vector3d position(const Vector& q) const = 0;
  /// d position / d q [m/rad], exact.
  virtual PositionJacobian jacobian(const Vector& q) const = 0;
};

/// ToolKinematics from one template `Eigen::Matrix<S, 3, 1> Derived::position_impl(const
/// VectorX<S>&) const`, evaluated on doubles and on AutoDiff scalars.
template <typename Derived>
class ToolKinematicsBase : public ToolKinematics {
 public:
  Eigen::Vector3d position(const Vector& q) const final { return derived().position_impl(q); }
  PositionJacobian jacobian(const Vector& q) const final {
    const Eigen::Matrix<AutoDiff, 3, 1> p = derived().position_impl(seed_autodiff(q));
    PositionJacobian j(3, q.size());
    for (int r = 0; r < 3; ++r) {
      for (Eigen::Index c = 0; c < q.size(); ++c) j(r, c) = p(r).derivatives()(c);
    }
    return j;
  }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

/// The paper's PERA: upper arm L1, forearm L2 [m], the arm hanging along -z at q = 0.
class PaperToolKinematics final : public ToolKinematicsBase<PaperToolKinematics> {
 public:
  PaperToolKinematics(double upper_arm, double forearm) : l1_(upper_arm), l2_(forearm) {}
  int dof() const override { return 3; }

  template <typename S>
  Eigen::Matrix<S, 3, 1> position_impl(const VectorX<S>& q) const {
    using std::cos;
    using std::sin;
    const S s1 = sin(q(0)), c1 = cos(q(0)), s2 = sin(q(1)), c2 = cos(q(1));
    const S s3 = sin(q(2)), c3 = cos(q(2));
    // Forearm in the upper arm's frame R2: Ry(q3) (0, 0, -L2) = (-L2 s3, 0, -L2 c3); then
    // Rz(q2) turns it about the upper arm's axis, and Ry(q1) turns both.
    const S fx = -l2_ * s3 * c2, fy = -l2_ * s3 * s2, fz = -l1_ - l2_ * c3;
    Eigen::Matrix<S, 3, 1> p;
    p << c1 * fx + s1 * fz, fy, -s1 * fx + c1 * fz;
    return p;
  }

 private:
  double l1_, l2_;
};

/// One revolute joint of a chain: its frame's pose in the previous body's frame at q = 0 and
/// its axis in its own frame (as model::RigidBody).
struct ChainJoint {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit
};

/// A point fixed in body `joints.size() - 1` of a chain whose first `dof` joints move (the
/// tool on an inner body: the joints beyond it do not move it).
class ChainToolKinematics final : public ToolKinematicsBase<ChainToolKinematics> {
 public:
  /// joints: base to the tool's body; dof >= joints.size(); tool: in the last joint's frame.
  /// Throws std::invalid_argument for no joints, more than dof, or non-unit axes.
  ChainToolKinematics(std::vector<ChainJoint> joints, int dof, const Eigen::Vector3d& tool);
  int dof() const override { return dof_; }

  template <typename S>
  Eigen::Matrix<S, 3, 1> position_impl(const VectorX<S>& q) const {
    using std::cos;
    using std::sin;
    using Mat3 = Eigen::Matrix<S, 3, 3>;
    using Vec3 = Eigen::Matrix<S, 3, 1>;
    Mat3 r = Mat3::Identity();
    Vec3 o = Vec3::Zero();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const ChainJoint& j = joints_[i];
      o = o + r * j.translation.cast<S>();
      r = (r * j.rotation.cast<S>()).eval();
      // Rodrigues: Rot(a, q) = I + sin q [a]x + (1 - cos q) [a]x^2.
      Eigen::Matrix3d k;
      k << 0.0, -j.axis.z(), j.axis.y(), j.axis.z(), 0.0, -j.axis.x(), -j.axis.y(), j.axis.x(), 0.0;
      const S s = sin(q(static_cast<Eigen::Index>(i))), c = cos(q(static_cast<Eigen::Index>(i)));
      const Mat3 rk = r * k.cast<S>();
      const Mat3 rkk = r * (k * k).cast<S>();
      r = (r + s * rk + (S(1.0) - c) * rkk).eval();
    }
    return o + r * tool_.cast<S>();
  }

 private:
  std::vector<ChainJoint> joints_;
  int dof_;
  Eigen::Vector3d tool_;
};

}  // namespace pera::model
