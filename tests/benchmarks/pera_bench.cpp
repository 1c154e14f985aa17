// Where the time of a simulation goes. Built with the project (target pera_bench), not part of
// ctest: speed is measured here, never asserted in tests.
//
//   build/tests/pera_bench                       all benchmarks
//   build/tests/pera_bench --benchmark_filter=Tick
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "../model/test_chains.hpp"
#include "pera/cli/check_report.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/control/port_hamiltonian.hpp"
#include "pera/io/run_output.hpp"
#include "pera/model/equations_of_motion.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/scenario/loop_check.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/studies/run_comparison.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace {

using pera::Vector;

const std::string kPaper = std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml";

pera::scenario::Scenario paper_scenario(std::vector<pera::scenario::Override> overrides = {}) {
  return pera::scenario::load_scenario(kPaper, overrides);
}

// The paper model's feedforward alone: the closed form the law uses (arg 0) against the
// port-Hamiltonian formula (AutoDiff derivatives of M, Cholesky, brackets; arg 1), which the law
// used before and the tests keep as the reference.
void BM_Feedforward(benchmark::State& state) {
  const pera::model::PaperModel model;
  const pera::planning::CircleTrajectory circle(0.2, 10.0, 0.48);
  const bool closed_form = state.range(0) == 0;
  double t = 0.0;
  for (auto _ : state) {
    const auto d = circle.sample(t);
    if (closed_form) {
      benchmark::DoNotOptimize(pera::control::feedforward_torque(model, d.q, d.q_dot, d.q_ddot));
    } else {
      benchmark::DoNotOptimize(
          pera::control::port_hamiltonian_feedforward_torque(model, d.q, d.q_dot, d.q_ddot));
    }
    t += 1e-3;
  }
  state.SetLabel(closed_form ? "closed form" : "port-Hamiltonian (AutoDiff)");
}
BENCHMARK(BM_Feedforward)->Arg(0)->Arg(1);

// u_ff on rigid chains: recursive Newton-Euler (what the law uses on them; arg 0) against the
// port-Hamiltonian formula from AutoDiff derivatives of M (arg 1), on the PERA URDF's 3-joint
// chain and a 6-joint chain of primitive solids (tests/model/test_chains.hpp).
void measure_chain_feedforward(benchmark::State& state, const pera::model::RigidChainModel& model) {
  const int n = model.dof();
  const bool rnea = state.range(0) == 0;
  Vector q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    q(i) = 0.3 + 0.1 * i;
    qd(i) = 0.5 - 0.2 * i;
    qdd(i) = -1.0 + 0.4 * i;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    if (rnea) {
      benchmark::DoNotOptimize(pera::control::feedforward_torque(model, q, qd, qdd));
    } else {
      benchmark::DoNotOptimize(
          pera::control::port_hamiltonian_feedforward_torque(model, q, qd, qdd));
    }
  }
  state.SetLabel(std::to_string(n) + " joints, " + (rnea ? "RNEA" : "AutoDiff"));
}
void BM_FeedforwardPeraChain(benchmark::State& state) {
  const auto model = pera::urdf::make_urdf_robot_model(
      pera::urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"));
  measure_chain_feedforward(state, *model);
}
BENCHMARK(BM_FeedforwardPeraChain)->Arg(0)->Arg(1);
void BM_FeedforwardSixJointChain(benchmark::State& state) {
  measure_chain_feedforward(state, pera::model::testing::six_dof_chain());
}
BENCHMARK(BM_FeedforwardSixJointChain)->Arg(0)->Arg(1);

// One controller update at 1 kHz: x_c integration, trajectory, u_ff, gravity, clamping; with the
// paper's model (arg 0, paper_simulation) or the URDF's rigid chain (arg 1, bullet_urdf_model).
void BM_ControllerUpdate(benchmark::State& state) {
  const pera::scenario::Scenario s =
      state.range(0) == 0 ? paper_scenario()
                          : pera::scenario::load_scenario(std::string(PERA_SOURCE_DIR) +
                                                          "/configs/bullet_urdf_model.yaml");
  auto controller = pera::scenario::compile(s)->make_controller();
  Vector q(3);
  q << 0.01, 0.02, 1.1;
  long k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller->update(static_cast<double>(k++) * 1e-3, q));
  }
  state.SetLabel(state.range(0) == 0 ? "paper model" : "urdf model");
}
BENCHMARK(BM_ControllerUpdate)->Arg(0)->Arg(1);

