// pera tune: it lowers the worst case of the objective from the base gains with every
// constraint held, its tuned.yaml runs and reproduces the tuned evaluation, bad files say where.
#include "pera/studies/tune.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
const std::string kTune = std::string(PERA_SOURCE_DIR) + "/tests/tunes/short_paper_tune.yaml";

TEST(Tune, LowersTheWorstCaseWithTheConstraintsHeld) {
  const studies::TuneSpec spec = studies::load_tune(kTune);
  const studies::TuneOutcome o = studies::run_tune(spec, 2, true);
  ASSERT_EQ(o.history.size(), 30u);
  // The first evaluation is the base gains, as written.
  EXPECT_EQ(o.history.front().gains[0], (std::vector<double>{40.0, 30.0, 30.0}));
  ASSERT_GE(o.best, 0);
  const studies::TuneEvaluation& best = o.history[static_cast<std::size_t>(o.best)];
  EXPECT_TRUE(best.feasible);
  EXPECT_LE(best.clamp_margin, 0.0);
  EXPECT_LE(best.certificate_margin, 0.0);
  // Better than the start, by a factor that 30 evaluations reach on this problem (measured:
  // 2.0e-3 -> 3.2e-4 rad); a search that only kept the start would fail here.
  EXPECT_LT(best.objective, 0.5 * o.history.front().objective);

  const fs::path dir = testing::scratch("tune", "short");
  studies::write_tune_outputs(spec, o, dir.string());
  for (const char* f :
       {"tuned.yaml", "history.csv", "summary.yaml", "before/summary.yaml", "after/summary.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  // tuned.yaml is a scenario that pera runs, giving the tuned nominal errors exactly.
  const sim::Result r =
      scenario::run_scenario(scenario::load_scenario((dir / "tuned.yaml").string()));
  ASSERT_TRUE(r.status.completed);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(r.metrics.max_abs_error_after_settle(j), best.errors.front()[j]) << j;
  }
}

std::string tune_error(const std::string& text) {
  const fs::path dir = testing::scratch("tune", "bad");
  fs::create_directories(dir);
  fs::copy_file(fs::path(PERA_SOURCE_DIR) / "tests/sweeps/short_paper.yaml",
                dir / "short_paper.yaml");
  std::ofstream(dir / "t.yaml") << text;
  try {
    studies::load_tune((dir / "t.yaml").string());
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    return what.substr(what.find("t.yaml"));
  }
  return "(no error)";
}

TEST(Tune, BadTuneFilesSayWhere) {
  const std::string base = "base: short_paper.yaml\n";
  EXPECT_EQ(tune_error(base + "free:\n  controller.beta: {min: [1, 1], max: [2, 2]}\n")
                .rfind("t.yaml:3:3: free.controller.beta: --set controller.beta=[1, 1]: "
                       "controller.beta: expected a list of 3 numbers",
                       0),
            0u);
  EXPECT_EQ(tune_error(base + "free:\n  controller.beta: {min: [2, 2, 2], max: [1, 1, 1]}\n"),
            "t.yaml:3:20: free.controller.beta: needs min <= max");
  EXPECT_EQ(tune_error(base + "objective: fastest\nfree:\n  controller.beta: {min: [1, 1, 1], "
                              "max: [2, 2, 2]}\n"),
            "t.yaml:2:12: objective: expected max_abs_error_after_settle or "
            "rms_error_after_settle");
  EXPECT_EQ(tune_error(base + "free:\n  controller.beta: {min: [1, 1, 1], max: [2, 2, 2]}\n"
                              "variations:\n  - {plant.frobnicate: 1}\n")
                .rfind("t.yaml:5:5: variations[0]: --set plant.frobnicate=1: plant.frobnicate: "
                       "unknown key",
                       0),
            0u);
}

}  // namespace
}  // namespace pera::tests
