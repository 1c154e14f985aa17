// Sweep and tune folders under the rules of io/study_folder.hpp, as the pera command keeps them:
// a user's folder or a symlinked subfolder is refused before the first run and left as it was,
// one study holds a folder at a time, a record that cannot be written is exit 3 (outputs), a
// record that lies is named with the way out, invalid draws and failed runs are told apart from
// the worst run, grid points are checked together, and the resume scan stops on a signal.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "child_process.hpp"
#include "pera/common/number_text.hpp"
#include "pera/io/study_folder.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/sweep.hpp"
#include "pera/studies/tune.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using testing::Ended;
using testing::run_pera;
using testing::scratch;
using testing::slurp;

const std::string kSweep = std::string(PERA_SOURCE_DIR) + "/tests/sweeps/paper_grid.yaml";
const std::string kTune = std::string(PERA_SOURCE_DIR) + "/tests/tunes/short_paper_tune.yaml";
const std::string kShortBase = std::string(PERA_SOURCE_DIR) + "/tests/sweeps/short_paper.yaml";

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A sweep file over the 2 s paper scenario, written next to its own copy of the base.
fs::path sweep_file(const std::string& name, const std::string& parameters_and_more) {
  const fs::path dir = scratch("study_folders_files", name);
  fs::create_directories(dir);
  fs::copy_file(kShortBase, dir / "short_paper.yaml");
  std::ofstream(dir / "s.yaml") << "base: short_paper.yaml\n" << parameters_and_more;
  return dir / "s.yaml";
}

fs::path streams(const std::string& name) { return scratch("study_folders_streams", name); }

TEST(SweepFolder, AUsersFolderIsRefusedBeforeAnyRunAndLeftAsItWas) {
  const fs::path dir = scratch("study_folders", "users");
  fs::create_directories(dir);
  std::ofstream(dir / "thesis.tex") << "mine";
  const Ended e = run_pera(streams("users"), {"sweep", kSweep, "--quiet", "--out", dir.string()});
  EXPECT_EQ(e.exit_code, 1) << e.err;
  EXPECT_NE(e.err.find("not a sweep folder (it holds thesis.tex)"), std::string::npos) << e.err;
  // Not a records/ folder, not a lock file: the folder is as the user left it.
  EXPECT_EQ(entries(dir), std::set<std::string>{"thesis.tex"});
}

TEST(SweepFolder, ASymlinkedRecordsOrPlotsFolderIsRefusedBeforeAnyRun) {
  for (const std::string sub : {"records", "plots"}) {
    const fs::path dir = scratch("study_folders", "linked_" + sub);
    const fs::path outside = scratch("study_folders", "outside_" + sub);
    fs::create_directories(outside);
    // A sweep folder of this sweep (claimed, then let go), whose subfolder became a link.
    (void)studies::claim_sweep_folder(studies::load_sweep(kSweep), dir.string(), 0, 1);
    fs::remove_all(dir / sub);
    fs::create_directory_symlink(outside, dir / sub);
    const Ended e =
        run_pera(streams("linked"), {"sweep", kSweep, "--quiet", "--out", dir.string()});
    EXPECT_EQ(e.exit_code, 1) << sub << ": " << e.err;
    EXPECT_NE(e.err.find("is a symlink"), std::string::npos) << e.err;
    EXPECT_TRUE(fs::is_empty(outside)) << "written through " << sub << "/";
    EXPECT_FALSE(fs::exists(dir / "runs.csv")) << "runs were made before the refusal";
  }
}

TEST(SweepFolder, ASecondSweepIntoAHeldFolderIsRefusedAtOnce) {
  const fs::path dir = scratch("study_folders", "held");
  // This process holds the folder as a running sweep would.
  const io::StudyFolder held =
      studies::claim_sweep_folder(studies::load_sweep(kSweep), dir.string(), 0, 1);
  const Ended e = run_pera(streams("held"), {"sweep", kSweep, "--quiet", "--out", dir.string()});
  EXPECT_EQ(e.exit_code, 1) << e.err;
  EXPECT_NE(e.err.find("another pera sweep is using it now"), std::string::npos) << e.err;
  EXPECT_TRUE(fs::is_empty(dir / "records")) << "the refused sweep ran";
  // merge into a held folder: the same.
  const Ended m =
      run_pera(streams("held_merge"), {"sweep", "merge", dir.string(), "--out", dir.string()});
  EXPECT_EQ(m.exit_code, 1) << m.err;
}

