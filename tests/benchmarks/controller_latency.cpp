// Tail latency of PassivityController::update(), the number a real 1 kHz loop cares about: each
// of 10^6 calls is timed on its own with steady_clock (the two clock reads, ~20-40 ns, are
// included), and the median, the 99.9th percentile and the maximum are printed, per set-up:
//   - the paper simulation (paper model, the paper's gains, circle r = 0.2 m, T = 10 s, 1 kHz);
//   - the same law on the rigid-chain model of assets/pera/pera.urdf;
//   - stress: a 100 s gap before every tick (the stiff x_c path), R_c = 1e6 at 1 kHz and with
//     100 s gaps, and a latched fault.
// Not part of ctest (timings are never asserted): build/tests/controller_latency
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pera/control/passivity_controller.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace {

using pera::Vector;

Vector vec3(double a, double b, double c) {
  Vector v(3);
  v << a, b, c;
  return v;
}

pera::control::PassivityGains paper_gains() {
  pera::control::PassivityGains g;
  g.alpha = vec3(11, 1.7, 6);
  g.beta = vec3(40, 30, 30);
  g.k_c = vec3(1, 2, 0.1);
  g.r_c = vec3(0.4, 0.11, 0.5);
  return g;
}

constexpr long kCalls = 1000000;

struct Case {
  std::string name;
  std::shared_ptr<const pera::model::RobotModel> model;
  pera::control::PassivityGains gains;
  double gap = 1e-3;  ///< time between ticks [s]
  bool faulted = false;
};

void run(const Case& c, std::vector<long>& ns) {
  auto circle = std::make_shared<pera::planning::CircleTrajectory>(0.2, 10.0, 0.48);
  pera::control::PassivityOptions options;
  options.nominal_period = 1e-3;
  pera::control::PassivityController controller(c.model, circle, c.gains, vec3(18.77, 3.32, 7.72),
                                                Vector::Zero(3), options);
  // The measured q: the desired one plus a fixed offset (the law's cost does not depend on how
  // good the tracking is), precomputed so that only update() is timed.
  const Vector offset = vec3(0.01, -0.005, 0.02);
  std::vector<Vector> q(10000);  // one circle period at 1 kHz
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = circle->sample(static_cast<double>(j) * c.gap).q + offset;
  }
  if (c.faulted) q[0](1) = std::numeric_limits<double>::quiet_NaN();
  double checksum = 0.0;
  for (long k = 0; k < kCalls; ++k) {
    const double t = static_cast<double>(k) * c.gap;
    const Vector& qk = q[static_cast<std::size_t>(k) % q.size()];
    const auto start = std::chrono::steady_clock::now();
    const pera::control::ControlOutput& out = controller.update(t, qk);
    const auto stop = std::chrono::steady_clock::now();
    checksum += out.torque(0);
    ns[static_cast<std::size_t>(k)] =
        std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count();
  }
  std::sort(ns.begin(), ns.end());
  auto at = [&](double fraction) {
    return ns[std::min(ns.size() - 1, static_cast<std::size_t>(fraction * ns.size()))];
  };
  std::printf("%-48s %9.2f %9.2f %9.2f   (status %s, checksum %.3g)\n", c.name.c_str(),
              at(0.5) * 1e-3, at(0.999) * 1e-3, ns.back() * 1e-3,
              pera::control::to_string(controller.update(kCalls * c.gap, q[0]).status), checksum);
}

}  // namespace

int main() {
  const auto paper = std::make_shared<pera::model::PaperModel>();
  const auto urdf_model = pera::urdf::make_urdf_robot_model(
      pera::urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"));
  pera::control::PassivityGains stiff = paper_gains();
  stiff.r_c = vec3(1e6, 1e6, 1e6);

  std::vector<Case> cases;
  cases.push_back({"paper model, 1 kHz", paper, paper_gains()});
  cases.push_back({"urdf rigid chain (pera.urdf), 1 kHz", urdf_model, paper_gains()});
  cases.push_back({"paper model, 100 s before every tick", paper, paper_gains(), 100.0});
  cases.push_back({"paper model, R_c = 1e6, 1 kHz", paper, stiff});
  cases.push_back({"paper model, R_c = 1e6, 100 s before every tick", paper, stiff, 100.0});
  cases.push_back({"paper model, latched fault (NaN at tick 0)", paper, paper_gains(), 1e-3, true});

  std::printf("%d calls of update() per case, times in microseconds\n", static_cast<int>(kCalls));
  std::printf("%-48s %9s %9s %9s\n", "case", "median", "p99.9", "max");
  std::vector<long> ns(static_cast<std::size_t>(kCalls));
  for (const Case& c : cases) run(c, ns);
  return 0;
}
