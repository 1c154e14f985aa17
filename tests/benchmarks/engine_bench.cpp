// The two engines' plant ticks (docs/engines.md): a 1 ms tick of the MuJoCo plant against a bare
// MuJoCo RK4 step of the same compiled chain (what a MuJoCo user pays; goal: the plant within
// 1.1x of it), and the Bullet and MuJoCo plants' ticks side by side. Built with the benchmarks
// (target engine_bench), not part of ctest: speed is measured here, never asserted in tests.
//
//   build/tests/engine_bench
//   build/tests/engine_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
//
// Arg 0: the PERA (3 joints), arg 1: the bench's 6-joint arm. The plants run with their
// defaults: joint stops on (inside the limits they add nothing), no friction, RK4 at 1 ms.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/mujoco_plant.hpp"
#include "pera/urdf/robot_description.hpp"

namespace {

using pera::Vector;

std::string urdf_path(int arm) {
  return std::string(PERA_SOURCE_DIR) +
         (arm == 0 ? "/assets/pera/pera.urdf" : "/assets/arms/arm6.urdf");
}

// Both sides start again every second of simulated time (the reset's cost, a few us, spread
// over 1000 ticks): under constant torques the arms spin up, and after seconds MuJoCo finds the
// state unstable and resets it (measured: NaN in qacc at 3.4 s), which is not a tick's cost.
constexpr long kTicksPerStart = 1000;

// The start and the torques of every tick: away from the chain's symmetries, within limits.
Vector start(int n) {
  Vector q = Vector::Constant(n, 0.3);
  q(1) = 0.2;
  q(2) = 1.0;
  return q;
}
Vector torques(int n) {
  Vector u(n);
  for (int i = 0; i < n; ++i) u(i) = 0.5 - 0.2 * i;
  return u;
}

// The bare step: the chain compiled by MuJoCo as the plant compiles it (the compiler element,
// no collisions, contacts, limits, friction loss and passive forces off, RK4 at 1 ms), loaded
// from the same in-memory file system, then mj_step with the torques in qfrc_applied.
mjModel* bare_model(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  for (std::size_t b; (b = urdf.find("<collision")) != std::string::npos;) {
    urdf.erase(b, urdf.find("</collision>", b) + 12 - b);
  }
  urdf.insert(urdf.find('>', urdf.find("<robot")) + 1,
              "<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\""
              " inertiafromgeom=\"false\"/></mujoco>");
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "robot.urdf", static_cast<int>(urdf.size()));
  urdf.copy(static_cast<char*>(vfs->filedata[mj_findFileVFS(vfs.get(), "robot.urdf")]),
            urdf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("robot.urdf", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(path + ": " + error);
  m->opt.timestep = 1e-3;
  m->opt.integrator = mjINT_RK4;
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_FRICTIONLOSS | mjDSBL_PASSIVE;
  return m;
}

void BM_BareMuJoCoRk4Step(benchmark::State& state) {
  mjModel* m = bare_model(urdf_path(static_cast<int>(state.range(0))));
  mjData* d = mj_makeData(m);
  const Vector q0 = start(m->nq), u = torques(m->nv);
  long k = 0;
  for (auto _ : state) {
    if (k++ % kTicksPerStart == 0) {
      mj_resetData(m, d);
      for (int i = 0; i < m->nq; ++i) d->qpos[i] = q0(i);
    }
    for (int i = 0; i < m->nv; ++i) d->qfrc_applied[i] = u(i);
    mj_step(m, d);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.SetLabel(std::to_string(m->nv) + " joints");
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_BareMuJoCoRk4Step)->Arg(0)->Arg(1);

template <class Plant>
void measure_plant_tick(benchmark::State& state) {
  const auto description =
      pera::urdf::RobotDescription::load(urdf_path(static_cast<int>(state.range(0))));
  Plant plant(description);
  const int n = plant.dof();
  const Vector u = torques(n);
  long k = 0;
  for (auto _ : state) {
    if (k++ % kTicksPerStart == 0) plant.reset(start(n), Vector::Zero(n));
    plant.step(u, 1e-3);
    benchmark::DoNotOptimize(plant.positions());
  }
  state.SetLabel(std::to_string(n) + " joints");
}

void BM_MuJoCoPlantTick(benchmark::State& state) {
  measure_plant_tick<pera::plant::MuJoCoPlant>(state);
}
BENCHMARK(BM_MuJoCoPlantTick)->Arg(0)->Arg(1);

void BM_BulletPlantTick(benchmark::State& state) {
  measure_plant_tick<pera::plant::BulletPlant>(state);
}
BENCHMARK(BM_BulletPlantTick)->Arg(0)->Arg(1);

// Making a plant: MuJoCo compiles the URDF (a run's make_parts does this once).
void BM_MuJoCoPlantCompile(benchmark::State& state) {
  const auto description =
      pera::urdf::RobotDescription::load(urdf_path(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    pera::plant::MuJoCoPlant plant(description);
    benchmark::DoNotOptimize(plant.dof());
  }
}
BENCHMARK(BM_MuJoCoPlantCompile)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
