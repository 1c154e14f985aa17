// Compile once (setup.hpp): what a Setup holds is built once per command, whatever the command
// does with it. Each test runs the pera binary as a user does, with PERA_BUILD_COUNTS set, and
// reads the counts it prints at exit. The expected counts are exact: one build more is the
// defect this guards against (before the Setup, a Cartesian run solved the inverse kinematics 3
// times, a check with the certificate 7).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/setup.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PERA_SOURCE_DIR;
const std::string kNoPictures =
    " --set output.snapshots=false --set output.figures=false --set output.video=false";

// Runs pera with `arguments`; the build counts it printed (name -> count), and its exit code.
std::map<std::string, long> counts_of(const std::string& name, const std::string& arguments,
                                      int& exit_code) {
  const fs::path dir = testing::scratch("compile_once", name);
  fs::create_directories(dir);
  const fs::path err = dir / "stderr.txt";
  const std::string command = "cd " + dir.string() + " && PERA_BUILD_COUNTS=1 " +
                              std::string(PERA_BINARY) + " " + arguments + " >/dev/null 2>" +
                              err.string();
  exit_code = WEXITSTATUS(std::system(command.c_str()));
  std::map<std::string, long> counts;
  std::istringstream text(testing::slurp(err));
  for (std::string line; std::getline(text, line);) {
    if (line.rfind("pera build counts:", 0) != 0) continue;
    std::istringstream fields(line.substr(18));
    std::string key;
    long value = 0;
    while (fields >> key >> value) counts[key] = value;
  }
  EXPECT_EQ(counts.size(), 5u) << "no build counts from: " << command << "\n"
                               << testing::slurp(err);
  return counts;
}

TEST(CompileOnce, ACartesianRunSolvesItsInverseKinematicsOnce) {
  int rc = 0;
  const auto c = counts_of("cartesian_run",
                           "run " + kSource + "/configs/examples/pera_cartesian_waypoints.yaml" +
                               " --out run --quiet" + kNoPictures,
                           rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(c.at("inverse_kinematics"), 1);
  EXPECT_EQ(c.at("target_trajectories"), 1);
  EXPECT_EQ(c.at("certificates"), 1);  // the summary's tube radius
  EXPECT_EQ(c.at("robot_models"), 2);  // the controller's and the model plant's
}

TEST(CompileOnce, AnAutoGainsRunDesignsOnce) {
  int rc = 0;
  const auto c = counts_of(
      "auto_run",
      "run " + kSource + "/configs/arms/arm6_circle.yaml --out run --quiet" + kNoPictures, rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(c.at("inverse_kinematics"), 1);
  EXPECT_EQ(c.at("gain_designs"), 1);
  EXPECT_EQ(c.at("certificates"), 1);
}

// An offset start (q0 from the path's first sample), designed gains and the certificate's table:
// the case that built the inverse kinematics 7 times and the certificate twice.
TEST(CompileOnce, ACheckWithTheCertificateComputesItOnce) {
  const fs::path dir = testing::scratch("compile_once", "offset_scenario");
  fs::create_directories(dir);
  std::ifstream in(kSource + "/configs/examples/pera_cartesian_circle.yaml");
  std::ofstream out(dir / "offset.yaml");
  for (std::string line; std::getline(in, line);) {
    // An offset start instead of q (which the approach needs, so no approach), designed gains.
    if (line.rfind("initial_state:", 0) == 0) {
      out << "initial_state:\n  q_offset_from_desired: [0.01, 0.0, 0.0]\n";
      std::getline(in, line);  // its q
      continue;
    }
    if (line.find("approach_duration") != std::string::npos) continue;
    if (line.rfind("  alpha:", 0) == 0) {
      out << "  gains: auto\n";
      continue;
    }
    if (line.rfind("  beta:", 0) == 0 || line.rfind("  K_c:", 0) == 0 ||
        line.rfind("  R_c:", 0) == 0) {
      continue;
    }
    out << line << "\n";
  }
  out.close();
  int rc = 0;
  const auto c = counts_of(
      "offset_check", "check " + (dir / "offset.yaml").string() + " --certificate cert.yaml", rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(c.at("inverse_kinematics"), 1);
  EXPECT_EQ(c.at("gain_designs"), 1);
  EXPECT_EQ(c.at("certificates"), 1);
  EXPECT_TRUE(fs::exists(dir.parent_path() / "offset_check" / "cert.yaml"));
}

// A sweep over controller.beta changes nothing the trajectory depends on: every run shares the
// base's path (and, alpha unchanged, its certificate).
TEST(CompileOnce, ASweepOverBetaSolvesTheInverseKinematicsOnceInAll) {
  const fs::path dir = testing::scratch("compile_once", "beta_sweep");
  fs::create_directories(dir);
  {
    std::ofstream sweep(dir / "sweep.yaml");
    sweep << "base: " << kSource << "/configs/examples/pera_cartesian_waypoints.yaml\n"
          << "parameters:\n  - key: controller.beta\n    values: [[400, 100, 120], "
             "[300, 100, 120], [500, 100, 120], [400, 80, 120], [400, 100, 150]]\n";
  }
  int rc = 0;
  const auto c =
      counts_of("beta_sweep_run",
                "sweep " + (dir / "sweep.yaml").string() + " --out out --quiet --threads 2", rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(c.at("inverse_kinematics"), 1);
  EXPECT_EQ(c.at("certificates"), 1);
}

// In process: compile(spec, previous) shares the parts whose inputs are equal, and only those.
TEST(CompileOnce, ARecompileSharesOnlyWhatItsInputsLeaveEqual) {
  const std::string file = kSource + "/configs/examples/pera_cartesian_waypoints.yaml";
  const auto base = scenario::load_setup(file);
  const auto beta = scenario::load_setup(file, {{"controller.beta=[300, 100, 120]"}}, base.get());
  EXPECT_EQ(beta->trajectory(), base->trajectory());
  EXPECT_EQ(beta->controller_model(), base->controller_model());
  const auto moved = scenario::load_setup(file, {{"trajectory.times=[0, 3, 6, 9]"}}, base.get());
  EXPECT_NE(moved->trajectory(), base->trajectory());
  const auto heavier = scenario::load_setup(file, {{"controller.parameters.m2=1.2"}}, base.get());
  EXPECT_NE(heavier->trajectory(), base->trajectory());  // the IK is the model's
}

}  // namespace
}  // namespace pera::tests
