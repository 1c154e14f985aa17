#include "pera/plant/bullet_plant.hpp"

#include "engine_step.hpp"
#include "pera/urdf/robot_meshes.hpp"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pera::plant {

static_assert(sizeof(btScalar) == sizeof(double), "the plant needs Bullet in double precision");

namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

// Rotation of Eigen's convention (columns: the frame's axes in its parent) as Bullet's
// quaternion of the same rotation.
btQuaternion to_bt(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// A Bullet link frame: origin at the body's COM, axes along its principal axes (setupRevolute
// takes a diagonal inertia). Pose in the body frame and the principal moments.
struct PrincipalFrame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

PrincipalFrame principal_frame(const urdf::Inertial& in) {
  PrincipalFrame f;
  f.com = in.com;
  const Eigen::Matrix3d& i = in.inertia;
  if (i(0, 1) == 0.0 && i(0, 2) == 0.0 && i(1, 2) == 0.0) {
    // Already principal: keep the body's axes (no needless rotation of frames).
    f.moments = i.diagonal();
    return f;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i);
  f.rotation = eig.eigenvectors();
  if (f.rotation.determinant() < 0.0) f.rotation.col(2) = -f.rotation.col(2);  // right-handed
  f.moments = eig.eigenvalues();
  return f;
}

}  // namespace

struct BulletPlant::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btConvexHullShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<PrincipalFrame> frames;  // per link, for energy
  btAlignedObjectArray<btQuaternion> scratch_rotations;
  btAlignedObjectArray<btVector3> scratch_origins;

  ~Bullet() {
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (body) world.removeMultiBody(body.get());
  }
};

