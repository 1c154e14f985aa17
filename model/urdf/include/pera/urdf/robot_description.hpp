// A robot as its URDF describes it (parsed with urdfdom): the kinematic tree, inertials, joint
// limits and dynamics, visual and collision geometry. The one source of truth for everything
// physical about a URDF robot: the Bullet plant, the rigid-body model (urdf_robot_model.hpp) and
// the renderer all read it.
//
// Parsing needs urdfdom only. The triangles of the geometry (mesh files through assimp,
// tessellated primitives) are loaded on demand by load_meshes() (robot_meshes.hpp, library
// pera_urdf_meshes), so that a user who wants the model alone never links assimp.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/model/types.hpp"

namespace pera::urdf {

/// A bad or unsupported robot description; what() is one line naming the file and the problem.
class DescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A triangle mesh in its link's frame (origin and scale of the URDF element applied), metres.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  ///< one per vertex
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside
};

enum class Shape { kMesh, kBox, kCylinder, kSphere };

/// A visual or collision element: its shape as the URDF gives it, and (after load_meshes) its
/// triangles.
struct Geometry {
  Shape shape = Shape::kMesh;
  std::string mesh_file;                                     ///< kMesh: absolute path
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();           ///< kMesh: per-axis scale
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();        ///< kBox: edge lengths [m]
  double radius = 0.0;                                       ///< kCylinder, kSphere [m]
  double length = 0.0;                                       ///< kCylinder, along z [m]
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< element frame in the link frame
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};              ///< URDF material colour, if any
  /// The triangles in the link frame (origin and scale applied); empty until load_meshes().
  TriangleMesh mesh;
};

struct Inertial {
  double mass = 0.0;                                  ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< in the link frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, link-frame axes [kg m^2]
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  int parent_joint = -1;  ///< index into joints(), -1 for the root
};

enum class JointType { kRevolute, kContinuous, kFixed };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< parent link frame -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< unit, in the joint frame
  double effort_limit = 0.0;             ///< [N m]; +inf for a continuous joint without <limit>
  double lower = -1e300, upper = 1e300;  ///< position limits [rad]
  double velocity_limit = 0.0;           ///< [rad/s]
  double damping = 0.0;                  ///< URDF <dynamics damping> [N m s/rad]
  double friction = 0.0;                 ///< URDF <dynamics friction> [N m]
  int dof_index = -1;                    ///< position in q for moving joints, -1 for fixed
};

/// A moving joint with the rigid body it moves: its child link and every link attached to that
/// one through fixed joints, their inertials lumped. What a multibody or a rigid-body model of
/// the chain needs, in q order.
struct ChainBody {
  int joint = -1;  ///< index into joints()
  /// Previous body's frame (the root link's for the first body) -> joint frame at q = 0, with
  /// the fixed joints in between folded in. The body's frame is the joint's child link frame.
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the body's frame
  Inertial inertial;       ///< all links of the body, about their common COM, body-frame axes
  std::vector<int> links;  ///< indices into links(), the joint's child link first
};

struct MassChanges;  // mass_changes.hpp

class RobotDescription {
 public:
  /// Parses the URDF (mesh paths relative to the URDF file; the files must exist, their
  /// triangles are read by load_meshes). Throws DescriptionError for: a missing or unparsable
  /// file, a missing mesh file, an unsupported joint type (prismatic, floating, planar), a
  /// moving link without inertial, a tree that is not a single serial chain of moving joints
  /// from a fixed root.
  /// Bounds on what load() reads, checked before the work they bound; raise them on purpose.
  struct Limits {
    std::size_t max_file_bytes = std::size_t{16} << 20;  ///< the URDF file
    std::size_t max_xml_depth = 256;                     ///< element nesting (the parser recurses)
    std::size_t max_links = 4096;
  };
  static RobotDescription load(const std::string& urdf_path, const Limits& limits);
  static RobotDescription load(const std::string& urdf_path) { return load(urdf_path, Limits{}); }

  /// True once load_meshes() filled in the triangles.
  bool meshes_loaded() const { return meshes_loaded_; }

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Indices into joints() of the moving joints, in q order (root to tip).
  const std::vector<int>& moving_joints() const { return moving_joints_; }
  int dof() const { return static_cast<int>(moving_joints_.size()); }
  int link_index(const std::string& name) const;  ///< -1 if none

  /// Effort limits of the moving joints, in q order [N m].
  Vector effort_limits() const;
  /// The moving bodies, in q order (see ChainBody).
  std::vector<ChainBody> chain_bodies() const;
  /// World pose of every link (index as links()) at joint angles q (q order).
  std::vector<Eigen::Isometry3d> link_poses(const Vector& q) const;
  /// Position limits of the moving joints, in q order [rad] (+-1e300 where there are none).
  Vector lower_limits() const;
  Vector upper_limits() const;

 private:
  friend RobotDescription load_meshes(RobotDescription description);
  friend RobotDescription with_mass_changes(RobotDescription description,
                                            const MassChanges& changes);
  /// One field of every moving joint, in q order.
  Vector moving_joint_values(double Joint::*field) const;

  std::string name_, source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> moving_joints_;
  bool meshes_loaded_ = false;
};

}  // namespace pera::urdf
