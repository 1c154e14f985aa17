// The torque certificate as the app reports it: `pera check --certificate FILE` (the table, the
// YAML file, its numbers against the paper's closed-form gravity torque), the `certificate:`
// block of a run's summary against the run's own recording, the unsaturated law's null, and the
// in-process cache.
#include "pera/io/certificate_report.hpp"
#include "pera/cli/certificate_command.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using testing::scratch;
using testing::slurp;

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

struct Outcome {
  int exit_code;
  std::string out, err;
};

// `pera ARGS`, its streams in files named by this process too (ctest runs this file's tests as
// parallel processes).
Outcome run_pera(const std::string& args, const std::string& tag) {
  const fs::path dir = scratch("certificate", tag + ".streams" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(PERA_BINARY) + " " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

// The paper's constants and the sup of |dV/dq_i| over the torus in closed form (derived in
// tests/controller/torque_certificate_test.cpp): [k1 + k2, k2, k2].
Vector paper_gravity_maximum() {
  const double k1 = (2.9 / 3 + 1.0) * 9.81 * 0.32, k2 = 1.0 * 9.81 * 0.48 / 3;
  Vector v(3);
  v << k1 + k2, k2, k2;
  return v;
}

TEST(CertificateCommand, WritesTheYamlAndPrintsTheTable) {
  const fs::path file = scratch("certificate", "paper_simulation.yaml");
  // One period of the circle: the same feedforward maximum as the 30 s run, a third of the ticks.
  const Outcome o = run_pera(
      "check " + kConfigs + "paper_simulation.yaml --set duration=10 --set metrics.settle_time=0 " +
          "--certificate " + file.string(),
      "check");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("torque certificate of the saturated law"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("largest tube radius"), std::string::npos) << o.out;
  const YAML::Node y = YAML::LoadFile(file.string());
  EXPECT_EQ(y["ticks"].as<long>(), 10001);
  const Vector gravity = paper_gravity_maximum();
  const double limits[] = {18.77, 3.32, 7.72}, alpha[] = {11, 1.7, 6};
  ASSERT_EQ(y["joints"].size(), 3u);
  double smallest = std::numbers::pi;
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node j = y["joints"][i];
    EXPECT_EQ(j["joint"].as<int>(), static_cast<int>(i) + 1);
    EXPECT_EQ(j["limit_Nm"].as<double>(), limits[i]);
    const YAML::Node t = j["terms"];
    EXPECT_EQ(t["alpha_Nm"].as<double>(), alpha[i]);
    // The gravity term is the closed form to the certificate's 1e-6 N m (from above); the bound
    // is the sum of the three terms as written.
    const double g = t["gravity_global_Nm"].as<double>();
    EXPECT_GE(g, gravity(static_cast<Eigen::Index>(i)) - 1e-12);
    EXPECT_LE(g - gravity(static_cast<Eigen::Index>(i)), 1e-6);
    const double bound = j["global_bound_Nm"].as<double>();
    EXPECT_NEAR(bound, g + alpha[i] + t["feedforward_max_Nm"].as<double>(), 1e-12);
    EXPECT_EQ(j["global_certified"].as<bool>(), bound <= limits[i]);
    const double radius = j["tube_radius_rad"].as<double>();
    if (j["global_certified"].as<bool>()) {
      EXPECT_EQ(radius, std::numbers::pi);
    }
    smallest = std::min(smallest, radius);
    EXPECT_LE(j["at_tube_radius"]["bound_Nm"].as<double>(), limits[i]);
  }
  // The paper's simulation gains break the shoulder yaw's limit globally (3.341 > 3.32 N m).
  EXPECT_FALSE(y["joints"][1]["global_certified"].as<bool>());
  EXPECT_EQ(y["tube_radius_rad"].as<double>(), smallest);
  EXPECT_LT(smallest, std::numbers::pi);
}

TEST(CertificateCommand, TheUnsaturatedLawHasNone) {
  const fs::path file = scratch("certificate", "prop1.yaml");
  const Outcome o =
      run_pera("check " + kConfigs + "paper_prop1.yaml --certificate " + file.string(), "prop1");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find("no torque bound"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(file));
}

TEST(CertificateCommand, IsAnOptionOfCheckOnly) {
  const Outcome o =
      run_pera("run " + kConfigs + "paper_simulation.yaml --certificate x.yaml", "run_option");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("--certificate is an option of pera check"), std::string::npos) << o.err;
}

