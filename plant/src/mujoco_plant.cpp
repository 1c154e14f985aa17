#include "pera/plant/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine_step.hpp"
#include "mujoco_urdf.hpp"
#include "pera/common/bounded_file.hpp"

namespace pera::plant {

namespace {

[[noreturn]] void fail(const urdf::RobotDescription& d, const std::string& message) {
  throw urdf::DescriptionError(d.source() + ": MuJoCo: " + message);
}

// MuJoCo's messages span lines ("Error: ...\nObject name = arm, id = 2"): one line, as every
// loader error is.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (std::size_t at; (at = text.find('\n')) != std::string::npos;) text.replace(at, 1, "; ");
  return text;
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};
using VfsPtr = std::unique_ptr<mjVFS, VfsDeleter>;

// mjVFS holds 2000 fixed names of 1000 bytes: 2 MB, never on the stack.
VfsPtr make_vfs() {
  VfsPtr vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  return vfs;
}

void add_text_file(const urdf::RobotDescription& d, mjVFS* vfs, const std::string& name,
                   const std::string& text) {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(text.size())) != 0) {
    fail(d, "cannot place the URDF text in its virtual file system");
  }
  const int index = mj_findFileVFS(vfs, name.c_str());
  std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[index]));
}

// The collision meshes, read into the file system under the names MuJoCo looks for: it strips
// a mesh's folders, so two different files of one name cannot both be given.
void add_collision_meshes(const urdf::RobotDescription& d, mjVFS* vfs) {
  std::map<std::string, std::string> by_name;
  for (const urdf::Link& link : d.links()) {
    for (const urdf::Geometry& g : link.collisions) {
      if (g.shape != urdf::Shape::kMesh) continue;
      const std::filesystem::path file(g.mesh_file);
      const std::string name = file.filename().string();
      const auto [it, added] = by_name.emplace(name, g.mesh_file);
      if (!added && it->second != g.mesh_file) {
        fail(d, "collision meshes " + it->second + " and " + g.mesh_file +
                    " have the same file name, which MuJoCo's URDF compiler cannot tell apart");
      }
      if (!added) continue;
      // MuJoCo 2.2.2's mj_addFileVFS fails for a non-empty folder argument (measured); given
      // the whole path as the file, it reads it and stores it under its stripped name.
      if (mj_addFileVFS(vfs, "", g.mesh_file.c_str()) != 0) {
        fail(d, "cannot read the collision mesh " + g.mesh_file);
      }
    }
  }
}

// MuJoCo's default warning handler prints to stdout and appends to MUJOCO_LOG.TXT in the working
// directory (measured: a diverging run left one there). The plant reads the warning counters
// instead (step()), so its warnings go nowhere, unless the program set a handler of its own.
void silent_warning(const char*) {}
void quiet_mujoco_warnings() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_warning == nullptr) mju_user_warning = silent_warning;
  });
}

// mj_loadXML is not documented as thread-safe (its parser keeps state): one compile at a time.
std::mutex& compile_mutex() {
  static std::mutex m;
  return m;
}

mjModel* compile(const urdf::RobotDescription& d, bool collision_shapes) {
  std::string text;
  switch (common::read_bounded_file(d.source(), std::size_t{16} << 20, text)) {
    case common::BoundedRead::kOk:
      break;
    case common::BoundedRead::kTooLarge:
      fail(d, "the URDF file is larger than 16 MB");
    default:
      fail(d, "cannot read the URDF file");
  }
  try {
    text = detail::mujoco_urdf_text(std::move(text), collision_shapes);
  } catch (const std::invalid_argument& e) {
    fail(d, e.what());
  }
  const VfsPtr vfs = make_vfs();
  const std::string name = std::filesystem::path(d.source()).filename().string();
  add_text_file(d, vfs.get(), name, text);
  if (collision_shapes) add_collision_meshes(d, vfs.get());
  char error[1000] = "";
  mjModel* m = nullptr;
  {
    const std::lock_guard<std::mutex> lock(compile_mutex());
    m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof error);
  }
  if (m == nullptr) fail(d, one_line(error));
  return m;
}

