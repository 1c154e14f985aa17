// pera sweep: a run's row equals what `pera run --set` gives for its parameters; the outputs do
// not depend on threads, shards or resuming; random draws depend on (seed, run) only; bad sweep
// files say where.
#include "pera/studies/sweep.hpp"
#include "pera/studies/tune.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

const std::string kSweep = std::string(PERA_SOURCE_DIR) + "/tests/sweeps/paper_grid.yaml";

int pera(const std::string& args) {
  const std::string cmd = std::string(PERA_BINARY) + " " + args + " >/dev/null 2>&1 </dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Sweep, RunsAreTheGridTimesTheSamples) {
  const studies::SweepSpec spec = studies::load_sweep(kSweep);
  EXPECT_EQ(spec.runs(), 6);
  // Run i is grid point i / samples: the first three runs have the first alpha.
  EXPECT_EQ(spec.values(2)[0], "[11, 1.7, 6]");
  EXPECT_EQ(spec.values(3)[0], "[9, 1.5, 5]");
  for (long i = 0; i < spec.runs(); ++i) {
    const double i3 = std::stod(spec.values(i)[1]);
    EXPECT_GE(i3, 0.01);
    EXPECT_LE(i3, 0.04);
  }
  // A draw depends on (seed, run) only: the same in a copy of the spec, different across runs.
  EXPECT_EQ(studies::load_sweep(kSweep).values(4), spec.values(4));
  EXPECT_NE(spec.values(4)[1], spec.values(5)[1]);
}

// A sweep row holds exactly the metrics of the summary.yaml of `pera run --set` with the run's
// values: the same scenario, run the same way.
TEST(Sweep, ARowEqualsTheSingleRunWithItsOverrides) {
  const studies::SweepSpec spec = studies::load_sweep(kSweep);
  const fs::path dir = scratch("sweep", "row");
  studies::SweepOptions options;
  options.quiet = true;
  studies::run_sweep(spec, dir.string(), options);
  const std::vector<studies::SweepRecord> records = studies::collect_records(spec, {dir.string()});
  ASSERT_EQ(records.size(), 6u);
  for (long i : {0L, 4L}) {
    std::vector<scenario::Override> set;
    for (const std::string& o : spec.overrides(i)) set.push_back({o});
    const scenario::Scenario s = scenario::load_scenario(spec.base, set);
    const sim::Result r = scenario::run_scenario(s);
    EXPECT_EQ(records[static_cast<std::size_t>(i)].metrics,
              studies::flatten_summary(io::format_summary_yaml(s, r)));
    EXPECT_EQ(records[static_cast<std::size_t>(i)].status, "completed");
  }
}

// The bytes of runs.csv and summary.yaml: one thread, two threads, four shards merged, and a
// rerun after a run's record was lost (it resumes) are all the same.
TEST(Sweep, OutputsDoNotDependOnThreadsShardsOrResuming) {
  const fs::path one = scratch("sweep", "one"), two = scratch("sweep", "two");
  ASSERT_EQ(pera("sweep " + kSweep + " --quiet --threads 1 --out " + one.string()), 0);
  ASSERT_EQ(pera("sweep " + kSweep + " --quiet --threads 2 --out " + two.string()), 0);
  const std::string csv = slurp(one / "runs.csv"), summary = slurp(one / "summary.yaml");
  ASSERT_NE(csv.find("\n5,"), std::string::npos) << csv.substr(0, 300);
  EXPECT_EQ(slurp(two / "runs.csv"), csv);
  EXPECT_EQ(slurp(two / "summary.yaml"), summary);
  EXPECT_EQ(slurp(two / "worst.yaml"), slurp(one / "worst.yaml"));

  std::string shards;
  for (int k = 0; k < 4; ++k) {
    const fs::path shard = scratch("sweep", "shard" + std::to_string(k));
    ASSERT_EQ(pera("sweep " + kSweep + " --quiet --shard " + std::to_string(k) + "/4 --out " +
                   shard.string()),
              0);
    EXPECT_FALSE(fs::exists(shard / "runs.csv")) << "a shard writes records only";
    shards += " " + shard.string();
  }
  const fs::path merged = scratch("sweep", "merged");
  ASSERT_EQ(pera("sweep merge" + shards + " --out " + merged.string()), 0);
  EXPECT_EQ(slurp(merged / "runs.csv"), csv);
  EXPECT_EQ(slurp(merged / "summary.yaml"), summary);
  // A shard missing: merge refuses, naming what is missing.
  const fs::path partial = scratch("sweep", "partial");
  EXPECT_EQ(
      pera("sweep merge " + (fs::path(scratch("sweep", "x")).parent_path() / "shard0").string() +
           " --out " + partial.string()),
      1);

  // Resume: the record of run 3 lost, a rerun runs it alone and writes the same bytes.
  fs::remove(two / "records" / "run_0000003.txt");
  fs::remove(two / "runs.csv");
  ASSERT_EQ(pera("sweep " + kSweep + " --quiet --out " + two.string()), 0);
  EXPECT_EQ(slurp(two / "runs.csv"), csv);
}

