// The physical arm on a second engine: MuJoCo 2.2.2, the model compiled by MuJoCo's own URDF
// compiler from the same URDF file the Bullet plant reads (docs/engines.md). The URDF text is
// handed to MuJoCo through an in-memory virtual file system (no temporary file), with a
// <mujoco><compiler fusestatic="false" discardvisual="true" inertiafromgeom="false"/></mujoco>
// element so that every link stays a body with the inertial the file gives it; the <collision>
// elements are dropped unless collision_shapes asks for them.
//
// What it integrates is what the Bullet plant integrates: the rigid chain under gravity, with the
// actuator torques (clamped to the effort limits), the project's joint friction and joint-stop
// torques added as generalised forces (qfrc_applied) before every physics step, held over it.
// MuJoCo's own contacts, joint limits, friction loss and passive forces are disabled: a URDF's
// <limit> and <dynamics> mean nothing more here than they do to btMultiBody. The links' masses,
// COMs and inertias are then set from the description (so mass_scale and payload, which the
// scenario applies to the description, reach MuJoCo exactly as they reach Bullet) and
// mj_setConst recomputes what depends on them.
//
// MuJoCo's headers stay inside the implementation: this header needs Eigen only.
#pragma once

#include <memory>
#include <optional>

#include "pera/plant/joint_friction.hpp"
#include "pera/plant/joint_stops.hpp"
#include "pera/plant/plant.hpp"
#include "pera/urdf/robot_description.hpp"

namespace pera::plant {

enum class MuJoCoIntegrator {
  kSemiImplicitEuler,  ///< mjINT_EULER: velocity first, then position with the new velocity
  kRk4,                ///< mjINT_RK4: classical fourth order, the torque held over the step
};

struct MuJoCoPlantOptions {
  double physics_step = 1e-3;  ///< [s] (m->opt.timestep); dt must be a whole number of these
  MuJoCoIntegrator integrator = MuJoCoIntegrator::kRk4;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< root-link frame [m/s^2]
  /// Per-joint |u| bound [N m]; empty: the description's effort limits. Must not exceed them.
  Vector effort_limits;
  JointFriction friction;  ///< off by default
  /// Enforce the URDF's joint position limits with end stops (JointStops). On by default.
  bool joint_limits = true;
  /// With joint_limits: these stops instead of JointStops::from_description(description,
  /// physics_step). Ignored without joint_limits.
  std::optional<JointStops> joint_stops;
  /// Keep the URDF's <collision> elements as MuJoCo geoms (MuJoCo takes a mesh's convex hull),
  /// their mesh files read into the virtual file system. Contacts stay disabled: as in the
  /// Bullet plant there is no self-collision and nothing else in the world. Off by default.
  bool collision_shapes = false;
};

class MuJoCoPlant final : public Plant {
 public:
  /// Throws std::invalid_argument for a non-positive physics step, non-finite gravity, effort
  /// limits above the description's (or of the wrong size), invalid friction or joint stops;
  /// urdf::DescriptionError (one line: the file and MuJoCo's own message) for a URDF that
  /// MuJoCo's compiler refuses or compiles into another chain than the description's.
  MuJoCoPlant(const urdf::RobotDescription& description, const MuJoCoPlantOptions& options = {});
  ~MuJoCoPlant() override;
  MuJoCoPlant(const MuJoCoPlant&) = delete;
  MuJoCoPlant& operator=(const MuJoCoPlant&) = delete;

  int dof() const override { return n_; }
  void reset(const Vector& q0, const Vector& v0) override;
  /// Throws std::invalid_argument unless dt is a whole number (>= 1) of physics steps. A state
  /// MuJoCo finds non-finite (it would reset it silently) becomes NaN, which the runner reports
  /// as a divergence.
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
  const Vector& effort_limits() const { return effort_limits_; }
  /// The actuator torque of the last step, after clamping [N m].
  const Vector& applied_torque() const { return applied_; }
  /// Steps at which some joint's command was clamped, since the last reset.
  long clamped_steps() const { return clamped_steps_; }
  const MuJoCoPlantOptions& options() const { return options_; }
  /// The stops in force; empty with joint_limits off.
  const std::optional<JointStops>& joint_stops() const { return stops_; }
  /// Geoms in the compiled model: 0 unless collision_shapes.
  int geom_count() const;

 private:
  struct MuJoCo;  // the compiled mjModel, its mjData and the joint map
  void read_state();

  MuJoCoPlantOptions options_;
  int n_;
  Vector effort_limits_;
  std::optional<JointStops> stops_;
  LimitContactRecorder contacts_;
  std::unique_ptr<MuJoCo> mujoco_;
  Vector q_, v_, applied_, tau_;
  double t_ = 0.0;
  long steps_ = 0;  ///< physics steps since reset; t = steps * h exactly
  long clamped_steps_ = 0;
};

}  // namespace pera::plant