// The inertial as MuJoCo stores it: COM, principal moments and the rotation of the principal
// axes in the body frame (MuJoCo's quaternion order w, x, y, z).
void set_inertial(mjModel* m, int body, const urdf::Inertial& in) {
  m->body_mass[body] = in.mass;
  for (int k = 0; k < 3; ++k) m->body_ipos[3 * body + k] = in.com(k);
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d moments = in.inertia.diagonal();
  const Eigen::Matrix3d& i = in.inertia;
  if (i(0, 1) != 0.0 || i(0, 2) != 0.0 || i(1, 2) != 0.0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i);
    axes = eig.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
    moments = eig.eigenvalues();
  }
  const Eigen::Quaterniond q(axes);
  const double quat[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int k = 0; k < 4; ++k) m->body_iquat[4 * body + k] = quat[k];
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * body + k] = moments(k);
  // The compiler's "inertial frame is the body frame" flag, from its own diagonalisation, is
  // not recomputed by mj_setConst: set from what was written, or MuJoCo's kinematics would
  // ignore this iquat (an inertia whose tiny products of inertia the compiler rounded away).
  m->body_sameframe[body] = in.com == Eigen::Vector3d::Zero() && quat[0] == 1.0 && quat[1] == 0.0 &&
                                    quat[2] == 0.0 && quat[3] == 0.0
                                ? 1
                                : 0;
}

}  // namespace

struct MuJoCoPlant::MuJoCo {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::vector<int> qpos, dof;  ///< per joint in q order: MuJoCo's qpos and dof addresses
  std::vector<double> sign;    ///< +1 where MuJoCo's hinge axis is the URDF's, -1 reversed
  int bad_states = 0;          ///< MuJoCo's bad qpos, qvel and qacc warnings seen so far

  ~MuJoCo() {
    if (data != nullptr) mj_deleteData(data);
    if (model != nullptr) mj_deleteModel(model);
  }
  int warnings() const {
    return data->warning[mjWARN_BADQPOS].number + data->warning[mjWARN_BADQVEL].number +
           data->warning[mjWARN_BADQACC].number;
  }
};

namespace {

// The description's chain in the compiled model: every moving joint a hinge of the same name
// and axis, no other degree of freedom, and every link with an inertial a body of its name.
void map_chain(const urdf::RobotDescription& d, mjModel* m, std::vector<int>& qpos,
               std::vector<int>& dof, std::vector<double>& sign) {
  if (m->nq != d.dof() || m->nv != d.dof()) {
    fail(d, "compiled " + std::to_string(m->nv) + " degrees of freedom, the description has " +
                std::to_string(d.dof()) + " moving joints");
  }
  for (int j : d.moving_joints()) {
    const urdf::Joint& joint = d.joints()[static_cast<std::size_t>(j)];
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.name.c_str());
    if (id < 0 || m->jnt_type[id] != mjJNT_HINGE) {
      fail(d, "compiled no hinge joint named '" + joint.name + "'");
    }
    const double* axis = m->jnt_axis + 3 * id;
    const double dot =
        axis[0] * joint.axis.x() + axis[1] * joint.axis.y() + axis[2] * joint.axis.z();
    if (!(std::abs(dot) > 1.0 - 1e-9)) {
      fail(d, "compiled joint '" + joint.name + "' about another axis than the URDF's");
    }
    qpos.push_back(m->jnt_qposadr[id]);
    dof.push_back(m->jnt_dofadr[id]);
    sign.push_back(dot < 0.0 ? -1.0 : 1.0);
  }
  for (const urdf::Link& link : d.links()) {
    if (!link.inertial) continue;
    const int body = mj_name2id(m, mjOBJ_BODY, link.name.c_str());
    if (body < 0) fail(d, "compiled no body for link '" + link.name + "'");
    set_inertial(m, body, *link.inertial);
  }
}

}  // namespace

