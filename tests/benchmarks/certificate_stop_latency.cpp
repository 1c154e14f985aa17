// How soon the torque certificate stops once its stop flag is set (issue 19: within well under
// a second of SIGINT / SIGTERM). For each scenario, the certificate (with bounds, the slower
// kind: `pera check --certificate`) is started in a thread and the flag set after a delay; the
// time from setting the flag to the certificate's return is the stop latency, which is at most
// the gap between two reads of the flag plus the unwinding. The delays spread over the
// certificate's phases (feedforward, global decisions, bisection of the tube radius, bounds);
// the largest latency over them is printed, with the median.
//   build/tests/certificate_stop_latency [SCENARIO.yaml ...]
// (default: tests/scenarios/chain7_hold.yaml and configs/paper_simulation.yaml). Not part of
// ctest: timings are never asserted.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "pera/analysis/torque_certificate.hpp"
#include "pera/model/rigid_chain_model.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/setup.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// The global region the Setup uses (setup.cpp): a URDF chain's limit box, else the torus.
pera::analysis::JointBox region_of(const pera::model::RobotModel& m) {
  if (const auto* c = dynamic_cast<const pera::model::RigidChainModel*>(&m)) {
    const pera::model::JointLimits& l = c->parameters().limits;
    if (l.lower.size() == m.dof() && l.upper.size() == m.dof()) {
      return pera::analysis::JointBox::revolute_limits(l.lower, l.upper);
    }
  }
  return pera::analysis::JointBox::torus(m.dof());
}

void measure(const std::string& path) {
  const auto setup = pera::scenario::load_setup(path, {});
  const pera::scenario::Scenario& s = setup->scenario();
  pera::analysis::TorqueCertificateSettings settings;
  settings.alpha = s.controller.gains.alpha;
  settings.torque_limit = s.torque_limits;
  settings.control_period = s.control_period;
  settings.periods = s.periods();
  settings.bounds = true;
  const pera::analysis::JointBox region = region_of(*setup->controller_model());
  std::vector<double> latencies;
  int finished_first = 0;
  for (const double delay :
       {0.0, 0.001, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0}) {
    std::atomic<bool> stop{false};
    settings.stop = &stop;
    std::atomic<bool> done{false};
    Clock::time_point returned;
    bool interrupted = false;
    std::thread worker([&] {
      const pera::analysis::TorqueCertificate c = pera::analysis::certify_torque_limits(
          *setup->controller_model(), *setup->trajectory(), region, settings);
      returned = Clock::now();
      interrupted = c.interrupted;
      done.store(true);
    });
    const auto deadline = Clock::now() + std::chrono::duration<double>(delay);
    while (Clock::now() < deadline && !done.load()) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const Clock::time_point set = Clock::now();
    stop.store(true);
    worker.join();
    if (!interrupted) {
      ++finished_first;
      continue;
    }
    latencies.push_back(std::chrono::duration<double>(returned - set).count());
  }
  std::sort(latencies.begin(), latencies.end());
  std::printf("%s (%d joints, %ld ticks): %zu stops", s.name.c_str(), s.dof(), s.periods() + 1,
              latencies.size());
  if (!latencies.empty()) {
    std::printf(", latency median %.3f ms, max %.3f ms", 1e3 * latencies[latencies.size() / 2],
                1e3 * latencies.back());
  }
  std::printf(", %d finished before the stop\n", finished_first);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> paths(argv + 1, argv + argc);
  if (paths.empty()) {
    paths = {std::string(PERA_SOURCE_DIR) + "/tests/scenarios/chain7_hold.yaml",
             std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml"};
  }
  try {
    for (const std::string& p : paths) measure(p);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "certificate_stop_latency: %s\n", e.what());
    return 1;
  }
  return 0;
}
