// MuJoCo as a yardstick for the speed of a simulation: the PERA chain of assets/pera/pera.urdf
// loaded in MuJoCo, stepped with its RK4 integrator at 1 ms and zero torque, as a rigid-body
// simulator that is known to be fast would do it. Built only when MuJoCo is found (target
// mujoco_yardstick), not part of ctest: speed is measured here, never asserted in tests.
//
//   build/tests/mujoco_yardstick             time the steps, then check that MuJoCo simulates
//                                            the same chain as the project's plants
//   build/tests/mujoco_yardstick --process   load and step only, so that the whole process can
//                                            be timed (tools/bench_whole_run.sh)
//   --urdf PATH                              another URDF (default: assets/pera/pera.urdf)
//
// MuJoCo reads a URDF directly but with its own defaults, which are not the project's: it merges
// links on fixed joints into their parents (fusestatic), it needs every <collision> mesh, it
// turns <limit> into an active joint limit, and it may compute inertias from the geometry. So the
// URDF is loaded through a temporary copy with a <mujoco><compiler .../></mujoco> element that
// keeps the URDF's inertials and bodies as they are, with the <collision> elements dropped, and
// contact, limits, friction loss and passive forces are disabled: what is left is the rigid
// chain under gravity, the same system as the project's plants integrate.
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/model/equations_of_motion.hpp"
#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace {

constexpr double kStep = 1e-3;          // [s], the project's control period and physics step
constexpr int kTimedSteps = 30000;      // the paper simulation's 30 s at 1 kHz
constexpr int kCompareSteps = 1000;     // 1 s of free swing
const double kQ0[3] = {0.3, 0.2, 1.0};  // [rad], away from every symmetry of the chain

