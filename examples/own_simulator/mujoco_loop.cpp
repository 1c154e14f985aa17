// A scenario's controller driving a MuJoCo simulation written here, not the bench's MuJoCo
// plant: the URDF the scenario names is compiled by MuJoCo itself (mj_loadXML), stepped with
// mj_step, and the controller's torque applied as generalized forces (qfrc_applied).
//
//   mujoco_loop SCENARIO [KEY=VALUE ...]    (a scenario whose controller.model or plant.model
//                                            is a URDF: its file is what MuJoCo loads)
//
// Prints the largest |q - q_d| after the scenario's settle time; exit 0, or 1 with a one-line
// error.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "pera/common/bounded_file.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/setup.hpp"

namespace {

// The URDF as MuJoCo should read it: collisions and visuals dropped (no mesh file to find),
// every link its own body (fusestatic off) with the URDF's inertials (not from geometry).
std::string mujoco_text(std::string urdf) {
  for (std::size_t at; (at = urdf.find("<collision")) != std::string::npos;) {
    const std::size_t end = urdf.find("</collision>", at);
    if (end == std::string::npos) throw std::runtime_error("unclosed <collision>");
    urdf.erase(at, end + std::strlen("</collision>") - at);
  }
  const std::size_t robot = urdf.find("<robot");
  const std::size_t robot_end = robot == std::string::npos ? robot : urdf.find('>', robot);
  if (robot_end == std::string::npos) throw std::runtime_error("no <robot> element");
  urdf.insert(robot_end + 1,
              "<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\""
              " inertiafromgeom=\"false\"/></mujoco>");
  return urdf;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Compiles the URDF text from memory (MuJoCo's virtual file system: no temporary file).
std::unique_ptr<mjModel, ModelDeleter> compile_urdf(const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();  // 2 MB of fixed names: never on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "robot.urdf", static_cast<int>(text.size())) != 0) {
    throw std::runtime_error("MuJoCo's file system is full");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "robot.urdf")], text.data(), text.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("robot.urdf", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

int run(int argc, char** argv) {
  std::vector<pera::scenario::Override> overrides;
  for (int i = 2; i < argc; ++i) overrides.push_back({argv[i]});
  const auto setup = pera::scenario::load_setup(argv[1], overrides);
  const pera::scenario::Scenario& s = setup->scenario();
  const pera::scenario::ModelSpec& robot =
      s.plant.model.kind == pera::scenario::ModelKind::kUrdf ? s.plant.model : s.controller.model;
  if (robot.kind != pera::scenario::ModelKind::kUrdf) {
    throw std::runtime_error(std::string(argv[1]) + ": names no URDF for MuJoCo to load");
  }
  std::string urdf;
  if (pera::common::read_bounded_file(robot.urdf, std::size_t{1} << 24, urdf) !=
      pera::common::BoundedRead::kOk) {
    throw std::runtime_error(robot.urdf + ": cannot be read");
  }
  const auto m = compile_urdf(mujoco_text(urdf));
  m->opt.timestep = s.control_period / 10.0;
  m->opt.integrator = mjINT_RK4;
  m->opt.disableflags |= mjDSBL_CONTACT;
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));

  // q of the scenario in MuJoCo's coordinates: each joint by its URDF name, its sign from
  // MuJoCo's axis against the URDF's (MuJoCo may store the opposite direction).
  const pera::urdf::RobotDescription& description = *robot.description;
  std::vector<int> qpos, dof;
  std::vector<double> sign;
  for (const int j : description.moving_joints()) {
    const pera::urdf::Joint& joint = description.joints()[static_cast<std::size_t>(j)];
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, joint.name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo compiled no joint '" + joint.name + "'");
    const double* axis = m->jnt_axis + 3 * id;
    sign.push_back(
        axis[0] * joint.axis.x() + axis[1] * joint.axis.y() + axis[2] * joint.axis.z() < 0.0 ? -1.0
                                                                                             : 1.0);
    qpos.push_back(m->jnt_qposadr[id]);
    dof.push_back(m->jnt_dofadr[id]);
  }
  const int n = setup->dof();
  for (int i = 0; i < n; ++i) {
    d->qpos[qpos[i]] = sign[i] * s.q0(i);
    d->qvel[dof[i]] = sign[i] * s.q_dot0(i);
  }

  auto controller = setup->make_controller();
  const pera::planning::Trajectory& desired = *setup->trajectory();
  pera::Vector q(n);
  double worst = 0.0;
  for (long k = 0; k <= s.periods(); ++k) {
    const double t = static_cast<double>(k) * s.control_period;
    for (int i = 0; i < n; ++i) q(i) = sign[i] * d->qpos[qpos[i]];
    if (t >= s.settle_time) {
      worst = std::max(worst, (q - desired.sample(t).q).cwiseAbs().maxCoeff());
    }
    if (k == s.periods()) break;
    const pera::Vector& torque = controller->update(t, q).torque;  // clamped to the limits
    for (int i = 0; i < n; ++i) d->qfrc_applied[dof[i]] = sign[i] * torque(i);
    for (int step = 0; step < 10; ++step) mj_step(m.get(), d.get());
  }
  std::printf("robot: %s, MuJoCo %s\n", description.name().c_str(), mj_versionString());
  std::printf("max_error_after_settle_rad: %.9g\n", worst);
  return std::isfinite(worst) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mujoco_loop SCENARIO [KEY=VALUE ...]\n");
    return 1;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // ScenarioError: file:line:col, the key, what is wrong
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
