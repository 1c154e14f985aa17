#include "pera/urdf/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>

#include "pera/common/bounded_file.hpp"
#include "urdf_text_checks.hpp"

namespace pera::urdf {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& source, const std::string& message) {
  throw DescriptionError(source + ": " + message);
}

// A number in a message: shortest round trip, "nan" and "inf" as such (std::to_string gives
// six decimals, which shows a tiny value as 0.000000).
std::string number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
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

std::string read_bounded(const std::string& source, std::size_t max_bytes) {
  std::string text;
  const common::BoundedRead read = common::read_bounded_file(source, max_bytes, text);
  if (read == common::BoundedRead::kCannotOpen) fail(source, "cannot open the URDF file");
  if (read == common::BoundedRead::kNotRegular) fail(source, "is not a regular file");
  if (read == common::BoundedRead::kTooLarge) {
    fail(source, "larger than " + std::to_string(max_bytes >> 20) +
                     " MB (RobotDescription::Limits::max_file_bytes)");
  }
  return text;
}

::urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& source,
                                           const RobotDescription::Limits& limits) {
  const std::string text = read_bounded(source, limits.max_file_bytes);
  if (const std::size_t depth = xml_depth(text); depth > limits.max_xml_depth) {
    fail(source, "XML elements nested " + std::to_string(depth) + " deep, more than " +
                     std::to_string(limits.max_xml_depth) +
                     " (RobotDescription::Limits::max_xml_depth)");
  }
  check_numeric_attributes(source, text);
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  FirstErrorHandler handler;
  console_bridge::useOutputHandler(&handler);
  ::urdf::ModelInterfaceSharedPtr model;
  try {
    model = ::urdf::parseURDF(text);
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

// urdfdom's links hold their children by shared_ptr: a file whose links form a cycle (a link
// with two parents) gives a tree that never frees itself. Whatever load() finds, the child
// lists are cleared when it is done with the model, which breaks any cycle.
struct TreeReleaser {
  ::urdf::ModelInterface& model;
  ~TreeReleaser() {
    for (auto& [name, link] : model.links_) {
      if (!link) continue;
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
};

// Each link has at most one parent joint and the joints form a tree from one root: checked on
// the joint list before any walk (a link with two parents makes the tree walk loop forever).
void check_link_tree(const std::string& source, const ::urdf::ModelInterface& model,
                     const RobotDescription::Limits& limits) {
  if (model.links_.size() > limits.max_links) {
    fail(source, "the robot has " + std::to_string(model.links_.size()) + " links, more than " +
                     std::to_string(limits.max_links) + " (RobotDescription::Limits::max_links)");
  }
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  for (const auto& [name, joint] : model.joints_) {
    if (!joint) continue;
    const auto [it, inserted] = parent_joint.emplace(joint->child_link_name, name);
    if (!inserted) {
      fail(source, "link '" + joint->child_link_name + "' has two parent joints ('" + it->second +
                       "' and '" + name + "'): a URDF is a tree");
    }
  }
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

bool is_inside(const fs::path& path, const fs::path& folder) {
  const auto rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

// package://NAME/rest (the ROS convention): NAME is looked up in each folder of
// ROS_PACKAGE_PATH (a folder NAME inside it, or the folder itself when it is called NAME), then
// among the URDF's own folder and its parents (a URDF inside its package finds it).
fs::path find_package(const std::string& source, const std::string& name) {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    std::string list = env;
    for (std::size_t a = 0; a <= list.size();) {
      const std::size_t b = std::min(list.find(':', a), list.size());
      if (b > a) roots.emplace_back(list.substr(a, b - a));
      a = b + 1;
    }
  }
  std::error_code ec;
  for (const fs::path& root : roots) {
    if (root.filename() == name && fs::is_directory(root, ec)) return root;
    if (fs::is_directory(root / name, ec)) return root / name;
  }
  for (fs::path dir = fs::absolute(source).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == name) return dir;
    if (dir == dir.parent_path()) break;
  }
  fail(source, "package '" + name +
                   "' not found (looked in ROS_PACKAGE_PATH and among the URDF's folders)");
}

// A mesh path as the URDF writes it: relative to the URDF and inside its folder, or
// package://NAME/... inside that package. Nothing else (file://, absolute paths, ../ out of
// the robot's folder): a robot description reads its own files only.
std::string resolve_mesh_path(const std::string& source, const std::string& filename) {
  const std::string package = "package://";
  fs::path folder = fs::absolute(source).parent_path().lexically_normal();
  fs::path p;
  if (filename.rfind(package, 0) == 0) {
    const std::string rest = filename.substr(package.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) {
      fail(source, "mesh '" + filename + "': expected package://NAME/path");
    }
    folder = find_package(source, rest.substr(0, slash)).lexically_normal();
    p = folder / rest.substr(slash + 1);
  } else if (filename.find("://") != std::string::npos) {
    fail(source, "mesh '" + filename +
                     "': only paths relative to the URDF and package://NAME/ are supported");
  } else {
    if (fs::path(filename).is_absolute()) {
      fail(source, "mesh '" + filename +
                       "': an absolute path; give it relative to the URDF or as package://NAME/");
    }
    p = folder / filename;
  }
  p = fs::absolute(p).lexically_normal();
  if (!is_inside(p, folder)) {
    fail(source, "mesh '" + filename + "' is outside the robot's folder " + folder.string());
  }
  return p.string();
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
      if (!out.scale.allFinite() || (out.scale.array() == 0.0).any()) {
        fail(source, "link '" + link + "': mesh scale must be finite and non-zero");
      }
      // Checked here, read by load_meshes: a description that parses has every file it needs.
      if (!fs::is_regular_file(out.mesh_file))
        fail(source, "mesh file not found: " + out.mesh_file);
      break;
    }
    case ::urdf::Geometry::BOX: {
      const auto* b = static_cast<const ::urdf::Box*>(g);
      out.shape = Shape::kBox;
      out.box_size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      if (!(out.box_size.array() > 0.0).all()) {
        fail(source, "link '" + link + "': a box's size must be positive (not " + number(b->dim.x) +
                         " " + number(b->dim.y) + " " + number(b->dim.z) + ")");
      }
      break;
    }
    case ::urdf::Geometry::CYLINDER: {
      const auto* c = static_cast<const ::urdf::Cylinder*>(g);
      out.shape = Shape::kCylinder;
      out.radius = c->radius;
      out.length = c->length;
      if (!(c->radius > 0.0 && c->length > 0.0)) {
        fail(source, "link '" + link + "': a cylinder's radius and length must be positive (not " +
                         number(c->radius) + ", " + number(c->length) + ")");
      }
      break;
    }
    case ::urdf::Geometry::SPHERE:
      out.shape = Shape::kSphere;
      out.radius = static_cast<const ::urdf::Sphere*>(g)->radius;
      if (!(out.radius > 0.0)) {
        fail(source, "link '" + link + "': a sphere's radius must be positive (not " +
                         number(out.radius) + ")");
      }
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
         "link '" + link + "': mass must be positive and finite (not " + number(in.mass) + ")");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  // Principal moments of a real body are positive and obey the triangle inequality; the
  // relative slack allows for round-off in a generated file.
  if (!out.com.allFinite() || !i.allFinite() || !frame.linear().allFinite()) {
    fail(source, "link '" + link + "': inertial origin and tensor must be finite");
  }
  if (!(p(0) > 0.0) || p(0) + p(1) < p(2) * (1.0 - 1e-9)) {
    fail(source, "link '" + link + "': inertia tensor is not physical (principal moments " +
                     number(p(0)) + ", " + number(p(1)) + ", " + number(p(2)) + ")");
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

// A link's inertial and geometry (its parent joint is the caller's to add).
Link make_link(const std::string& source, const ::urdf::Link& ul) {
  Link link;
  link.name = ul.name;
  if (ul.inertial) link.inertial = make_inertial(source, ul.name, *ul.inertial);
  for (const auto& v : ul.visual_array) {
    Geometry g = make_geometry(source, ul.name, v->geometry.get(), v->origin);
    if (v->material) {
      const ::urdf::Color& c = v->material->color;
      g.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
    }
    link.visuals.push_back(std::move(g));
  }
  for (const auto& c : ul.collision_array) {
    link.collisions.push_back(make_geometry(source, ul.name, c->geometry.get(), c->origin));
  }
  return link;
}

JointType joint_type(const std::string& source, const ::urdf::Joint& uj) {
  switch (uj.type) {
    case ::urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case ::urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case ::urdf::Joint::FIXED:
      return JointType::kFixed;
    default:
      fail(source,
           "joint '" + uj.name + "': type " + joint_type_name(uj.type) +
               " is not supported (revolute, continuous and fixed are" +
               (uj.type == ::urdf::Joint::FLOATING ? "; the arm needs a fixed base)" : ")"));
  }
}

// A moving joint's axis, limits and dynamics; a joint without <limit> has no effort or velocity
// bound.
void read_motion(const std::string& source, const ::urdf::Joint& uj, Joint& j) {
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
        fail(source, "joint '" + uj.name + "': lower limit " + number(j.lower) +
                         " is not below the upper limit " + number(j.upper));
      }
    }
  }
  if (!(j.effort_limit > 0.0)) {
    fail(source, "joint '" + uj.name + "': effort limit must be positive (not " +
                     number(j.effort_limit) + ")");
  }
  if (uj.dynamics) {
    j.damping = uj.dynamics->damping;
    j.friction = uj.dynamics->friction;
    if (!(j.damping >= 0.0 && j.friction >= 0.0) || !std::isfinite(j.damping) ||
        !std::isfinite(j.friction)) {
      fail(source, "joint '" + uj.name +
                       "': dynamics damping and friction must be finite and not negative");
    }
  }
}

Joint make_joint(const std::string& source, const ::urdf::Joint& uj, int parent_link,
                 int child_link) {
  Joint j;
  j.name = uj.name;
  j.parent_link = parent_link;
  j.child_link = child_link;
  j.origin = to_isometry(uj.parent_to_joint_origin_transform);
  j.type = joint_type(source, uj);
  if (uj.mimic) fail(source, "joint '" + uj.name + "': mimic joints are not supported");
  if (j.type != JointType::kFixed) read_motion(source, uj, j);
  return j;
}

// The moving joints must form one serial chain from the root: each one's nearest moving
// ancestor is the one before it. Fixed joints may branch (tool frames, sensors). Numbers the
// moving joints (dof_index) and returns them in q order.
std::vector<int> number_moving_joints(const std::string& source, const std::vector<Link>& links,
                                      std::vector<Joint>& joints) {
  auto moving_ancestor = [&](int link) {
    for (int j = links[static_cast<std::size_t>(link)].parent_joint; j >= 0;
         j = links[static_cast<std::size_t>(joints[static_cast<std::size_t>(j)].parent_link)]
                 .parent_joint) {
      if (joints[static_cast<std::size_t>(j)].type != JointType::kFixed) return j;
    }
    return -1;
  };
  std::vector<int> moving;
  int previous = -1;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    Joint& joint = joints[j];
    if (joint.type == JointType::kFixed) continue;
    if (moving_ancestor(joint.parent_link) != previous) {
      fail(source, "joint '" + joint.name +
                       "': the moving joints do not form a single serial chain from the root");
    }
    previous = static_cast<int>(j);
    joint.dof_index = static_cast<int>(moving.size());
    moving.push_back(static_cast<int>(j));
    const Link& child = links[static_cast<std::size_t>(joint.child_link)];
    if (!child.inertial) {
      fail(source, "link '" + child.name + "' is moved by joint '" + joint.name +
                       "' but has no <inertial>");
    }
  }
  return moving;
}

}  // namespace

