// Rigid chains of primitive solids for the inverse-dynamics tests and the feedforward
// benchmarks: a planar double pendulum (with a textbook closed form) and a 6-DoF arm.
#pragma once

#include <Eigen/Geometry>
#include <numbers>

#include "pera/model/rigid_chain_model.hpp"

namespace pera::model::testing {

// Inertia about the COM of a solid box (edges along the body axes) and a solid cylinder (axis
// along body z).
inline Eigen::Matrix3d box_inertia(double m, double x, double y, double z) {
  return Eigen::Vector3d(m * (y * y + z * z) / 12.0, m * (x * x + z * z) / 12.0,
                         m * (x * x + y * y) / 12.0)
      .asDiagonal();
}
inline Eigen::Matrix3d cylinder_inertia(double m, double r, double h) {
  const double side = m * (3.0 * r * r + h * h) / 12.0;
  return Eigen::Vector3d(side, side, 0.5 * m * r * r).asDiagonal();
}

// Planar double pendulum in the x-z plane, both axes +y: two boxes of length l along body x,
// COMs at lc along x (its closed form: rigid_chain_inverse_dynamics_test.cpp).
struct Pendulum {
  double m1 = 1.3, l1 = 0.5, lc1 = 0.22, m2 = 0.7, l2 = 0.4, lc2 = 0.2, w = 0.04;
  double i1() const { return box_inertia(m1, l1, w, w)(1, 1); }
  double i2() const { return box_inertia(m2, l2, w, w)(1, 1); }
  RigidChainModel model() const {
    RigidChainParameters p;
    p.name = "double_pendulum";
    RigidBody b1;
    b1.axis = Eigen::Vector3d::UnitY();
    b1.mass = m1;
    b1.com = Eigen::Vector3d(lc1, 0, 0);
    b1.inertia = box_inertia(m1, l1, w, w);
    RigidBody b2 = b1;
    b2.joint_translation = Eigen::Vector3d(l1, 0, 0);
    b2.mass = m2;
    b2.com = Eigen::Vector3d(lc2, 0, 0);
    b2.inertia = box_inertia(m2, l2, w, w);
    p.bodies = {b1, b2};
    return RigidChainModel(p);
  }
};

// A 6-DoF arm of boxes and cylinders with every kind of frame the model handles: joint frames
// turned and not, axes along +-e_k and along a general unit vector, COMs off the axes, and a
// body whose inertia axes are turned against its frame (a non-diagonal inertia).
inline RigidChainModel six_dof_chain() {
  RigidChainParameters p;
  p.name = "six_dof";
  auto body = [](Eigen::Vector3d translation, Eigen::Matrix3d rotation, Eigen::Vector3d axis,
                 double mass, Eigen::Vector3d com, Eigen::Matrix3d inertia) {
    RigidBody b;
    b.joint_translation = translation;
    b.joint_rotation = rotation;
    b.axis = axis.normalized();
    b.mass = mass;
    b.com = com;
    b.inertia = inertia;
    return b;
  };
  using Eigen::AngleAxisd;
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  const Matrix3d turned = AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.bodies = {
      body(Vector3d(0, 0, 0.1), Matrix3d::Identity(), Vector3d::UnitZ(), 4.0, Vector3d(0, 0, 0.08),
           cylinder_inertia(4.0, 0.06, 0.16)),
      body(Vector3d(0.05, 0, 0.12),
           AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()).toRotationMatrix(),
           -Vector3d::UnitZ(), 3.0, Vector3d(0.2, 0.01, 0), box_inertia(3.0, 0.4, 0.06, 0.05)),
      body(Vector3d(0.4, 0, 0), Matrix3d::Identity(), -Vector3d::UnitZ(), 2.0,
           Vector3d(0.15, 0, 0.02), box_inertia(2.0, 0.3, 0.05, 0.05)),
      body(Vector3d(0.3, 0, 0),
           AngleAxisd(-std::numbers::pi / 2, Vector3d::UnitY()).toRotationMatrix(),
           Vector3d::UnitX(), 1.0, Vector3d(0.02, 0.03, 0.05), cylinder_inertia(1.0, 0.04, 0.1)),
      body(Vector3d(0, 0.02, 0.1), turned, Vector3d(0.3, -0.5, 0.8), 0.8, Vector3d(0, 0, 0.04),
           turned * box_inertia(0.8, 0.05, 0.07, 0.09) * turned.transpose()),
      body(Vector3d(0, 0, 0.08), Matrix3d::Identity(), Vector3d::UnitZ(), 0.3,
           Vector3d(0.01, 0, 0.03), cylinder_inertia(0.3, 0.03, 0.04)),
  };
  return RigidChainModel(p);
}

}  // namespace pera::model::testing