TEST(SweepFolder, ARecordThatCannotBeWrittenIsAnOutputError) {
  const fs::path dir = scratch("study_folders", "full");
  // RLIMIT_FSIZE of 1 kB: the marker (about 200 bytes) is written, a record (every metric of a
  // summary, over 2 kB) is not: the first record write fails as on a full disk.
  testing::ChildOptions full;
  full.file_size_limit = 1024;
  const Ended e = run_pera(
      streams("full"), {"sweep", kSweep, "--quiet", "--threads", "1", "--out", dir.string()}, full);
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_NE(e.err.find("a run's record could not be written"), std::string::npos) << e.err;
  EXPECT_TRUE(fs::exists(dir / ".pera-sweep"));
}

TEST(SweepFolder, ARecordThatLiesIsNamedAndDeletingItIsTheWayOut) {
  const fs::path dir = scratch("study_folders", "tampered");
  const std::vector<std::string> args{"sweep", kSweep, "--quiet", "--out", dir.string()};
  ASSERT_EQ(run_pera(streams("tampered"), args).exit_code, 0);
  const std::string csv = slurp(dir / "runs.csv");
  // Run 3's file now holds run 0's record.
  fs::copy_file(dir / "records/run_0000000.txt", dir / "records/run_0000003.txt",
                fs::copy_options::overwrite_existing);
  const Ended bad = run_pera(streams("tampered"), args);
  EXPECT_EQ(bad.exit_code, 1) << bad.err;  // a bad sweep folder, not a disk that failed
  EXPECT_NE(bad.err.find("run_0000003.txt: holds run 0's record, not run 3's: delete it"),
            std::string::npos)
      << bad.err;
  fs::remove(dir / "records/run_0000003.txt");
  const Ended again = run_pera(streams("tampered"), args);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(dir / "runs.csv"), csv) << "the rerun of run 3 differs";
}

// A folder of records without the sweep's hash (a pera before today's format, or damaged): every
// bad record is counted at once, the message says what to do, and doing it gets going again.
TEST(SweepFolder, OldOrUnknownRecordsAreAllNamedAtOnce) {
  const fs::path dir = scratch("study_folders", "old_records");
  const std::vector<std::string> args{"sweep", kSweep, "--quiet", "--out", dir.string()};
  ASSERT_EQ(run_pera(streams("old_records"), args).exit_code, 0);
  for (int i = 0; i < 6; ++i) {
    const fs::path f = dir / "records" / ("run_000000" + std::to_string(i) + ".txt");
    std::string text = slurp(f);
    const auto at = text.find("\nsweep\t");
    text.erase(at, text.find('\n', at + 1) - at);
    if (i == 5) text = "run\t5\nsweep\t0000000000000000\nstatus\tbogus\n";
    std::ofstream(f) << text;
  }
  const Ended e = run_pera(streams("old_records"), args);
  EXPECT_EQ(e.exit_code, 1) << e.err;
  EXPECT_NE(e.err.find("6 record files are bad (the first, "), std::string::npos) << e.err;
  EXPECT_NE(e.err.find("run_0000000.txt: not a record of this sweep"), std::string::npos) << e.err;
  EXPECT_NE(e.err.find("delete them and rerun"), std::string::npos) << e.err;
  fs::remove_all(dir / "records");
  EXPECT_EQ(run_pera(streams("old_records"), args).exit_code, 0);
}