RobotDescription RobotDescription::load(const std::string& urdf_path, const Limits& limits) {
  const std::string& source = urdf_path;
  std::error_code ec;
  if (!fs::exists(urdf_path, ec)) fail(source, "URDF file not found");
  // A device or a pipe (/dev/zero, a FIFO) is not a robot description, and may never end.
  if (!fs::is_regular_file(urdf_path, ec)) fail(source, "is not a regular file");
  const ::urdf::ModelInterfaceSharedPtr model = parse_urdf(source, limits);
  const TreeReleaser release_tree{*model};
  check_link_tree(source, *model, limits);

  RobotDescription d;
  d.name_ = model->getName();
  d.source_ = fs::absolute(urdf_path).lexically_normal().string();

  // Links and joints in depth-first order from the root, so that a parent always comes first.
  std::vector<::urdf::LinkConstSharedPtr> stack{model->getRoot()};
  std::map<std::string, int> index_of;  // link name -> index in d.links_
  while (!stack.empty()) {
    const ::urdf::LinkConstSharedPtr ul = stack.back();
    stack.pop_back();
    // Visited once: a cycle that check_link_tree missed still ends the walk.
    if (!index_of.emplace(ul->name, static_cast<int>(d.links_.size())).second) {
      fail(source, "link '" + ul->name + "' is reached twice: the links do not form a tree");
    }
    d.links_.push_back(make_link(source, *ul));
    if (ul->parent_joint) {
      const int child = static_cast<int>(d.links_.size()) - 1;
      d.joints_.push_back(make_joint(source, *ul->parent_joint,
                                     index_of.at(ul->parent_joint->parent_link_name), child));
      d.links_.back().parent_joint = static_cast<int>(d.joints_.size()) - 1;
    }
    for (auto it = ul->child_links.rbegin(); it != ul->child_links.rend(); ++it) {
      stack.push_back(*it);
    }
  }
  d.moving_joints_ = number_moving_joints(source, d.links_, d.joints_);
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

Vector RobotDescription::moving_joint_values(double Joint::*field) const {
  Vector values(dof());
  for (int i = 0; i < dof(); ++i) {
    values(i) =
        joints_[static_cast<std::size_t>(moving_joints_[static_cast<std::size_t>(i)])].*field;
  }
  return values;
}

Vector RobotDescription::lower_limits() const { return moving_joint_values(&Joint::lower); }
Vector RobotDescription::upper_limits() const { return moving_joint_values(&Joint::upper); }
Vector RobotDescription::effort_limits() const { return moving_joint_values(&Joint::effort_limit); }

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