const std::string kDefaultUrdf = std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The URDF as MuJoCo should read it: the compiler element right after <robot ...>, no
// <collision> elements. The <visual> elements stay and discardvisual drops them; meshdir (MuJoCo
// strips a mesh file's folders) keeps the file valid should a MuJoCo version read them anyway.
std::string mujoco_urdf(const std::string& urdf_path) {
  std::string text = read_text(urdf_path);
  for (std::size_t begin; (begin = text.find("<collision")) != std::string::npos;) {
    const std::size_t end = text.find("</collision>", begin);
    if (end == std::string::npos) throw std::runtime_error(urdf_path + ": unclosed <collision>");
    text.erase(begin, end + std::string("</collision>").size() - begin);
  }
  const std::size_t robot = text.find("<robot");
  const std::size_t robot_end = robot == std::string::npos ? robot : text.find('>', robot);
  if (robot_end == std::string::npos) throw std::runtime_error(urdf_path + ": no <robot>");
  const std::string meshdir =
      (std::filesystem::absolute(urdf_path).parent_path() / "meshes").string();
  text.insert(robot_end + 1, "\n  <mujoco><compiler meshdir=\"" + meshdir +
                                 "\" fusestatic=\"false\" discardvisual=\"true\""
                                 " inertiafromgeom=\"false\"/></mujoco>");
  return text;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

ModelPtr load_mujoco(const std::string& urdf_path) {
  const std::filesystem::path temp = std::filesystem::temp_directory_path() /
                                     ("pera_mujoco_" + std::to_string(getpid()) + ".urdf");
  {
    std::ofstream out(temp);
    out << mujoco_urdf(urdf_path);
    if (!out) throw std::runtime_error(temp.string() + ": cannot write");
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(temp.c_str(), nullptr, error, sizeof error);
  std::filesystem::remove(temp);
  if (m == nullptr) throw std::runtime_error(urdf_path + ": MuJoCo: " + error);
  m->opt.timestep = kStep;
  m->opt.integrator = mjINT_RK4;
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_FRICTIONLOSS | mjDSBL_PASSIVE;
  return ModelPtr(m);
}

// Where each of the project's joints (q order) is in MuJoCo's qpos, found by name, and the sign
// that maps one onto the other (MuJoCo keeps the URDF's axis; the sign says so, not assumes it).
struct JointMap {
  std::vector<int> qpos;
  std::vector<double> sign;
};

JointMap map_joints(const mjModel* m, const pera::urdf::RobotDescription& description) {
  JointMap map;
  for (int j : description.moving_joints()) {
    const auto& joint = description.joints()[static_cast<std::size_t>(j)];
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo has no joint " + joint.name);
    map.qpos.push_back(m->jnt_qposadr[id]);
    const double* axis = m->jnt_axis + 3 * id;  // in the body frame, the URDF joint frame's axes
    const double dot =
        axis[0] * joint.axis.x() + axis[1] * joint.axis.y() + axis[2] * joint.axis.z();
    map.sign.push_back(dot < 0.0 ? -1.0 : 1.0);
  }
  return map;
}

// MuJoCo's own joint order, signs as they are: what a MuJoCo user would start from. The full run
// prints whether it is the project's order (map_joints).
JointMap mujoco_order(const mjModel* m) {
  JointMap map;
  for (int id = 0; id < m->njnt; ++id) {
    map.qpos.push_back(m->jnt_qposadr[id]);
    map.sign.push_back(1.0);
  }
  return map;
}

void reset_at_q0(const mjModel* m, mjData* d, const JointMap& map) {
  mj_resetData(m, d);
  for (std::size_t i = 0; i < map.qpos.size(); ++i) d->qpos[map.qpos[i]] = map.sign[i] * kQ0[i];
  mj_forward(m, d);
}

// On a machine shared with other work the wall time counts the time the process waited for a
// core; the CPU time does not.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// (a) The cost of a MuJoCo RK4 step of the chain with zero torque.
double time_steps(const mjModel* m, mjData* d, const JointMap& map) {
  reset_at_q0(m, d, map);
  const double cpu_start = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kTimedSteps; ++k) mj_step(m, d);
  const auto stop = std::chrono::steady_clock::now();
  const double cpu = process_cpu_seconds() - cpu_start;
  const double seconds = std::chrono::duration<double>(stop - start).count();
  std::printf("MuJoCo %d.%d.%d, RK4 at %g s, zero control, from q = (%g, %g, %g):\n",
              mj_version() / 100, mj_version() / 10 % 10, mj_version() % 10, kStep, kQ0[0], kQ0[1],
              kQ0[2]);
  std::printf("  %d steps in %.3f ms (%.3f ms of CPU time)\n", kTimedSteps, seconds * 1e3,
              cpu * 1e3);
  std::printf("  us_per_step: %.3f\n", seconds * 1e6 / kTimedSteps);
  std::printf("  cpu_us_per_step: %.3f\n", cpu * 1e6 / kTimedSteps);
  std::printf("  q(%g s) = (", kTimedSteps * kStep);
  for (std::size_t i = 0; i < map.qpos.size(); ++i) {
    std::printf("%s%.6f", i ? ", " : "", map.sign[i] * d->qpos[map.qpos[i]]);
  }
  std::printf(") rad\n");
  return seconds;
}

// (b) 1 s of free swing in MuJoCo and in one of the project's plants, both RK4 at 1 ms: the
// largest joint difference over the second says whether they simulate the same chain.
// Also returns in swing the largest |q - q0| of the second, which says the check is not trivial.
double max_difference(const mjModel* m, mjData* d, const JointMap& map, pera::plant::Plant& plant,
                      double& swing) {
  reset_at_q0(m, d, map);
  const int n = plant.dof();
  pera::Vector q0(n);
  for (int i = 0; i < n; ++i) q0[i] = kQ0[i];
  plant.reset(q0, pera::Vector::Zero(n));
  const pera::Vector u = pera::Vector::Zero(n);
  double worst = 0.0;
  swing = 0.0;
  for (int k = 0; k < kCompareSteps; ++k) {
    mj_step(m, d);
    plant.step(u, kStep);
    for (int i = 0; i < n; ++i) {
      const double q_mujoco =
          map.sign[static_cast<std::size_t>(i)] * d->qpos[map.qpos[static_cast<std::size_t>(i)]];
      worst = std::max(worst, std::abs(q_mujoco - plant.positions()[i]));
      swing = std::max(swing, std::abs(q_mujoco - kQ0[i]));
    }
  }
  return worst;
}

int run(int argc, char** argv) {
  bool process_only = false;
  std::string urdf = kDefaultUrdf;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--process") {
      process_only = true;
    } else if (arg == "--urdf" && i + 1 < argc) {
      urdf = argv[++i];
    } else {
      std::fprintf(stderr, "usage: mujoco_yardstick [--process] [--urdf PATH]\n");
      return 1;
    }
  }

  const ModelPtr m = load_mujoco(urdf);
  const DataPtr d(mj_makeData(m.get()));
  if (m->njnt != 3 || m->nq != 3) {
    throw std::runtime_error(urdf + ": MuJoCo made " + std::to_string(m->njnt) + " joints, " +
                             std::to_string(m->nq) + " coordinates, not the PERA's 3 hinges");
  }
  if (process_only) {
    time_steps(m.get(), d.get(), mujoco_order(m.get()));
    return 0;
  }

  const auto description = pera::urdf::RobotDescription::load(urdf);
  if (m->nv != description.dof()) {
    throw std::runtime_error("MuJoCo has " + std::to_string(m->nv) +
                             " degrees of freedom, the URDF " + std::to_string(description.dof()));
  }
  const JointMap map = map_joints(m.get(), description);
  time_steps(m.get(), d.get(), map);

  std::printf("Joint order (project q index -> MuJoCo qpos, sign):");
  for (std::size_t i = 0; i < map.qpos.size(); ++i) {
    std::printf(" %zu->%d%s", i, map.qpos[i], map.sign[i] < 0 ? "(-)" : "(+)");
  }
  std::printf("\n");

  // Both plants with MuJoCo's gravity, so that only the chain and the integrators differ.
  const double gravity = -m->opt.gravity[2];
  pera::plant::BulletPlantOptions bullet_options;
  bullet_options.physics_step = kStep;
  bullet_options.integrator = pera::plant::BulletIntegrator::kRk4;
  bullet_options.gravity = Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  pera::plant::BulletPlant bullet(description, bullet_options);
  pera::plant::ModelPlant rigid_chain(std::make_shared<const pera::model::EquationsOfMotion>(
                                          pera::urdf::make_urdf_robot_model(description, gravity)),
                                      kStep);
  std::printf("1 s of free swing from q = (%g, %g, %g), zero torque, RK4 at %g s:\n", kQ0[0],
              kQ0[1], kQ0[2], kStep);
  double swing = 0.0;
  const double bullet_difference = max_difference(m.get(), d.get(), map, bullet, swing);
  const double chain_difference = max_difference(m.get(), d.get(), map, rigid_chain, swing);
  std::printf("  largest |q - q0| in MuJoCo     = %.3g rad\n", swing);
  std::printf("  max |q_mujoco - q_bullet|      = %.3g rad\n", bullet_difference);
  std::printf("  max |q_mujoco - q_rigid_chain| = %.3g rad\n", chain_difference);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_yardstick: %s\n", e.what());
    return 1;
  }
}