// The summary's figures against the run's own recording: max_error_rad is the largest
// |q_meas - q_d| of any joint at any tick (the recording has every tick: 1 kHz, 1 ms rows),
// stayed_in_tube compares it with the certificate's radius.
void expect_summary_matches_recording(const scenario::Scenario& s, const sim::Result& r) {
  ASSERT_TRUE(r.certificate.has_value());
  const sim::RecordedTable& t = r.trajectory;
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.columns().begin(), t.columns().end(), name) -
                                    t.columns().begin());
  };
  double largest = 0.0;
  for (std::size_t row = 0; row < t.rows(); ++row) {
    for (int j = 1; j <= s.dof(); ++j) {
      const double e = t.at(row, column("q_meas" + std::to_string(j) + "_rad")) -
                       t.at(row, column("q_d" + std::to_string(j) + "_rad"));
      largest = std::max(largest, std::abs(e));
    }
  }
  EXPECT_EQ(r.certificate->max_error, largest);
  ASSERT_TRUE(r.certificate->tube_radius.has_value());
  EXPECT_EQ(*r.certificate->tube_radius, scenario::compile(s)->certificate(false)->tube_radius);
  EXPECT_EQ(*r.certificate->stayed_in_tube, largest <= *r.certificate->tube_radius);
  const std::string summary = io::format_summary_yaml(s, r);
  EXPECT_NE(summary.find("certificate:\n  tube_radius_rad: "), std::string::npos) << summary;
  EXPECT_NE(summary.find("  stayed_in_tube: " +
                         std::string(*r.certificate->stayed_in_tube ? "true" : "false")),
            std::string::npos)
      << summary;
}

TEST(CertificateSummary, ARunReportsItsErrorAgainstTheTube) {
  // The paper's start: q = 0 while q_d(0) = (0, 0, pi/2 - asin(0.2 / 0.48)), 1.14 rad off on the
  // elbow, inside the 1.405 rad tube of the paper's gains.
  scenario::Scenario s = scenario::load_scenario(kConfigs + "paper_simulation.yaml",
                                                 {{"duration=2"}, {"metrics.settle_time=1"}});
  sim::Result r = scenario::run_scenario(s);
  expect_summary_matches_recording(s, r);
  EXPECT_TRUE(*r.certificate->stayed_in_tube);
  // A larger alpha on the shoulder yaw shrinks the tube below that start's error.
  s = scenario::load_scenario(
      kConfigs + "paper_simulation.yaml",
      {{"duration=2"}, {"metrics.settle_time=1"}, {"controller.alpha=[11,1.85,6]"}});
  r = scenario::run_scenario(s);
  expect_summary_matches_recording(s, r);
  EXPECT_LT(*r.certificate->tube_radius, 1.14);
  EXPECT_FALSE(*r.certificate->stayed_in_tube);
}

