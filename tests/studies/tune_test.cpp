// pera tune: it lowers the worst case of the objective from the base gains with every
// constraint held, its tuned.yaml runs and reproduces the tuned evaluation, bad files say where.
#include "pera/studies/tune.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include <filesystem>
#include <fstream>
#include <string>

#include "child_process.hpp"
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

// SIGINT or SIGTERM during pera tune (after its second evaluation): it stops within the
// evaluation in progress, keeps the finished ones in history.csv and summary.yaml (interrupted:
// true), writes no tuned.yaml and no before/after runs, and exits 128 + the signal. A tune of
// 200 evaluations of 20 s runs cannot finish in the milliseconds between the line and the
// signal, so the order is certain.
TEST(Tune, ASignalStopsTheTuneAndKeepsItsEvaluations) {
  const fs::path dir = testing::scratch("tune", "signal");
  fs::create_directories(dir);
  std::string base = testing::slurp(fs::path(PERA_SOURCE_DIR) / "tests/sweeps/short_paper.yaml");
  base.replace(base.find("duration: 2.0"), 13, "duration: 20.0");
  std::ofstream(dir / "base.yaml") << base;
  std::ofstream(dir / "t.yaml") << "base: base.yaml\nfree:\n  controller.beta: {min: [10, 10, 10], "
                                   "max: [160, 120, 120]}\nbudget: 200\n";
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path out = dir / (sig == SIGINT ? "out_int" : "out_term");
    fs::remove_all(out);
    const testing::Child c = testing::start_pera(
        dir / (sig == SIGINT ? "streams_int" : "streams_term"),
        {"tune", (dir / "t.yaml").string(), "--out", out.string(), "--threads", "1"});
    const bool second = testing::wait_for_text(c.err, "tune: evaluation 2/200");
    kill(c.pid, sig);
    const testing::Ended e = testing::wait_for(c);
    ASSERT_TRUE(second) << "no second evaluation";
    EXPECT_EQ(e.exit_code, 128 + sig) << e.err;
    const std::string summary = testing::slurp(out / "summary.yaml");
    EXPECT_NE(summary.find("interrupted: true"), std::string::npos) << summary;
    std::ifstream history_file(out / "history.csv");
    long rows = -1;  // the header
    for (std::string line; std::getline(history_file, line);) ++rows;
    EXPECT_GE(rows, 2);
    EXPECT_LT(rows, 200);
    EXPECT_FALSE(fs::exists(out / "tuned.yaml"));
    EXPECT_FALSE(fs::exists(out / "before"));
    const std::string& text = e.err;
    EXPECT_NE(text.find(sig == SIGINT ? "pera: tune: SIGINT: stopped after "
                                      : "pera: tune: SIGTERM: stopped after "),
              std::string::npos)
        << text;
  }
}

