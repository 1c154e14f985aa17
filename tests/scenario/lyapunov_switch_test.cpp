// output.lyapunov: false skips the per-tick Lyapunov function H_J and changes nothing else. The
// run with it off must be the run with it on, bit for bit, except the H_J column (left out, as
// output.columns without H_J) and the summary's lyapunov section (null); a bad value is a
// one-line error naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

scenario::Scenario scenario(const std::string& config, bool lyapunov) {
  return scenario::load_scenario(
      kConfigs + config, {{"duration=1"},
                          {"metrics.settle_time=0.5"},
                          {std::string("output.lyapunov=") + (lyapunov ? "true" : "false")}});
}

// The summary without its lyapunov section (from "lyapunov:" to the next top-level key).
std::string without_lyapunov_section(const std::string& summary) {
  const std::size_t start = summary.find("\nlyapunov:");
  if (start == std::string::npos) return summary;
  std::size_t end = summary.find('\n', start + 1);
  while (end != std::string::npos && end + 1 < summary.size() && summary[end + 1] == ' ') {
    end = summary.find('\n', end + 1);
  }
  return summary.substr(0, start) + (end == std::string::npos ? "" : summary.substr(end));
}

// The paper's model on the model plant and the URDF chain on Bullet (the two controller model
// paths: port-Hamiltonian u_ff and recursive Newton-Euler u_ff).
TEST(LyapunovSwitch, OffIsTheSameRunWithoutHJ) {
  for (const char* config : {"paper_simulation.yaml", "bullet_urdf_model.yaml"}) {
    const scenario::Scenario on_s = scenario(config, true), off_s = scenario(config, false);
    EXPECT_TRUE(on_s.output.lyapunov);
    EXPECT_FALSE(off_s.output.lyapunov);
    const sim::Result on = scenario::run_scenario(on_s), off = scenario::run_scenario(off_s);
    ASSERT_TRUE(on.status.completed && off.status.completed) << config;
    ASSERT_EQ(on.trajectory.rows(), off.trajectory.rows());
    // H_J is the last column: without it, the same columns in the same order.
    const std::size_t h = on.trajectory.column_index("H_J");
    ASSERT_EQ(h + 1, on.trajectory.cols());
    ASSERT_EQ(off.trajectory.cols(), h);
    EXPECT_THROW(off.trajectory.column_index("H_J"), std::out_of_range);
    for (std::size_t r = 0; r < on.trajectory.rows(); ++r) {
      for (std::size_t c = 0; c < off.trajectory.cols(); ++c) {
        ASSERT_EQ(on.trajectory.columns()[c], off.trajectory.columns()[c]);
        // Bit for bit: H_J is a diagnostic outside the loop, so nothing else may depend on it.
        ASSERT_EQ(on.trajectory.at(r, c), off.trajectory.at(r, c))
            << config << " row " << r << " " << on.trajectory.columns()[c];
      }
      ASSERT_TRUE(std::isfinite(on.trajectory.at(r, h))) << config << " row " << r;
    }
    EXPECT_TRUE(on.metrics.lyapunov_recorded);
    EXPECT_FALSE(off.metrics.lyapunov_recorded);
    EXPECT_FALSE(off.metrics.lyapunov_initial.has_value());

    const std::string on_yaml = io::format_summary_yaml(on_s, on);
    const std::string off_yaml = io::format_summary_yaml(off_s, off);
    EXPECT_NE(on_yaml.find("\nlyapunov:\n  initial_J: "), std::string::npos) << on_yaml;
    EXPECT_NE(off_yaml.find("\nlyapunov: null"), std::string::npos) << off_yaml;
    EXPECT_EQ(off_yaml.find("initial_J"), std::string::npos) << off_yaml;
    EXPECT_EQ(without_lyapunov_section(on_yaml), without_lyapunov_section(off_yaml));
  }
}

TEST(LyapunovSwitch, IsOnByDefaultAndTakesOnlyBooleans) {
  EXPECT_TRUE(scenario::load_scenario(kConfigs + "paper_simulation.yaml").output.lyapunov);
  try {
    scenario::load_scenario(kConfigs + "paper_simulation.yaml", {{"output.lyapunov=1"}});
    ADD_FAILURE() << "output.lyapunov=1 was accepted";
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--set output.lyapunov=1: output.lyapunov: expected true or false"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace pera::tests