// The folder's identity is the sweep (its file's bytes and its base as resolved), not the
// path the file was reached by: a copy of the sweep file resumes; an edited base does not.
TEST(SweepFolder, TheSameSweepByAnotherPathResumesAnEditedBaseIsAnotherSweep) {
  const fs::path dir = scratch("study_folders", "identity");
  const fs::path copy =
      sweep_file("identity_copy", slurp(kSweep).substr(slurp(kSweep).find("seed:")));
  // The copy's bytes must be the original's for the hash to match: write them whole.
  std::ofstream(copy) << slurp(kSweep);
  ASSERT_EQ(
      run_pera(streams("identity"), {"sweep", kSweep, "--quiet", "--out", dir.string()}).exit_code,
      0);
  fs::remove(dir / "records" / "run_0000004.txt");
  const Ended resumed =
      run_pera(streams("identity"), {"sweep", copy.string(), "--out", dir.string()});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("5 found from before"), std::string::npos) << resumed.out;
  std::string base = slurp(copy.parent_path() / "short_paper.yaml");
  base.replace(base.find("duration: 2.0"), 13, "duration: 1.5");
  std::ofstream(copy.parent_path() / "short_paper.yaml") << base;
  const Ended edited =
      run_pera(streams("identity"), {"sweep", copy.string(), "--quiet", "--out", dir.string()});
  EXPECT_EQ(edited.exit_code, 1) << edited.err;
  EXPECT_NE(edited.err.find("another version of its file or base"), std::string::npos)
      << edited.err;
}

TEST(SweepFolder, AMergeOfABadShardLeavesNoOutputFolder) {
  const fs::path shard = scratch("study_folders", "merge_shard");
  ASSERT_EQ(run_pera(streams("merge"),
                     {"sweep", kSweep, "--quiet", "--shard", "0/2", "--out", shard.string()})
                .exit_code,
            0);
  const fs::path out = scratch("study_folders", "merge_out");
  const Ended e =
      run_pera(streams("merge"), {"sweep", "merge", shard.string(), "--out", out.string()});
  EXPECT_EQ(e.exit_code, 1) << e.err;  // half the runs have no record
  EXPECT_FALSE(fs::exists(out)) << "the refused merge made its folder";
}