BulletPlant::BulletPlant(const urdf::RobotDescription& description,
                         const BulletPlantOptions& options)
    : options_(options), n_(description.dof()), bullet_(std::make_unique<Bullet>()) {
  if (!(options_.physics_step > 0.0) || !std::isfinite(options_.physics_step)) {
    throw std::invalid_argument("bullet plant: physics step must be positive");
  }
  if (!options_.gravity.allFinite()) throw std::invalid_argument("bullet plant: gravity");
  effort_limits_ = description.effort_limits();
  if (options_.effort_limits.size() > 0) {
    if (options_.effort_limits.size() != n_) {
      throw std::invalid_argument("bullet plant: effort limits must have " + std::to_string(n_) +
                                  " entries");
    }
    for (int i = 0; i < n_; ++i) {
      if (!(options_.effort_limits(i) > 0.0) || options_.effort_limits(i) > effort_limits_(i)) {
        throw std::invalid_argument("bullet plant: effort limit " + std::to_string(i) + " (" +
                                    std::to_string(options_.effort_limits(i)) +
                                    " N m) must be positive and at most the URDF's " +
                                    std::to_string(effort_limits_(i)) + " N m");
      }
    }
    effort_limits_ = options_.effort_limits;
  }
  options_.friction.validate(n_);
  if (options_.joint_limits) {
    stops_ = options_.joint_stops
                 ? *options_.joint_stops
                 : JointStops::from_description(description, options_.physics_step);
    stops_->validate(n_);
  }

  const std::vector<urdf::ChainBody> bodies = description.chain_bodies();
  Bullet& b = *bullet_;
  const BulletNonPhysicalSettings& np = options_.non_physical;
  // Fixed base: its mass and inertia do not enter the dynamics. The base frame is the URDF root
  // link's frame, placed at the world origin.
  b.body =
      std::make_unique<btMultiBody>(n_, 1.0, btVector3(1, 1, 1), /*fixedBase=*/true, np.can_sleep);
  b.body->setBaseWorldTransform(btTransform::getIdentity());
  PrincipalFrame parent;  // the base: identity frame at the root link's origin
  for (int i = 0; i < n_; ++i) {
    const urdf::ChainBody& cb = bodies[static_cast<std::size_t>(i)];
    const PrincipalFrame f = principal_frame(cb.inertial);
    // Link i's frame L_i = B_i (f.rotation, f.com); B_i = B_{i-1} joint_origin Rot(axis, q).
    // At q = 0, L_{i-1} -> L_i rotates by P^T R_O F (P, F: parent and own principal axes);
    // Bullet wants the inverse (it rotates points from the parent frame into this one).
    const Eigen::Matrix3d r0 = parent.rotation.transpose() * cb.joint_origin.linear() * f.rotation;
    const Eigen::Vector3d pivot_from_parent_com =
        parent.rotation.transpose() * (cb.joint_origin.translation() - parent.com);
    const Eigen::Vector3d com_from_pivot = f.rotation.transpose() * f.com;
    const Eigen::Vector3d axis = f.rotation.transpose() * cb.axis;
    b.body->setupRevolute(i, cb.inertial.mass, to_bt(f.moments), i - 1,
                          to_bt(Eigen::Matrix3d(r0.transpose())), to_bt(axis),
                          to_bt(pivot_from_parent_com), to_bt(com_from_pivot),
                          /*disableParentCollision=*/true);
    b.frames.push_back(f);
    parent = f;
  }
  b.body->finalizeMultiDof();
  b.body->setLinearDamping(np.link_damping);
  b.body->setAngularDamping(np.link_damping);
  b.body->setMaxCoordinateVelocity(np.max_coordinate_velocity);
  b.body->setCanSleep(np.can_sleep);
  b.body->setUseGyroTerm(true);
  b.body->useRK4Integration(options_.integrator == BulletIntegrator::kRk4);
  b.body->setHasSelfCollision(false);
  b.world.setGravity(to_bt(options_.gravity));
  b.world.addMultiBody(b.body.get());

  if (options_.collision_shapes) {
    // The colliders need the triangles, which a parsed description does not carry yet.
    const urdf::RobotDescription meshed =
        description.meshes_loaded() ? description : urdf::load_meshes(description);
    // One convex hull per body (root link's included) from the collision meshes of its links,
    // in the Bullet link frame. Margin 1 mm instead of Bullet's 4 cm, which would inflate the
    // PERA's 5 cm links to twice their size.
    auto make_collider = [&](int link_index, const std::vector<int>& links,
                             const Eigen::Isometry3d& body_to_link_frame,
                             const std::vector<Eigen::Isometry3d>& in_body) {
      auto shape = std::make_unique<btConvexHullShape>();
      for (std::size_t k = 0; k < links.size(); ++k) {
        for (const urdf::Geometry& g :
             meshed.links()[static_cast<std::size_t>(links[k])].collisions) {
          for (const Eigen::Vector3f& v : g.mesh.vertices) {
            shape->addPoint(to_bt(body_to_link_frame * (in_body[k] * v.cast<double>())), false);
          }
        }
      }
      if (shape->getNumPoints() == 0) return;
      shape->recalcLocalAabb();
      shape->optimizeConvexHull();
      shape->setMargin(1e-3);
      auto collider = std::make_unique<btMultiBodyLinkCollider>(b.body.get(), link_index);
      collider->setCollisionShape(shape.get());
      if (np.can_sleep) {
        collider->setActivationState(ACTIVE_TAG);
      } else {
        collider->setActivationState(DISABLE_DEACTIVATION);
      }
      b.world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                                 btBroadphaseProxy::AllFilter);
      if (link_index < 0) {
        b.body->setBaseCollider(collider.get());
      } else {
        b.body->getLink(link_index).m_collider = collider.get();
      }
      b.shapes.push_back(std::move(shape));
      b.colliders.push_back(std::move(collider));
    };
    // Poses of the links relative to their body at q = 0 (fixed joints only inside a body).
    const auto poses = description.link_poses(Vector::Zero(n_));
    std::vector<int> root_links;
    for (std::size_t l = 0; l < description.links().size(); ++l) {
      bool on_body = false;
      for (const urdf::ChainBody& cb : bodies) {
        on_body = on_body || std::find(cb.links.begin(), cb.links.end(), static_cast<int>(l)) !=
                                 cb.links.end();
      }
      if (!on_body) root_links.push_back(static_cast<int>(l));
    }
    std::vector<Eigen::Isometry3d> root_in_body;
    for (int l : root_links) root_in_body.push_back(poses[static_cast<std::size_t>(l)]);
    make_collider(-1, root_links, Eigen::Isometry3d::Identity(), root_in_body);
    for (int i = 0; i < n_; ++i) {
      const urdf::ChainBody& cb = bodies[static_cast<std::size_t>(i)];
      const Eigen::Isometry3d body_pose = poses[static_cast<std::size_t>(cb.links.front())];
      std::vector<Eigen::Isometry3d> in_body;
      for (int l : cb.links)
        in_body.push_back(body_pose.inverse() * poses[static_cast<std::size_t>(l)]);
      const PrincipalFrame& f = b.frames[static_cast<std::size_t>(i)];
      Eigen::Isometry3d link_frame = Eigen::Isometry3d::Identity();
      link_frame.linear() = f.rotation;
      link_frame.translation() = f.com;
      make_collider(i, cb.links, link_frame.inverse(), in_body);
    }
  }
  reset(Vector::Zero(n_), Vector::Zero(n_));
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::reset(const Vector& q0, const Vector& v0) {
  if (q0.size() != n_ || v0.size() != n_ || !q0.allFinite() || !v0.allFinite()) {
    throw std::invalid_argument("bullet plant: initial state must have " + std::to_string(n_) +
                                " finite entries");
  }
  btMultiBody& body = *bullet_->body;
  for (int i = 0; i < n_; ++i) {
    body.setJointPos(i, q0(i));
    body.setJointVel(i, v0(i));
  }
  body.clearForcesAndTorques();
  body.wakeUp();
  body.forwardKinematics(bullet_->scratch_rotations, bullet_->scratch_origins);
  body.updateCollisionObjectWorldTransforms(bullet_->scratch_rotations, bullet_->scratch_origins);
  t_ = 0.0;
  steps_ = 0;
  clamped_steps_ = 0;
  contacts_.reset(n_);
  applied_ = Vector::Zero(n_);
  read_state();
}