MuJoCoPlant::MuJoCoPlant(const urdf::RobotDescription& description,
                         const MuJoCoPlantOptions& options)
    : options_(options), n_(description.dof()), mujoco_(std::make_unique<MuJoCo>()) {
  if (!(options_.physics_step > 0.0) || !std::isfinite(options_.physics_step)) {
    throw std::invalid_argument("mujoco plant: physics step must be positive");
  }
  if (!options_.gravity.allFinite()) throw std::invalid_argument("mujoco plant: gravity");
  effort_limits_ = description.effort_limits();
  if (options_.effort_limits.size() > 0) {
    if (options_.effort_limits.size() != n_) {
      throw std::invalid_argument("mujoco plant: effort limits must have " + std::to_string(n_) +
                                  " entries");
    }
    for (int i = 0; i < n_; ++i) {
      if (!(options_.effort_limits(i) > 0.0) || options_.effort_limits(i) > effort_limits_(i)) {
        throw std::invalid_argument("mujoco plant: effort limit " + std::to_string(i) + " (" +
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

  quiet_mujoco_warnings();
  MuJoCo& mj = *mujoco_;
  mj.model = compile(description, options_.collision_shapes);
  mjModel* m = mj.model;
  map_chain(description, m, mj.qpos, mj.dof, mj.sign);
  m->opt.timestep = options_.physics_step;
  m->opt.integrator = options_.integrator == MuJoCoIntegrator::kRk4 ? mjINT_RK4 : mjINT_EULER;
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = options_.gravity(k);
  // The project applies its own friction and stops as torques; MuJoCo's would come on top.
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_FRICTIONLOSS | mjDSBL_PASSIVE;
  mj.data = mj_makeData(m);
  if (mj.data == nullptr) fail(description, "cannot allocate its data");
  mj_setConst(m, mj.data);  // after the inertials: subtree masses, M at qpos0, inverse weights
  tau_ = Vector::Zero(n_);
  reset(Vector::Zero(n_), Vector::Zero(n_));
}

MuJoCoPlant::~MuJoCoPlant() = default;

int MuJoCoPlant::geom_count() const { return mujoco_->model->ngeom; }

void MuJoCoPlant::reset(const Vector& q0, const Vector& v0) {
  if (q0.size() != n_ || v0.size() != n_ || !q0.allFinite() || !v0.allFinite()) {
    throw std::invalid_argument("mujoco plant: initial state must have " + std::to_string(n_) +
                                " finite entries");
  }
  MuJoCo& mj = *mujoco_;
  mj_resetData(mj.model, mj.data);
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    mj.data->qpos[mj.qpos[k]] = mj.sign[k] * q0(i);
    mj.data->qvel[mj.dof[k]] = mj.sign[k] * v0(i);
  }
  mj_forward(mj.model, mj.data);
  mj.bad_states = mj.warnings();
  t_ = 0.0;
  steps_ = 0;
  clamped_steps_ = 0;
  contacts_.reset(n_);
  applied_ = Vector::Zero(n_);
  read_state();
}

int MuJoCoPlant::substeps_for(double dt) const {
  return whole_physics_steps(dt, options_.physics_step, "mujoco plant");
}

void MuJoCoPlant::step(const Vector& u, double dt) {
  if (u.size() != n_) {
    throw std::invalid_argument("mujoco plant: torque has " + std::to_string(u.size()) +
                                " entries, expected " + std::to_string(n_));
  }
  const int steps = substeps_for(dt);
  const double h = options_.physics_step;
  clamped_steps_ += clamp_torque(u, effort_limits_, applied_) ? 1 : 0;
  MuJoCo& mj = *mujoco_;
  const bool friction = options_.friction.active();
  contacts_.begin_step();
  for (int s = 0; s < steps; ++s) {
    // The same sum, in the same order, as the Bullet plant's: both engines integrate the same
    // forces, held over the physics step.
    tau_ = applied_;
    if (friction) tau_ += options_.friction.torque(v_);
    if (stops_) {
      tau_ += stops_->torque(q_, v_);
      contacts_.record(stops_->penetration(q_));
    }
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      mj.data->qfrc_applied[mj.dof[k]] = mj.sign[k] * tau_(i);
    }
    mj_step(mj.model, mj.data);
    ++steps_;
    read_state();
    // MuJoCo resets a state it finds bad (non-finite or huge) to the model's reference and only
    // counts a warning: report it as the NaN it was, so that the runner sees the divergence.
    const int warnings = mj.warnings();
    if (warnings != mj.bad_states || !q_.allFinite() || !v_.allFinite()) {
      mj.bad_states = warnings;
      q_.setConstant(std::numeric_limits<double>::quiet_NaN());
      v_.setConstant(std::numeric_limits<double>::quiet_NaN());
      break;
    }
  }
  contacts_.end_step();
  t_ = static_cast<double>(steps_) * h;
}

void MuJoCoPlant::read_state() {
  const MuJoCo& mj = *mujoco_;
  q_.resize(n_);
  v_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q_(i) = mj.sign[k] * mj.data->qpos[mj.qpos[k]];
    v_(i) = mj.sign[k] * mj.data->qvel[mj.dof[k]];
  }
}

}  // namespace pera::plant