// Draws of metrics.settle_time from a normal of mean 0.3 s, sd 0.5 s: a negative draw is not a
// valid scenario (the settle time is in [0, duration)). Which draws those are is computed here
// from the draws themselves, not from the sweep's records.
TEST(SweepFolder, InvalidDrawsAreInvalidRunsAndTheWorstRunIsACompletedOne) {
  const fs::path file =
      sweep_file("invalid_draws",
                 "seed: 3\nsamples: 12\nparameters:\n  - key: metrics.settle_time\n"
                 "    normal: [0.3, 0.5]\n");
  const studies::SweepSpec spec = studies::load_sweep(file.string());
  long invalid = 0, first_invalid = -1;
  for (long i = 0; i < spec.runs(); ++i) {
    const double t = std::stod(spec.values(i)[0]);
    if (!(t >= 0.0 && t < 2.0)) {
      if (invalid++ == 0) first_invalid = i;
    }
  }
  ASSERT_GT(invalid, 0) << "the seed draws no invalid value: the test shows nothing";
  ASSERT_LT(invalid, spec.runs());
  const fs::path dir = scratch("study_folders", "invalid_draws");
  const Ended e = run_pera(streams("invalid"), {"sweep", file.string(), "--out", dir.string()});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string summary = slurp(dir / "summary.yaml");
  EXPECT_NE(summary.find("invalid: " + std::to_string(invalid) + "\n"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("failed: 0\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("first_invalid:\n  run: " + std::to_string(first_invalid) + "\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("metrics.settle_time"), std::string::npos) << summary;
  // worst.yaml reruns a completed run; no run failed, so no failed.yaml.
  EXPECT_NO_THROW(scenario::load_spec((dir / "worst.yaml").string()));
  EXPECT_FALSE(fs::exists(dir / "failed.yaml"));
  EXPECT_NE(e.out.find(std::to_string(invalid) + " invalid"), std::string::npos) << e.out;
}

// The rule on records made here: run 1 completed with the largest error, run 2 failed (a
// larger error would not count), run 4 invalid. The worst is run 1; failed.yaml reruns run 2.
TEST(SweepFolder, TheWorstRunIsTheWorstCompletedAndFailedYamlReproducesTheFirstFailed) {
  const studies::SweepSpec spec = studies::load_sweep(kSweep);
  const fs::path dir = scratch("study_folders", "rule");
  studies::SweepOptions options;
  options.quiet = true;
  options.threads = 2;
  studies::run_sweep(spec, dir.string(), options);
  std::vector<studies::SweepRecord> records = studies::collect_records(spec, {dir.string()});
  for (auto& [k, v] : records[1].metrics) {
    if (k == "tracking_error.max_abs_after_settle_rad[0]") v = "0.5";
  }
  records[2].status = "failed";
  records[2].metrics = {{"failure", "diverged at t = 1 s"}};
  records[4].status = "invalid";
  records[4].metrics = {{"failure", "controller.beta: must be positive"}};
  const io::StudyFolder folder = studies::claim_sweep_folder(spec, dir.string(), 0, 1);
  studies::write_sweep_outputs(spec, records, dir.string());
  const std::string summary = slurp(dir / "summary.yaml");
  EXPECT_NE(summary.find("worst:\n  run: 1\n  max_abs_error_after_settle_rad: 0.5\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("first_failed:\n  run: 2\n  failure: diverged at t = 1 s\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("first_invalid:\n  run: 4\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("completed: 4\nfailed: 1\ninvalid: 1\n"), std::string::npos) << summary;
  // failed.yaml is run 2's scenario: its values, as `pera run --set` would load them.
  const scenario::Scenario got = scenario::load_spec((dir / "failed.yaml").string());
  std::vector<scenario::Override> set;
  for (const std::string& o : spec.overrides(2)) set.push_back({o});
  set.push_back({"name=" + got.name});
  EXPECT_EQ(got.resolved_yaml, scenario::load_spec(spec.base, set).resolved_yaml);
}

TEST(SweepFolder, GridPointsAreCheckedTogether) {
  // The base's settle time is 1 s: a duration of 0.5 s is valid only with the settle time the
  // same grid point sets beside it.
  const fs::path ok = sweep_file("grid_ok",
                                 "parameters:\n  - key: duration\n    values: [0.5, 2]\n"
                                 "  - key: metrics.settle_time\n    values: [0.1, 0.4]\n");
  EXPECT_EQ(studies::load_sweep(ok.string()).runs(), 4);
  const fs::path bad = sweep_file("grid_bad",
                                  "parameters:\n  - key: duration\n    values: [2, 0.5]\n"
                                  "  - key: metrics.settle_time\n    values: [0.1, 1.5]\n");
  try {
    studies::load_sweep(bad.string());
    ADD_FAILURE() << "a grid point with the settle time after the end was accepted";
  } catch (const scenario::ScenarioError& e) {
    // Points in order, the last parameter fastest: (2, 0.1), (2, 1.5), (0.5, 0.1), (0.5, 1.5).
    EXPECT_NE(std::string(e.what()).find(
                  "parameters: grid point 3 (duration=0.5, metrics.settle_time=1.5): "),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepFolder, TheResumeScanStopsOnTheStopFlag) {
  const studies::SweepSpec spec = studies::load_sweep(kSweep);
  const fs::path dir = scratch("study_folders", "scan");
  const io::StudyFolder folder = studies::claim_sweep_folder(spec, dir.string(), 0, 1);
  // More entries than the scan reads between two looks at the flag (4096), and a record file
  // for each of the sweep's runs: a scan that did not look at the flag would find all six
  // recorded, and the sweep would end done (6 of 6) and not interrupted.
  for (int i = 0; i < 5000; ++i) std::ofstream(dir / "records" / ("other_" + std::to_string(i)));
  for (int i = 0; i < 6; ++i) {
    std::ofstream(dir / "records" / ("run_000000" + std::to_string(i) + ".txt")) << "x";
  }
  const std::atomic<bool> stop{true};
  studies::SweepOptions options;
  options.quiet = true;
  options.stop = &stop;
  const studies::SweepProgress p = studies::run_sweep(spec, folder, options);
  EXPECT_TRUE(p.interrupted);
  EXPECT_EQ(p.done, 0);
}

TEST(TuneFolder, AUsersFolderWithAHistoryIsRefusedBeforeTheSearch) {
  const fs::path dir = scratch("study_folders", "tune_users");
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << "my own history\n";
  const Ended e =
      run_pera(streams("tune_users"), {"tune", kTune, "--quiet", "--out", dir.string()});
  EXPECT_EQ(e.exit_code, 1) << e.err;
  EXPECT_NE(e.err.find("not a tune folder (it holds history.csv)"), std::string::npos) << e.err;
  EXPECT_EQ(entries(dir), std::set<std::string>{"history.csv"});
  EXPECT_EQ(slurp(dir / "history.csv"), "my own history\n");
}

TEST(TuneFolder, AnUnusableOutIsFoundBeforeTheSearch) {
  const fs::path base = scratch("study_folders", "tune_file_out");
  fs::create_directories(base);
  std::ofstream(base / "a_file") << "x";
  // A folder below a file cannot be made: refused as bad input (1), not after the search (3).
  const Ended e = run_pera(streams("tune_file_out"),
                           {"tune", kTune, "--quiet", "--out", (base / "a_file" / "t").string()});
  EXPECT_EQ(e.exit_code, 1) << e.err;
  EXPECT_NE(e.err.find("cannot create the folder"), std::string::npos) << e.err;
}

TEST(TuneFolder, ASecondTuneOrASymlinkedRunFolderIsRefused) {
  const studies::TuneSpec spec = studies::load_tune(kTune);
  const fs::path dir = scratch("study_folders", "tune_held");
  {
    const io::StudyFolder held = studies::claim_tune_folder(spec, dir.string());
    const Ended e =
        run_pera(streams("tune_held"), {"tune", kTune, "--quiet", "--out", dir.string()});
    EXPECT_EQ(e.exit_code, 1) << e.err;
    EXPECT_NE(e.err.find("another pera tune is using it now"), std::string::npos) << e.err;
  }
  const fs::path outside = scratch("study_folders", "tune_outside");
  fs::create_directories(outside);
  fs::create_directory_symlink(outside, dir / "before");
  // Another tune's marker: a refused claim leaves it as it was (nothing is written first).
  std::ofstream(dir / ".pera-tune") << "tune_file: /elsewhere/other.yaml\n";
  EXPECT_THROW(studies::claim_tune_folder(spec, dir.string()), io::StudyFolderError);
  EXPECT_TRUE(fs::is_empty(outside));
  EXPECT_EQ(slurp(dir / ".pera-tune"), "tune_file: /elsewhere/other.yaml\n");
}

}  // namespace
}  // namespace pera::tests

namespace pera::tests {
namespace {

// metrics.error_threshold of the base is the sweep's pass bound: the same records pass or not
// by it alone. The count is made here from the records' own errors and clamp counts.
TEST(SweepPassRule, TheBasesErrorThresholdIsTheBound) {
  const fs::path dir = scratch("study_folders", "threshold");
  const studies::SweepSpec paper = studies::load_sweep(kSweep);
  studies::SweepOptions options;
  options.quiet = true;
  studies::run_sweep(paper, dir.string(), options);
  const std::vector<studies::SweepRecord> records = studies::collect_records(paper, {dir.string()});
  for (const double threshold : {1e-9, 2e-3, 1.0}) {
    std::string base = slurp(kShortBase);
    const std::string settle = "  settle_time: 1.0\n";
    base.replace(base.find(settle), settle.size(),
                 settle + "  error_threshold: " + common::format_number(threshold) + "\n");
    const fs::path folder =
        scratch("study_folders_files", "threshold_" + std::to_string(threshold));
    fs::create_directories(folder);
    std::ofstream(folder / "short_paper.yaml") << base;
    std::ofstream(folder / "s.yaml") << slurp(kSweep);
    const studies::SweepSpec spec = studies::load_sweep((folder / "s.yaml").string());
    long want = 0;
    for (const studies::SweepRecord& r : records) {
      bool ok = r.status == "completed";
      for (const auto& [k, v] : r.metrics) {
        if (k.rfind("tracking_error.max_abs_after_settle_rad[", 0) == 0 &&
            !(std::stod(v) < threshold))
          ok = false;
        if (k.rfind("torque.clamp_count[", 0) == 0 && v != "0") ok = false;
      }
      want += ok;
    }
    const std::string summary = studies::format_sweep_summary(spec, records);
    EXPECT_NE(summary.find("passed: " + std::to_string(want) + "\n"), std::string::npos)
        << threshold << ":\n"
        << summary;
    EXPECT_NE(summary.find("error_threshold_rad: " + common::format_number(threshold)),
              std::string::npos)
        << summary;
  }
}

}  // namespace
}  // namespace pera::tests