// One 1 ms RK4 step of the paper-model plant (four evaluations of M, C v and gravity).
void BM_ModelPlantStep(benchmark::State& state) {
  auto plant = pera::scenario::compile(paper_scenario())->make_plant();
  Vector q0(3), u(3);
  q0 << 0.3, 0.2, 1.0;
  u << 0.5, -0.1, 0.2;
  plant->reset(q0, Vector::Zero(3));
  for (auto _ : state) {
    plant->step(u, 1e-3);
    benchmark::DoNotOptimize(plant->positions());
  }
}
BENCHMARK(BM_ModelPlantStep);

// Runs 1 s of a scenario per iteration, recording every tick, and reports the time per tick
// (controller + plant + metrics + Lyapunov + row) as seconds with an SI prefix: 1.7u is 1.7 us.
void measure_closed_loop_ticks(benchmark::State& state, const std::string& file,
                               bool lyapunov = true) {
  pera::scenario::Scenario s = pera::scenario::load_scenario(
      file, {{"duration=1"},
             {"metrics.settle_time=0"},
             {std::string("output.lyapunov=") + (lyapunov ? "true" : "false")}});
  s.output.decimation = 1;
  const auto setup = pera::scenario::compile(s);
  const auto trajectory = setup->trajectory();
  auto plant = setup->make_plant();
  auto controller = setup->make_controller();
  const pera::sim::RunSettings settings = pera::scenario::run_settings(s);
  long ticks = 0;
  for (auto _ : state) {
    const auto r = pera::sim::simulate(*plant, *controller, *trajectory, s.q0, s.q_dot0, settings);
    ticks += r.metrics.ticks;
    benchmark::DoNotOptimize(r.trajectory.rows());
  }
  state.counters["s_per_tick"] = benchmark::Counter(
      static_cast<double>(ticks), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The paper scenario on the model plant.
void BM_ClosedLoopTick(benchmark::State& state) { measure_closed_loop_ticks(state, kPaper); }
BENCHMARK(BM_ClosedLoopTick)->Unit(benchmark::kMillisecond);

// Formatting the recorded rows as CSV, per row (31 numbers at 3 joints).
void BM_CsvFormatting(benchmark::State& state) {
  const pera::sim::Result r =
      pera::scenario::run_scenario(paper_scenario({{"duration=1"}, {"metrics.settle_time=0"}}));
  for (auto _ : state) {
    benchmark::DoNotOptimize(pera::io::format_trajectory_csv(r.trajectory));
  }
  state.counters["s_per_row"] = benchmark::Counter(
      static_cast<double>(r.trajectory.rows()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CsvFormatting)->Unit(benchmark::kMillisecond);

// pera compare on 30 s at 1 kHz (30001 rows of 31 numbers, 16.8 MB of trajectory.csv): reading
// one run folder (its YAML files, its scenario as a spec, the CSV parsed), and the difference
// of two read runs. The folder is the 30 s paper simulation, written once into a temporary
// folder.
const std::string& compare_run_folder() {
  static const std::string dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                    ("pera_bench_compare_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    const pera::scenario::Scenario s = paper_scenario();
    pera::io::write_run_folder(d.string(), s, pera::scenario::run_scenario(s));
    return d.string();
  }();
  return dir;
}
void BM_CompareReadRunFolder(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(pera::studies::read_compared_run(compare_run_folder()).rows());
  }
}
BENCHMARK(BM_CompareReadRunFolder)->Unit(benchmark::kMillisecond);
void BM_CompareDifference(benchmark::State& state) {
  const pera::studies::ComparedRun a = pera::studies::read_compared_run(compare_run_folder());
  for (auto _ : state) {
    benchmark::DoNotOptimize(pera::studies::compare_runs(a, a, 1e-9).joints.data());
  }
}
BENCHMARK(BM_CompareDifference)->Unit(benchmark::kMillisecond);

// Whole runs of a scenario, the loop only (not setup or file output), and their real-time factor.
void measure_whole_runs(benchmark::State& state, const pera::scenario::Scenario& s) {
  double wall = 0.0;
  for (auto _ : state) {
    const auto r = pera::scenario::run_scenario(s);
    wall += r.wall_time_s;
    benchmark::DoNotOptimize(r.metrics.ticks);
  }
  state.counters["real_time_factor"] = s.duration * static_cast<double>(state.iterations()) / wall;
}

// The whole paper_simulation run (30 s simulated, 30001 ticks).
void BM_PaperSimulationRun(benchmark::State& state) { measure_whole_runs(state, paper_scenario()); }
BENCHMARK(BM_PaperSimulationRun)->Unit(benchmark::kMillisecond);

// The same run on a Setup compiled once, as pera.run(s) runs a pera.Scenario (docs/python.md,
// the overhead's measurement): the parts, the loop, the rows kept, the summary's certificate
// kept from the warm-up run. CPU time of the whole process, as Python's time.process_time.
void BM_PaperSimulationSetupRun(benchmark::State& state) {
  const auto setup = pera::scenario::compile(paper_scenario());
  benchmark::DoNotOptimize(pera::scenario::run_scenario(*setup).metrics.ticks);  // the warm-up
  for (auto _ : state) {
    const auto r = pera::scenario::run_scenario(*setup);
    benchmark::DoNotOptimize(r.metrics.ticks);
  }
}
BENCHMARK(BM_PaperSimulationSetupRun)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// One bare 1 ms Bullet physics step of the PERA multibody (torques added, one internal step,
// state read back), semi-implicit Euler (arg 0) and RK4 (arg 1).
void BM_BulletStep(benchmark::State& state) {
  const auto description =
      pera::urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf");
  pera::plant::BulletPlantOptions o;
  o.integrator = state.range(0) == 0 ? pera::plant::BulletIntegrator::kSemiImplicitEuler
                                     : pera::plant::BulletIntegrator::kRk4;
  pera::plant::BulletPlant plant(description, o);
  Vector q0(3), u(3);
  q0 << 0.3, 0.2, 1.0;
  u << 0.5, -0.1, 0.2;
  plant.reset(q0, Vector::Zero(3));
  for (auto _ : state) {
    plant.step(u, 1e-3);
    benchmark::DoNotOptimize(plant.positions());
  }
  state.SetLabel(state.range(0) == 0 ? "euler" : "rk4");
}
BENCHMARK(BM_BulletStep)->Arg(0)->Arg(1);

// The cost of the joint stops on a 1 ms RK4 Bullet step: limits off (arg 0), on with the joints
// inside their limits (arg 1: the free swing of BM_BulletStep's start, no torque), on with the
// elbow pressed into its 2.8 rad stop at full effort (arg 2: the stop torque every step).
void BM_BulletStepJointStops(benchmark::State& state) {
  const auto description =
      pera::urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf");
  pera::plant::BulletPlantOptions o;
  o.joint_limits = state.range(0) != 0;
  pera::plant::BulletPlant plant(description, o);
  const bool pressed = state.range(0) == 2;
  Vector q0(3), u(3);
  if (pressed) {
    q0 << 0.0, 0.0, 2.8005;
    u << 0.0, 0.0, 7.72;
  } else {
    q0 << 0.3, 0.2, 1.0;
    u << 0.0, 0.0, 0.0;
  }
  // Restart every 1000 steps, so that the free swing stays a 1 s swing (no limit reached) and
  // the pressed elbow stays pressed.
  long k = 0;
  plant.reset(q0, Vector::Zero(3));
  for (auto _ : state) {
    if (++k % 1000 == 0) plant.reset(q0, Vector::Zero(3));
    plant.step(u, 1e-3);
    benchmark::DoNotOptimize(plant.positions());
  }
  const char* labels[] = {"limits off", "limits on, inside", "limits on, in contact"};
  state.SetLabel(labels[state.range(0)]);
}
BENCHMARK(BM_BulletStepJointStops)->Arg(0)->Arg(1)->Arg(2);

// What the stops add to a physics step by themselves: their torque and the contact record's
// penetration, for the PERA's three joints, one of them in contact.
void BM_JointStopTorque(benchmark::State& state) {
  const auto description =
      pera::urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf");
  const auto stops = pera::plant::JointStops::from_description(description, 1e-3);
  Vector q(3), v(3);
  q << 0.3, 0.2, 2.81;
  v << 0.1, -0.2, 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(stops.torque(q, v));
    benchmark::DoNotOptimize(stops.penetration(q));
  }
}
BENCHMARK(BM_JointStopTorque);

const std::string kBulletPaper = std::string(PERA_SOURCE_DIR) + "/configs/bullet_paper_model.yaml";

// Closed-loop ticks on the Bullet plant (controller + plant + metrics + Lyapunov + a recorded
// row every tick), from 1 s of bullet_paper_model (first arg 0) or bullet_urdf_model (1), with
// the Lyapunov function H_J evaluated every tick (second arg 1, the default output.lyapunov) or
// not (0). Compare with BM_BulletStep/1, the bare RK4 step of the same chain.
void BM_BulletClosedLoopTick(benchmark::State& state) {
  const std::string file = state.range(0) == 0
                               ? kBulletPaper
                               : std::string(PERA_SOURCE_DIR) + "/configs/bullet_urdf_model.yaml";
  const bool lyapunov = state.range(1) != 0;
  measure_closed_loop_ticks(state, file, lyapunov);
  state.SetLabel(std::string(state.range(0) == 0 ? "paper model" : "urdf model") +
                 (lyapunov ? "" : ", no H_J"));
}
BENCHMARK(BM_BulletClosedLoopTick)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

// The whole bullet_paper_model run (30 s simulated, 30001 ticks).
void BM_BulletPaperModelRun(benchmark::State& state) {
  measure_whole_runs(state, pera::scenario::load_scenario(kBulletPaper));
}
BENCHMARK(BM_BulletPaperModelRun)->Unit(benchmark::kMillisecond);

// What `pera check` costs beyond starting the process, per config (arg: index below): the
// loader's stages (parse, resolve, validate: the budget and cost checks included), the cost
// report (it builds a controller), and the build stage (plant, controller, trajectory: Bullet
// plants load their meshes).
const char* const kCheckConfigs[] = {"paper_simulation", "paper_prop1", "bullet_paper_model",
                                     "bullet_urdf_model", "bullet_experiment"};
std::string check_config(const benchmark::State& state) {
  return std::string(PERA_SOURCE_DIR) + "/configs/" + kCheckConfigs[state.range(0)] + ".yaml";
}
void BM_CheckLoad(benchmark::State& state) {
  const std::string file = check_config(state);
  for (auto _ : state) benchmark::DoNotOptimize(pera::scenario::load_scenario(file));
  state.SetLabel(kCheckConfigs[state.range(0)]);
}
BENCHMARK(BM_CheckLoad)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
void BM_CheckReport(benchmark::State& state) {
  const auto setup = pera::scenario::load_setup(check_config(state));
  for (auto _ : state) benchmark::DoNotOptimize(pera::cli::check_report(*setup));
  state.SetLabel(kCheckConfigs[state.range(0)]);
}
BENCHMARK(BM_CheckReport)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
void BM_CheckBuilds(benchmark::State& state) {
  const auto setup = pera::scenario::load_setup(check_config(state));
  for (auto _ : state) pera::scenario::check_builds(*setup);
  state.SetLabel(kCheckConfigs[state.range(0)]);
}
BENCHMARK(BM_CheckBuilds)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

// The per-joint loop analysis `pera check` prints and every run's summary carries
// (docs/loop_analysis.md): 3 joints (the experiment on Bullet: its plant's URDF model is built
// each time) and 7 (the chain7 hold, gains: auto).
const char* const kLoopConfigs[] = {"configs/bullet_experiment.yaml",
                                    "tests/scenarios/chain7_hold.yaml"};
void BM_LoopAnalysis(benchmark::State& state) {
  const auto setup =
      pera::scenario::load_setup(std::string(PERA_SOURCE_DIR) + "/" + kLoopConfigs[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(pera::scenario::loop_analysis(*setup));
  state.SetLabel(kLoopConfigs[state.range(0)]);
}
BENCHMARK(BM_LoopAnalysis)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