// A variation that fails in every evaluation (it diverges: 50 ms steps, enormous gains): its
// errors are the search's placeholder, so the outputs show null for them and name the failure,
// never the placeholder as a measured error.
TEST(Tune, AFailedRunIsNullWithItsFailureNotAPlaceholder) {
  const fs::path dir = testing::scratch("tune", "failing_variation");
  fs::create_directories(dir);
  fs::copy_file(fs::path(PERA_SOURCE_DIR) / "tests/sweeps/short_paper.yaml",
                dir / "short_paper.yaml");
  std::ofstream(dir / "t.yaml")
      << "base: short_paper.yaml\nfree:\n  controller.beta: {min: [10, 10, 10], max: [160, 120, "
         "120]}\nvariations:\n  - {control_period: 0.05, plant.substep: 0.05, controller.alpha: "
         "[1e6, 1e6, 1e6], torque_limits: [1e9, 1e9, 1e9]}\nbudget: 3\n";
  const studies::TuneSpec spec = studies::load_tune((dir / "t.yaml").string());
  const studies::TuneOutcome o = studies::run_tune(spec, 2, true);
  ASSERT_EQ(o.history.size(), 3u);
  EXPECT_EQ(o.best, -1);
  for (const studies::TuneEvaluation& e : o.history) {
    EXPECT_TRUE(e.failed_run);
    ASSERT_EQ(e.failures.size(), 2u);
    EXPECT_EQ(e.failures[0], "");
    EXPECT_NE(e.failures[1].find("diverged"), std::string::npos) << e.failures[1];
  }
  const fs::path out = dir / "out";
  studies::write_tune_outputs(spec, o, out.string());
  const std::string summary = testing::slurp(out / "summary.yaml");
  EXPECT_NE(summary.find("worst_case_max_abs_error_after_settle_rad: ~"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("- {run: \"variations[0]\", failure: \"diverged: "), std::string::npos)
      << summary;
  // The placeholder is 1000 rad per joint ("[1000, 1000, 1000]" before).
  EXPECT_EQ(summary.find("[1000"), std::string::npos) << "the placeholder shown:\n" << summary;
  // The nominal run completed: its errors are measured numbers.
  EXPECT_EQ(summary.find("nominal_max_abs_error_after_settle_rad: ~"), std::string::npos);
  std::ifstream history_file(out / "history.csv");
  std::string header, row;
  std::getline(history_file, header);
  std::getline(history_file, row);
  EXPECT_EQ(row.rfind("0,0,,0,", 0), 0u) << "no objective for a failed evaluation: " << row;
}

// A stop before the first evaluation finishes: nothing measured, said as such.
TEST(Tune, AStopBeforeTheFirstEvaluationWritesAnEmptyHistory) {
  const studies::TuneSpec spec = studies::load_tune(kTune);
  const std::atomic<bool> stop{true};
  const studies::TuneOutcome o = studies::run_tune(spec, 1, true, &stop);
  EXPECT_TRUE(o.interrupted);
  EXPECT_TRUE(o.history.empty());
  const fs::path dir = testing::scratch("tune", "stopped_at_once");
  // A previous tune's results in its folder: they must not stay beside an interrupted summary.
  (void)studies::claim_tune_folder(spec, dir.string());
  fs::create_directories(dir / "before");
  std::ofstream(dir / "before" / "summary.yaml") << "old\n";
  std::ofstream(dir / "tuned.yaml") << "old\n";
  const std::vector<std::string> lines = studies::write_tune_outputs(spec, o, dir.string());
  EXPECT_FALSE(fs::exists(dir / "before"));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("interrupted after 0 evaluations", 0), 0u) << lines[0];
  const std::string summary = testing::slurp(dir / "summary.yaml");
  EXPECT_NE(summary.find("before: ~"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(dir / "tuned.yaml"));
}

std::string tune_error(const std::string& text) {
  // A folder of the running test's own (ctest runs this file's tests as parallel processes).
  const fs::path dir =
      testing::scratch("tune", std::string("bad_") +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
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

// yaml-cpp keeps a mapping's repeated keys: a gain freed twice was two search dimensions whose
// first every run's override undid (tune_file_fuzz's check of an accepted tune, on a seed written
// for it), and a second top-level key was ignored for the first (found reading the reader).
TEST(Tune, RepeatedKeysAreRefusedNotIgnored) {
  const std::string base = "base: short_paper.yaml\n";
  EXPECT_EQ(tune_error(base + "free:\n  controller.beta: {min: [1, 1, 1], max: [2, 2, 2]}\n"
                              "  controller.beta: {min: [3, 3, 3], max: [4, 4, 4]}\n"),
            "t.yaml:4:3: free.controller.beta: freed twice");
  EXPECT_EQ(tune_error(base + "free:\n  controller.beta: {min: [1, 1, 1], max: [2, 2, 2]}\n"
                              "budget: 3\nbudget: 4\n"),
            "t.yaml:5:1: budget: duplicate key");
}

}  // namespace
}  // namespace pera::tests