// A sweep over the engine: `key: plant.type, values: [bullet, mujoco]` runs the same scenario on
// both, one row each, side by side in runs.csv; their error metrics agree to the engines'
// closed-loop agreement (1e-9 rad, tests/scenario/engine_agreement_test.cpp), and the MuJoCo row
// is the single MuJoCo run's.
TEST(Sweep, AnEngineSweepGivesBulletAndMuJoCoSideBySide) {
  const std::string file = std::string(PERA_SOURCE_DIR) + "/tests/sweeps/engines.yaml";
  const studies::SweepSpec spec = studies::load_sweep(file);
  ASSERT_EQ(spec.runs(), 2);
  const fs::path dir = scratch("sweep", "engines");
  ASSERT_EQ(pera("sweep " + file + " --quiet --out " + dir.string()), 0);
  const std::string csv = slurp(dir / "runs.csv");
  EXPECT_EQ(csv.rfind("run,plant.type,status,", 0), 0u) << csv.substr(0, 200);
  EXPECT_NE(csv.find("\n0,bullet,completed,"), std::string::npos) << csv.substr(0, 400);
  EXPECT_NE(csv.find("\n1,mujoco,completed,"), std::string::npos) << csv.substr(0, 400);

  const std::vector<studies::SweepRecord> records = studies::collect_records(spec, {dir.string()});
  ASSERT_EQ(records.size(), 2u);
  int compared = 0;
  for (std::size_t k = 0; k < records[0].metrics.size(); ++k) {
    const auto& [key, bullet] = records[0].metrics[k];
    ASSERT_EQ(records[1].metrics[k].first, key);
    if (key.rfind("tracking_error.", 0) != 0) continue;  // max and rms, per joint
    EXPECT_NEAR(std::stod(bullet), std::stod(records[1].metrics[k].second), 1e-9) << key;
    ++compared;
  }
  EXPECT_EQ(compared, 9) << "the per-joint error metrics (max, rms, whole run) were not found";
  const scenario::Scenario s = scenario::load_scenario(spec.base, {{"plant.type=mujoco"}});
  EXPECT_EQ(records[1].metrics,
            studies::flatten_summary(io::format_summary_yaml(s, scenario::run_scenario(s))));
}

TEST(Sweep, AFolderOfSomethingElseIsRefused) {
  const fs::path dir = scratch("sweep", "foreign");
  fs::create_directories(dir);
  std::ofstream(dir / "thesis.tex") << "mine";
  studies::SweepOptions options;
  options.quiet = true;
  EXPECT_THROW(studies::run_sweep(studies::load_sweep(kSweep), dir.string(), options),
               studies::SweepError);
  EXPECT_EQ(slurp(dir / "thesis.tex"), "mine");
}