TEST(CertificateSummary, TheUnsaturatedLawHasNullRadius) {
  const scenario::Scenario s = scenario::load_scenario(
      kConfigs + "paper_prop1.yaml", {{"duration=0.5"}, {"metrics.settle_time=0"}});
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.certificate.has_value());
  EXPECT_FALSE(r.certificate->tube_radius.has_value());
  EXPECT_FALSE(r.certificate->stayed_in_tube.has_value());
  EXPECT_GT(r.certificate->max_error, 0.0);
  const std::string summary = io::format_summary_yaml(s, r);
  EXPECT_NE(summary.find("  tube_radius_rad: null\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("  stayed_in_tube: null\n"), std::string::npos) << summary;
  EXPECT_THROW(scenario::compile(s)->certificate(false), std::invalid_argument);
}

// Computed once per distinct (model, alpha, trajectory, ticks, limits): beta, K_c, R_c and the
// plant do not matter, alpha and the duration do.
TEST(CertificateCache, IsKeyedOnWhatTheCertificateDependsOn) {
  const std::vector<scenario::Override> base{{"duration=1"}, {"metrics.settle_time=0"}};
  auto load = [&](std::vector<scenario::Override> more) {
    std::vector<scenario::Override> o = base;
    o.insert(o.end(), more.begin(), more.end());
    return scenario::load_scenario(kConfigs + "paper_simulation.yaml", o);
  };
  // The certificate lives with the Setups that hold it: while `held` lives, a Setup compiled
  // apart with equal inputs shares its computation (a sweep's runs, a tune's variations).
  const std::shared_ptr<const scenario::Setup> held = scenario::compile(load({}));
  const auto first = held->certificate(false);
  const long computed = scenario::build_counts().certificates.load();
  EXPECT_EQ(scenario::compile(load({}))->certificate(false), first);
  EXPECT_EQ(scenario::compile(load({{"controller.beta=[10,10,10]"}, {"controller.K_c=[2,2,2]"}}))
                ->certificate(false),
            first);
  EXPECT_EQ(scenario::build_counts().certificates.load(), computed);
  EXPECT_NE(scenario::compile(load({{"controller.alpha=[11,1.6,6]"}}))->certificate(false), first);
  EXPECT_NE(scenario::compile(load({{"duration=2"}}))->certificate(false), first);
  EXPECT_NE(scenario::compile(load({{"torque_limits=[18,3.32,7.72]"}}))->certificate(false), first);
  EXPECT_NE(scenario::compile(load({{"trajectory.radius=0.1"}}))->certificate(false), first);
  EXPECT_NE(scenario::compile(load({{"controller.parameters.m2=1.1"}}))->certificate(false), first);
  // The one with bounds is kept apart from the radii (it may decide more: docs/
  // torque_certificate.md), so a run's summary never depends on what else was computed; on the
  // paper's model both decide every joint and give the same radius.
  const std::shared_ptr<const scenario::Setup> with_bounds =
      scenario::compile(load({{"duration=0.5"}}));
  const auto full = with_bounds->certificate(true);
  EXPECT_EQ(with_bounds->certificate(true), full);
  const auto radii = with_bounds->certificate(false);
  EXPECT_NE(radii, full);
  EXPECT_EQ(radii->tube_radius, full->tube_radius);
  EXPECT_EQ(scenario::compile(load({{"duration=0.5"}}))->certificate(false), radii);
}

// A stopped certificate is no result: the Setup returns it marked interrupted and does not keep
// it, so the next caller, of this Setup or of one that shares its slot, computes the real one;
// a certificate already kept is returned whatever the flag (there is nothing left to stop).
TEST(CertificateCache, KeepsNoStoppedCertificate) {
  // An alpha no other test uses: this slot is this test's, empty at the start.
  const std::vector<scenario::Override> o{
      {"duration=0.5"}, {"metrics.settle_time=0"}, {"controller.alpha=[10.5,1.5,5.5]"}};
  const std::shared_ptr<const scenario::Setup> setup =
      scenario::compile(scenario::load_scenario(kConfigs + "paper_simulation.yaml", o));
  const std::atomic<bool> stop{true};
  for (const bool bounds : {false, true}) {
    const auto stopped = setup->certificate(bounds, &stop);
    EXPECT_TRUE(stopped->interrupted);
    EXPECT_TRUE(stopped->joints.empty());
    const auto real = setup->certificate(bounds);
    EXPECT_NE(real, stopped);
    EXPECT_FALSE(real->interrupted);
    EXPECT_EQ(real->joints.size(), 3u);
    EXPECT_EQ(setup->certificate(bounds, &stop), real);
  }
  EXPECT_GT(setup->certificate_seconds(), 0.0);
}

// A run whose loop was stopped does not wait for its certificate either: the summary has no
// radius and says why (the loop's status is the loop's: interrupted at its first tick).
TEST(CertificateSummary, AStoppedRunsCertificateIsNotComputed) {
  const scenario::Scenario s = scenario::load_scenario(
      kConfigs + "paper_simulation.yaml",
      {{"duration=0.5"}, {"metrics.settle_time=0"}, {"controller.alpha=[10.4,1.5,5.5]"}});
  const std::shared_ptr<const scenario::Setup> setup = scenario::compile(s);
  scenario::RunParts parts = setup->make_parts();
  sim::RunSettings settings = scenario::run_settings(s);
  const std::atomic<bool> stop{true};
  settings.stop = &stop;
  const sim::Result r = scenario::run_scenario(*setup, parts, settings);
  EXPECT_TRUE(r.status.interrupted);
  EXPECT_FALSE(r.status.interrupted_after_loop);
  ASSERT_TRUE(r.certificate.has_value());
  EXPECT_TRUE(r.certificate->interrupted);
  EXPECT_FALSE(r.certificate->tube_radius.has_value());
  const std::string summary = io::format_summary_yaml(s, r);
  EXPECT_NE(summary.find("  tube_radius_rad: null\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("  note: \"not computed: interrupted\"\n"), std::string::npos) << summary;
}

}  // namespace
}  // namespace pera::tests
