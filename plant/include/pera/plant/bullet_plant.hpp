// The physical arm: a Bullet btMultiBody (double precision) built from a URDF robot description,
// on a fixed base, under gravity, with Bullet's non-physical defaults switched off
// (docs/bullet.md): no link damping, no coordinate-velocity clamp, no sleeping, gyroscopic term
// kept. step(u, dt) runs a whole number of fixed physics steps, each one exactly one internal
// Bullet step (stepSimulation(h, 0): never zero, never extra), with the actuator torques
// (clamped to the effort limits), the friction torques and the joint-stop torques (the URDF's
// position limits, see joint_stops.hpp) added before every one of them.
//
// Bullet's headers stay inside the implementation: this header needs Eigen only.
#pragma once

#include <memory>
#include <optional>

#include "pera/plant/joint_friction.hpp"
#include "pera/plant/joint_stops.hpp"
#include "pera/plant/plant.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::plant {

enum class BulletIntegrator {
  kSemiImplicitEuler,  ///< Bullet's default: first order
  kRk4,                ///< btMultiBody::useRK4Integration: fourth order, ~3x the cost
};

/// Bullet's defaults that are not rigid-body physics. The plant's values are the physical ones;
/// they are options only so that tests can show that they matter.
struct BulletNonPhysicalSettings {
  double link_damping = 0.0;             ///< linear and angular; Bullet's default 0.04
  double max_coordinate_velocity = 1e9;  ///< [rad/s]; Bullet's default 100
  bool can_sleep = false;                ///< Bullet's default true
};

struct BulletPlantOptions {
  double physics_step = 1e-3;  ///< [s]; step(u, dt) needs dt to be a whole number of these
  BulletIntegrator integrator = BulletIntegrator::kRk4;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< root-link frame [m/s^2]
  /// Per-joint |u| bound [N m]; empty: the description's effort limits. Must not exceed them.
  Vector effort_limits;
  JointFriction friction;  ///< off by default
  /// Enforce the URDF's joint position limits with end stops (JointStops). On by default.
  bool joint_limits = true;
  /// With joint_limits: these stops instead of JointStops::from_description(description,
  /// physics_step). Ignored without joint_limits.
  std::optional<JointStops> joint_stops;
  /// Convex-hull colliders from the collision meshes (one per body). Self-collision stays off:
  /// the links' meshes touch at the joints. Off by default.
  bool collision_shapes = false;
  BulletNonPhysicalSettings non_physical;
};

class BulletPlant final : public Plant {
 public:
  /// Throws std::invalid_argument for a non-positive physics step, effort limits above the
  /// description's (or of the wrong size), invalid friction or joint stops.
  BulletPlant(const urdf::RobotDescription& description, const BulletPlantOptions& options = {});
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  int dof() const override { return n_; }
  void reset(const Vector& q0, const Vector& v0) override;
  /// Throws std::invalid_argument unless dt is a whole number (>= 1) of physics steps.
  void step(const Vector& u, double dt) override;
  Vector measured_positions() const override { return q_; }
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  double time() const override { return t_; }
  LimitContacts limit_contacts() const override {
    return stops_ ? contacts_.contacts() : LimitContacts{};
  }

  /// Physics steps per step(u, dt).
  int substeps_for(double dt) const;
  /// Kinetic energy of Bullet's links (their own velocities) plus gravity potential [J].
  double energy() const;
  const Vector& effort_limits() const { return effort_limits_; }
  /// The actuator torque of the last step, after clamping [N m].
  const Vector& applied_torque() const { return applied_; }
  /// Steps at which some joint's command was clamped, since the last reset.
  long clamped_steps() const { return clamped_steps_; }
  const BulletPlantOptions& options() const { return options_; }
  /// The stops in force; empty with joint_limits off.
  const std::optional<JointStops>& joint_stops() const { return stops_; }

 private:
  struct Bullet;  // the Bullet world and multibody
  void read_state();

  BulletPlantOptions options_;
  int n_;
  Vector effort_limits_;
  std::optional<JointStops> stops_;
  LimitContactRecorder contacts_;
  std::unique_ptr<Bullet> bullet_;
  Vector q_, v_, applied_;
  double t_ = 0.0;
  long steps_ = 0;  ///< physics steps since reset; t = steps * h exactly
  long clamped_steps_ = 0;
};

}  // namespace pera::plant