int BulletPlant::substeps_for(double dt) const {
  return whole_physics_steps(dt, options_.physics_step, "bullet plant");
}

void BulletPlant::step(const Vector& u, double dt) {
  if (u.size() != n_) {
    throw std::invalid_argument("bullet plant: torque has " + std::to_string(u.size()) +
                                " entries, expected " + std::to_string(n_));
  }
  const int steps = substeps_for(dt);
  const double h = options_.physics_step;
  clamped_steps_ += clamp_torque(u, effort_limits_, applied_) ? 1 : 0;
  btMultiBody& body = *bullet_->body;
  const bool friction = options_.friction.active();
  contacts_.begin_step();
  for (int s = 0; s < steps; ++s) {
    // Bullet clears joint torques after every internal step: add them before each one.
    Vector tau = friction ? Vector(applied_ + options_.friction.torque(v_)) : applied_;
    if (stops_) {
      // Inside the limits the stop torque is exactly 0: the sum is bit-identical to none.
      tau += stops_->torque(q_, v_);
      contacts_.record(stops_->penetration(q_));
    }
    for (int i = 0; i < n_; ++i) body.addJointTorque(i, tau(i));
    // maxSubSteps = 0: exactly one internal step of h (the default arguments would run fixed
    // 1/60 s steps and drop the torques of calls that do not tick).
    const int taken = bullet_->world.stepSimulation(h, 0);
    if (taken != 1) {
      throw std::logic_error("bullet plant: Bullet ran " + std::to_string(taken) +
                             " internal steps instead of one");
    }
    ++steps_;
    read_state();
  }
  contacts_.end_step();
  t_ = static_cast<double>(steps_) * h;
}

void BulletPlant::read_state() {
  const btMultiBody& body = *bullet_->body;
  q_.resize(n_);
  v_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    q_(i) = body.getJointPos(i);
    v_(i) = body.getJointVel(i);
  }
}

double BulletPlant::energy() const {
  const btMultiBody& body = *bullet_->body;
  // Spatial velocities of the links (index 0: the base) in their own COM frames.
  std::vector<btVector3> omega(static_cast<std::size_t>(n_ + 1)),
      vel(static_cast<std::size_t>(n_ + 1));
  body.compTreeLinkVelocities(omega.data(), vel.data());
  const btVector3 g = to_bt(options_.gravity);
  double e = 0.0;
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i + 1);
    const double m = body.getLinkMass(i);
    const btVector3& inertia = body.getLinkInertia(i);
    e += 0.5 * m * vel[k].length2() + 0.5 * (inertia.x() * omega[k].x() * omega[k].x() +
                                             inertia.y() * omega[k].y() * omega[k].y() +
                                             inertia.z() * omega[k].z() * omega[k].z());
    e -= m * g.dot(body.localPosToWorld(i, btVector3(0, 0, 0)));
  }
  return e;
}

}  // namespace pera::plant