std::string sweep_error(const std::string& text) {
  // A folder of the running test's own: ctest runs the tests of this file as parallel
  // processes, and two tests that use this helper must not rewrite each other's files.
  const fs::path dir =
      scratch("sweep", std::string("bad_") +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  fs::copy_file(fs::path(PERA_SOURCE_DIR) / "tests/sweeps/short_paper.yaml",
                dir / "short_paper.yaml");
  std::ofstream(dir / "s.yaml") << text;
  try {
    studies::load_sweep((dir / "s.yaml").string());
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    return what.substr(what.find("s.yaml"));
  }
  return "(no error)";
}

TEST(Sweep, BadSweepFilesSayWhere) {
  const std::string base = "base: short_paper.yaml\n";
  EXPECT_EQ(sweep_error(base + "parameters:\n  - key: controller.alpha\n    values: [[1, 2]]\n"),
            "s.yaml:3:5: parameters[0]: value 0 ([1, 2]): --set controller.alpha=[1, 2]: "
            "controller.alpha: expected a list of 3 numbers (one per joint), got 2");
  EXPECT_EQ(sweep_error(base + "parameters:\n  - key: controller.alphx\n    values: [1]\n")
                .rfind("s.yaml:3:5: parameters[0]: value 0 (1): --set controller.alphx=1: "
                       "controller.alphx: unknown key",
                       0),
            0u);
  EXPECT_EQ(sweep_error(base + "parameters:\n  - key: duration\n    log_uniform: [0, 1]\n"),
            "s.yaml:4:18: parameters[0].log_uniform: needs 0 < low <= high");
  EXPECT_EQ(sweep_error(base + "samples: 3\nparameters:\n  - key: duration\n    values: [1]\n"),
            "s.yaml:2:10: samples: more than 1 needs a random parameter");
  EXPECT_EQ(sweep_error(base + "parmeters: []\n"),
            "s.yaml:2:1: parmeters: unknown key (expected one of: base, seed, samples, "
            "parameters)");
  EXPECT_EQ(sweep_error("base: nothing.yaml\nparameters:\n  - key: duration\n    values: [1]\n")
                .rfind("s.yaml:1:7: base: the base scenario: ", 0),
            0u);
}

// yaml-cpp keeps a mapping's repeated keys and finds the first: a second `parameters` was
// ignored, its grid never run, and so was a parameter's second `key` (found reading the reader
// while fuzzing it; no fuzz check sees it).
TEST(Sweep, ARepeatedKeyIsRefusedNotIgnored) {
  EXPECT_EQ(sweep_error("base: short_paper.yaml\nparameters:\n  - key: duration\n"
                        "    values: [1]\nparameters:\n  - key: duration\n    values: [2]\n"),
            "s.yaml:5:1: parameters: duplicate key");
  EXPECT_EQ(sweep_error("base: short_paper.yaml\nparameters:\n  - key: duration\n"
                        "    key: metrics.settle_time\n    values: [1]\n"),
            "s.yaml:4:5: parameters[0].key: duplicate key");
}

// The loader's rule for study files too (found writing the fuzz targets' seeds: two_documents.yaml
// was accepted): YAML::Load reads the first document, so a second one's keys went unread.
TEST(Sweep, ASecondYamlDocumentInASweepOrTuneFileIsAnError) {
  const std::string sweep =
      "base: short_paper.yaml\nparameters:\n  - key: duration\n    values: [2]\n";
  EXPECT_EQ(sweep_error(sweep + "---\nsamples: 2\n"),
            "s.yaml:5:1: a second YAML document (after '---'): a sweep file is one document");
  EXPECT_EQ(sweep_error(sweep + "...\n"), "(no error)");  // an end marker alone is no document
  const fs::path dir = scratch("sweep", "two_documents");
  fs::create_directories(dir);
  fs::copy_file(fs::path(PERA_SOURCE_DIR) / "tests/sweeps/short_paper.yaml",
                dir / "short_paper.yaml");
  std::ofstream(dir / "t.yaml") << "base: short_paper.yaml\nfree:\n"
                                   "  controller.beta: {min: [1, 1, 1], max: [2, 2, 2]}\n---\n";
  try {
    studies::load_tune((dir / "t.yaml").string());
    ADD_FAILURE() << "a tune file of two documents loaded";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "t.yaml").string() +
                                         ":4:1: a second YAML document (after '---'): a tune file "
                                         "is one document");
  }
}

// A sweep or tune file that is a FIFO (or a folder) is refused at once, not read: the reader
// opens without waiting for a writer and finds it is not a regular file. The test finishing at
// all is the bound on its time.
TEST(Sweep, SweepAndTuneFilesThatAreNotRegularFilesAreRefusedAtOnce) {
  const fs::path dir = scratch("sweep", "not_regular");
  fs::create_directories(dir);
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto error_of = [](auto load, const fs::path& p) {
    try {
      load(p.string());
    } catch (const scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const auto sweep = [](const std::string& p) { studies::load_sweep(p); };
  const auto tune = [](const std::string& p) { studies::load_tune(p); };
  EXPECT_EQ(error_of(sweep, fifo), fifo.string() + ": is not a regular file");
  EXPECT_EQ(error_of(tune, fifo), fifo.string() + ": is not a regular file");
  EXPECT_EQ(error_of(tune, dir), dir.string() + ": is a folder, not a tune file");
}

}  // namespace
}  // namespace pera::tests
