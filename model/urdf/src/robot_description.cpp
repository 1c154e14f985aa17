#include "pera/urdf/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>

namespace pera::urdf {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& source, const std::string& message) {
  throw DescriptionError(source + ": " + message);
}

// urdfdom reports why a file does not parse through console_bridge (to stderr), and returns
// null. This handler keeps the first error so that our exception can say it in its one line.
// console_bridge's handler is process-global, hence the mutex around every parse.
class FirstErrorHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }
  std::string first_error;
};

::urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& source) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  FirstErrorHandler handler;
  console_bridge::useOutputHandler(&handler);
  ::urdf::ModelInterfaceSharedPtr model;
  try {
    model = ::urdf::parseURDFFile(source);
  } catch (const std::exception& e) {
    handler.first_error = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string why = handler.first_error.empty() ? "not a valid URDF" : handler.first_error;
    for (char& c : why) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    fail(source, "cannot parse the URDF: " + why);
  }
  return model;
}

Eigen::Isometry3d to_isometry(const ::urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

std::string resolve_mesh_path(const std::string& source, const std::string& filename) {
  std::string name = filename;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  if (name.find("://") != std::string::npos) {
    fail(source, "mesh '" + filename + "': only file paths (relative to the URDF) are supported");
  }
  fs::path p(name);
  if (p.is_relative()) p = fs::path(source).parent_path() / p;
  return fs::absolute(p).lexically_normal().string();
}

Geometry make_geometry(const std::string& source, const std::string& link,
                       const ::urdf::Geometry* g, const ::urdf::Pose& origin) {
  if (g == nullptr) fail(source, "link '" + link + "': a visual or collision has no geometry");
  Geometry out;
  out.origin = to_isometry(origin);
  switch (g->type) {
    case ::urdf::Geometry::MESH: {
      const auto* m = static_cast<const ::urdf::Mesh*>(g);
      out.shape = Shape::kMesh;
      out.mesh_file = resolve_mesh_path(source, m->filename);
      out.scale = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
      // Checked here, read by load_meshes: a description that parses has every file it needs.
      if (!fs::is_regular_file(out.mesh_file))
        fail(source, "mesh file not found: " + out.mesh_file);
      break;
    }
    case ::urdf::Geometry::BOX: {
      const auto* b = static_cast<const ::urdf::Box*>(g);
      out.shape = Shape::kBox;
      out.box_size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      break;
    }
    case ::urdf::Geometry::CYLINDER: {
      const auto* c = static_cast<const ::urdf::Cylinder*>(g);
      out.shape = Shape::kCylinder;
      out.radius = c->radius;
      out.length = c->length;
      break;
    }
    case ::urdf::Geometry::SPHERE:
      out.shape = Shape::kSphere;
      out.radius = static_cast<const ::urdf::Sphere*>(g)->radius;
      break;
  }
  return out;
}

Inertial make_inertial(const std::string& source, const std::string& link,
                       const ::urdf::Inertial& in) {
  Inertial out;
  out.mass = in.mass;
  const Eigen::Isometry3d frame = to_isometry(in.origin);
  out.com = frame.translation();
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  // URDF gives the tensor in the inertial frame; the description keeps link-frame axes.
  out.inertia = frame.linear() * i * frame.linear().transpose();
  if (!(out.mass > 0.0) || !std::isfinite(out.mass)) {
    fail(source,
         "link '" + link + "': mass must be positive (not " + std::to_string(in.mass) + ")");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  // Principal moments of a real body are positive and obey the triangle inequality; the
  // relative slack allows for round-off in a generated file.
  if (!(p(0) > 0.0) || p(0) + p(1) < p(2) * (1.0 - 1e-9)) {
    fail(source, "link '" + link + "': inertia tensor is not physical (principal moments " +
                     std::to_string(p(0)) + ", " + std::to_string(p(1)) + ", " +
                     std::to_string(p(2)) + ")");
  }
  return out;
}

const char* joint_type_name(int type) {
  switch (type) {
    case ::urdf::Joint::PRISMATIC:
      return "prismatic";
    case ::urdf::Joint::FLOATING:
      return "floating";
    case ::urdf::Joint::PLANAR:
      return "planar";
    default:
      return "unknown";
  }
}

}  // namespace

RobotDescription RobotDescription::load(const std::string& urdf_path) {
  const std::string& source = urdf_path;
  if (!fs::is_regular_file(urdf_path)) fail(source, "URDF file not found");
  const ::urdf::ModelInterfaceSharedPtr model = parse_urdf(source);

  RobotDescription d;
  d.name_ = model->getName();
  d.source_ = fs::absolute(urdf_path).lexically_normal().string();

  // Links and joints in depth-first order from the root, so that a parent always comes first.
  std::vector<::urdf::LinkConstSharedPtr> stack{model->getRoot()};
  while (!stack.empty()) {
    const ::urdf::LinkConstSharedPtr ul = stack.back();
    stack.pop_back();
    Link link;
    link.name = ul->name;
    if (ul->inertial) link.inertial = make_inertial(source, ul->name, *ul->inertial);
    for (const auto& v : ul->visual_array) {
      Geometry g = make_geometry(source, ul->name, v->geometry.get(), v->origin);
      if (v->material) {
        const ::urdf::Color& c = v->material->color;
        g.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
      }
      link.visuals.push_back(std::move(g));
    }
    for (const auto& c : ul->collision_array) {
      link.collisions.push_back(make_geometry(source, ul->name, c->geometry.get(), c->origin));
    }
    const int link_index = static_cast<int>(d.links_.size());
    if (ul->parent_joint) {
      const ::urdf::Joint& uj = *ul->parent_joint;
      Joint j;
      j.name = uj.name;
      j.parent_link = d.link_index(uj.parent_link_name);
      j.child_link = link_index;
      j.origin = to_isometry(uj.parent_to_joint_origin_transform);
      switch (uj.type) {
        case ::urdf::Joint::REVOLUTE:
          j.type = JointType::kRevolute;
          break;
        case ::urdf::Joint::CONTINUOUS:
          j.type = JointType::kContinuous;
          break;
        case ::urdf::Joint::FIXED:
          j.type = JointType::kFixed;
          break;
        default:
          fail(source,
               "joint '" + uj.name + "': type " + joint_type_name(uj.type) +
                   " is not supported (revolute, continuous and fixed are" +
                   (uj.type == ::urdf::Joint::FLOATING ? "; the arm needs a fixed base)" : ")"));
      }
      if (uj.mimic) fail(source, "joint '" + uj.name + "': mimic joints are not supported");
      if (j.type != JointType::kFixed) {
        const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
        if (!(axis.norm() > 0.0)) fail(source, "joint '" + uj.name + "': axis is zero");
        j.axis = axis.normalized();
        j.effort_limit = std::numeric_limits<double>::infinity();
        j.velocity_limit = std::numeric_limits<double>::infinity();
        if (uj.limits) {
          j.effort_limit = uj.limits->effort;
          j.velocity_limit = uj.limits->velocity;
          if (j.type == JointType::kRevolute) {
            j.lower = uj.limits->lower;
            j.upper = uj.limits->upper;
            if (!(j.lower <= j.upper)) {
              fail(source, "joint '" + uj.name + "': lower limit " + std::to_string(j.lower) +
                               " is not below the upper limit " + std::to_string(j.upper));
            }
          }
        }
        if (!(j.effort_limit > 0.0)) {
          fail(source, "joint '" + uj.name + "': effort limit must be positive (not " +
                           std::to_string(j.effort_limit) + ")");
        }
        if (uj.dynamics) {
          j.damping = uj.dynamics->damping;
          j.friction = uj.dynamics->friction;
        }
      }
      d.links_.push_back(std::move(link));
      d.links_.back().parent_joint = static_cast<int>(d.joints_.size());
      d.joints_.push_back(std::move(j));
    } else {
      d.links_.push_back(std::move(link));
    }
    for (auto it = ul->child_links.rbegin(); it != ul->child_links.rend(); ++it) {
      stack.push_back(*it);
    }
  }

  // The moving joints must form one serial chain from the root: each one's nearest moving
  // ancestor is the one before it. Fixed joints may branch (tool frames, sensors).
  auto moving_ancestor = [&d](int link) {
    for (int j = d.links_[static_cast<std::size_t>(link)].parent_joint; j >= 0;
         j = d.links_[static_cast<std::size_t>(d.joints_[static_cast<std::size_t>(j)].parent_link)]
                 .parent_joint) {
      if (d.joints_[static_cast<std::size_t>(j)].type != JointType::kFixed) return j;
    }
    return -1;
  };
  int previous = -1;
  for (std::size_t j = 0; j < d.joints_.size(); ++j) {
    Joint& joint = d.joints_[j];
    if (joint.type == JointType::kFixed) continue;
    if (moving_ancestor(joint.parent_link) != previous) {
      fail(source, "joint '" + joint.name +
                       "': the moving joints do not form a single serial chain from the root");
    }
    previous = static_cast<int>(j);
    joint.dof_index = static_cast<int>(d.moving_joints_.size());
    d.moving_joints_.push_back(static_cast<int>(j));
    const Link& child = d.links_[static_cast<std::size_t>(joint.child_link)];
    if (!child.inertial) {
      fail(source, "link '" + child.name + "' is moved by joint '" + joint.name +
                       "' but has no <inertial>");
    }
  }
  if (d.moving_joints_.empty()) fail(source, "the robot has no moving joints");
  if (d.dof() > kMaxDof) {
    fail(source, "the robot has " + std::to_string(d.dof()) + " moving joints, at most " +
                     std::to_string(kMaxDof) + " are supported");
  }
  return d;
}

int RobotDescription::link_index(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Vector RobotDescription::lower_limits() const {
  Vector limits(dof());
  for (int i = 0; i < dof(); ++i) {
    limits(i) =
        joints_[static_cast<std::size_t>(moving_joints_[static_cast<std::size_t>(i)])].lower;
  }
  return limits;
}

Vector RobotDescription::upper_limits() const {
  Vector limits(dof());
  for (int i = 0; i < dof(); ++i) {
    limits(i) =
        joints_[static_cast<std::size_t>(moving_joints_[static_cast<std::size_t>(i)])].upper;
  }
  return limits;
}

Vector RobotDescription::effort_limits() const {
  Vector limits(dof());
  for (int i = 0; i < dof(); ++i) {
    limits(i) =
        joints_[static_cast<std::size_t>(moving_joints_[static_cast<std::size_t>(i)])].effort_limit;
  }
  return limits;
}

std::vector<ChainBody> RobotDescription::chain_bodies() const {
  // Per link: the body it rides on (q index, -1 for the root's) and its pose in that body's
  // frame. Links come parent first, so one pass suffices.
  std::vector<int> body_of(links_.size(), -1);
  std::vector<Eigen::Isometry3d> in_body(links_.size(), Eigen::Isometry3d::Identity());
  std::vector<ChainBody> bodies(static_cast<std::size_t>(dof()));
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int j = links_[i].parent_joint;
    if (j < 0) continue;
    const Joint& joint = joints_[static_cast<std::size_t>(j)];
    const auto parent = static_cast<std::size_t>(joint.parent_link);
    if (joint.dof_index >= 0) {
      body_of[i] = joint.dof_index;
      ChainBody& b = bodies[static_cast<std::size_t>(joint.dof_index)];
      b.joint = j;
      b.joint_origin = in_body[parent] * joint.origin;
      b.axis = joint.axis;
    } else {
      body_of[i] = body_of[parent];
      in_body[i] = in_body[parent] * joint.origin;
    }
    if (body_of[i] >= 0)
      bodies[static_cast<std::size_t>(body_of[i])].links.push_back(static_cast<int>(i));
  }
  for (ChainBody& b : bodies) {
    Inertial& total = b.inertial;
    for (int l : b.links) {
      const auto& in = links_[static_cast<std::size_t>(l)].inertial;
      if (!in) continue;
      total.com =
          (total.mass * total.com + in->mass * (in_body[static_cast<std::size_t>(l)] * in->com)) /
          (total.mass + in->mass);
      total.mass += in->mass;
    }
    // Parallel-axis theorem: each link's tensor, rotated into body axes, moved to the common COM.
    for (int l : b.links) {
      const auto& in = links_[static_cast<std::size_t>(l)].inertial;
      if (!in) continue;
      const Eigen::Isometry3d& t = in_body[static_cast<std::size_t>(l)];
      const Eigen::Vector3d d = t * in->com - total.com;
      total.inertia +=
          t.linear() * in->inertia * t.linear().transpose() +
          in->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
  }
  return bodies;
}

std::vector<Eigen::Isometry3d> RobotDescription::link_poses(const Vector& q) const {
  if (q.size() != dof()) {
    throw std::invalid_argument("link poses: q has " + std::to_string(q.size()) +
                                " entries, expected " + std::to_string(dof()));
  }
  // Links come parent first (depth-first order), so one pass suffices.
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int j = links_[i].parent_joint;
    if (j < 0) continue;
    const Joint& joint = joints_[static_cast<std::size_t>(j)];
    Eigen::Isometry3d t = poses[static_cast<std::size_t>(joint.parent_link)] * joint.origin;
    if (joint.dof_index >= 0) t.rotate(Eigen::AngleAxisd(q(joint.dof_index), joint.axis));
    poses[i] = t;
  }
  return poses;
}

}  // namespace pera::urdf
