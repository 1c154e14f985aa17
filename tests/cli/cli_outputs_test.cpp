// What `pera run` leaves in its folder when things go wrong around it: a full disk (exit 3, the
// previous outputs intact), a signal (130 / 143, the recording kept), another run into the same
// folder at the same time (one consistent set), a user's folder (refused, untouched), stale
// pictures of a previous run (removed), planted symlinks (not followed); and that its memory
// does not grow with the run's length.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return pera::tests::testing::scratch("cli_outputs", name);
}
using pera::tests::testing::slurp;

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

using pera::tests::testing::Child;
using pera::tests::testing::Ended;
using pera::tests::testing::wait_for;

// `pera run <paper_simulation.yaml> --out <out> <args>` in a child process
// (tests/support/child_process.hpp). `file_size_limit`: a full disk past that many bytes.
Child start_pera(const fs::path& out, const std::vector<std::string>& args,
                 std::optional<rlim_t> file_size_limit = std::nullopt) {
  std::vector<std::string> argv{"run",
                                std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml",
                                "--out", out.string(), "--quiet",
                                // valid for every duration below; a test may set another
                                "--set", "metrics.settle_time=0"};
  argv.insert(argv.end(), args.begin(), args.end());
  return pera::tests::testing::start_pera(pera::tests::testing::unique_streams("cli_outputs"), argv,
                                          {file_size_limit});
}

Ended run_pera(const fs::path& out, const std::vector<std::string>& args,
               std::optional<rlim_t> file_size_limit = std::nullopt) {
  return wait_for(start_pera(out, args, file_size_limit));
}

// No pictures: these tests are about the recording (the snapshots test asks for tiny ones).
const std::vector<std::string> kNoPictures{"--set", "output.snapshots.final=false", "--set",
                                           "output.figures=false"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".pera-tmp.", 0) == 0 || name.find(".tmp") != std::string::npos) {
      out.push_back(name);
    }
  }
  return out;
}

// The value of a top-level `key: value` line of summary.yaml.
std::string summary_value(const std::string& summary, const std::string& key) {
  const std::size_t at = summary.find("\n" + key + ": ");
  if (at == std::string::npos) return {};
  const std::size_t start = at + key.size() + 3;
  return summary.substr(start, summary.find('\n', start) - start);
}

TEST(CliOutputs, AnEmptyOutIsAnError) {
  const Ended e = run_pera("", kNoPictures);
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_NE(e.err.find("--out needs a folder"), std::string::npos) << e.err;
}

TEST(CliOutputs, AUsersFolderIsRefusedBeforeSimulatingAndLeftUntouched) {
  const fs::path out = scratch("foreign");
  fs::create_directories(out);
  std::ofstream(out / "thesis.tex") << "mine";
  const Ended e = run_pera(out, with({"--set", "duration=1"}, kNoPictures));
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_NE(e.err.find("not a pera run folder"), std::string::npos) << e.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  EXPECT_EQ(slurp(out / "thesis.tex"), "mine");
  // A folder path under a file cannot be made: also before simulating.
  const Ended under_file = run_pera(out / "thesis.tex" / "run", kNoPictures);
  EXPECT_EQ(under_file.exit_code, 1) << under_file.err;
}

// A run with snapshots at 1 s and at the end, then one without pictures: the second leaves no
// snapshot of the first (the manifest listed them) and lists only its own files.
TEST(CliOutputs, ARunRemovesThePreviousRunsSnapshots) {
  const fs::path out = scratch("stale");
  const std::vector<std::string> tiny{"--set", "duration=2",
                                      "--set", "output.figures=false",
                                      "--set", "output.snapshots.times=[1]",
                                      "--set", "output.snapshots.views=[side]",
                                      "--set", "output.snapshots.width=64",
                                      "--set", "output.snapshots.height=48"};
  const Ended first = run_pera(out, tiny);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::is_regular_file(out / "snapshots/side_t0001.000.png"));
  ASSERT_TRUE(fs::is_regular_file(out / "snapshots/side_final.png"));
  EXPECT_NE(slurp(out / ".pera-run").find("  - snapshots/side_final.png\n"), std::string::npos);
  const Ended second = run_pera(out, with({"--set", "duration=1"}, kNoPictures));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_FALSE(fs::exists(out / "snapshots"));
  EXPECT_EQ(slurp(out / ".pera-run").find("snapshots/"), std::string::npos);
  EXPECT_TRUE(temporaries(out).empty());
}

// pera render --frames replaces its earlier frame sequence: 2 s at 4 frames a second is frames
// 0..8, then at 1 frame a second 0..2; frames 3..8 are removed, the run's files stay listed.
TEST(CliOutputs, RenderReplacesItsEarlierFrames) {
  const fs::path out = scratch("frames");
  const Ended run = run_pera(out, with({"--set", "duration=2", "--set", "output.snapshots.width=64",
                                        "--set", "output.snapshots.height=48"},
                                       kNoPictures));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string render = std::string(PERA_BINARY) + " render " + out.string() + " --frames ";
  ASSERT_EQ(std::system((render + "4 >/dev/null").c_str()), 0);
  ASSERT_TRUE(fs::is_regular_file(out / "frames/frame_00008.png"));
  ASSERT_EQ(std::system((render + "1 >/dev/null").c_str()), 0);
  EXPECT_TRUE(fs::is_regular_file(out / "frames/frame_00002.png"));
  EXPECT_FALSE(fs::exists(out / "frames/frame_00003.png"));
  const std::string manifest = slurp(out / ".pera-run");
  EXPECT_NE(manifest.find("  - frames/frame_00002.png\n"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("frame_00003"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("  - trajectory.csv\n"), std::string::npos) << manifest;
}

// Symlinks where the previous code put its temporary files and at a final name, pointing at a
// file outside the folder: the run writes neither through them.
TEST(CliOutputs, PlantedSymlinksAreNotFollowed) {
  const fs::path out = scratch("symlinks");
  ASSERT_EQ(run_pera(out, with({"--set", "duration=1"}, kNoPictures)).exit_code, 0);
  const fs::path victim = out.parent_path() / "symlinks_victim.txt";
  std::ofstream(victim) << "precious";
  for (const char* name :
       {"trajectory.csv.tmp", "summary.yaml.tmp", "timing.yaml.tmp", "scenario.yaml.tmp"}) {
    fs::create_symlink(victim, out / name);
  }
  fs::remove(out / "timing.yaml");
  fs::create_symlink(victim, out / "timing.yaml");
  const Ended e = run_pera(out, with({"--set", "duration=1"}, kNoPictures));
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(out / "timing.yaml"));
  EXPECT_NE(slurp(out / "timing.yaml").find("wall_time_s"), std::string::npos);
}

// A disk that fills during the run (RLIMIT_FSIZE below the trajectory's size): exit 3, no
// temporary left, the previous run's files byte for byte as they were.
TEST(CliOutputs, AFullDiskExits3AndKeepsThePreviousOutputs) {
  const fs::path out = scratch("full_disk");
  ASSERT_EQ(run_pera(out, with({"--set", "duration=1"}, kNoPictures)).exit_code, 0);
  const std::string csv = slurp(out / "trajectory.csv"), summary = slurp(out / "summary.yaml");
  // 2 s of rows are about 1.1 MB; the limit stops the trajectory at 300 kB.
  const Ended e = run_pera(out, with({"--set", "duration=2"}, kNoPictures), 300 * 1024);
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_NE(e.err.find("the outputs could not be written"), std::string::npos) << e.err;
  EXPECT_TRUE(slurp(out / "trajectory.csv") == csv);
  EXPECT_TRUE(slurp(out / "summary.yaml") == summary);
  EXPECT_TRUE(temporaries(out).empty());
}

// The same with trajectory.npy (output.format: npy), whose header is written again at the end:
// a disk that fills in the middle of the rows, and one that fills at the end (RLIMIT_FSIZE just
// below the file's size), both exit 3 with the previous run's files as they were, the writer
// thread's error reported as the file's.
TEST(CliOutputs, AFullDiskExits3AndKeepsThePreviousOutputsWithNpy) {
  const fs::path out = scratch("full_disk_npy");
  const std::vector<std::string> npy{"--set", "output.format=npy"};
  ASSERT_EQ(run_pera(out, with(with({"--set", "duration=1"}, npy), kNoPictures)).exit_code, 0);
  const std::string previous = slurp(out / "trajectory.npy"), summary = slurp(out / "summary.yaml");
  // 1 s is 1001 rows of 32 doubles: 256 kB and its header.
  ASSERT_GT(previous.size(), 1001u * 32u * 8u);
  for (const rlim_t limit : {rlim_t{100 * 1024}, static_cast<rlim_t>(previous.size() - 1)}) {
    const Ended e = run_pera(out, with(with({"--set", "duration=1"}, npy), kNoPictures), limit);
    EXPECT_EQ(e.exit_code, 3) << limit << ": " << e.err;
    EXPECT_NE(e.err.find("the outputs could not be written"), std::string::npos) << e.err;
    EXPECT_TRUE(slurp(out / "trajectory.npy") == previous) << limit;
    EXPECT_TRUE(slurp(out / "summary.yaml") == summary) << limit;
    EXPECT_TRUE(temporaries(out).empty()) << limit;
  }
}

// timing.yaml gives the loop's and the writer thread's time apart: every row went through the
// writer, and each figure is a time (not negative, CPU time within what the process could use).
TEST(CliOutputs, TimingGivesTheLoopAndTheWriterApart) {
  const fs::path out = scratch("timing_sections");
  ASSERT_EQ(run_pera(out, with({"--set", "duration=1"}, kNoPictures)).exit_code, 0);
  const std::string timing = slurp(out / "timing.yaml");
  for (const char* key :
       {"\nloop:\n  wall_s: ", "\n  cpu_s: ", "\n  waited_for_writer_s: ",
        "\nwriter:\n  format: csv\n  rows: 1001\n  wall_s: ", "\n  after_loop_s: "}) {
    EXPECT_NE(timing.find(key), std::string::npos) << key << " in\n" << timing;
  }
}

// SIGINT / SIGTERM during a 300 s run, once its trajectory is being written: the run stops at
// the next tick, its recording and summary are kept and say interrupted, before the settle time
// (290 s) the after-settle errors are null, and the exit code is 128 + the signal.
TEST(CliOutputs, ASignalStopsTheRunAndKeepsTheRecording) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path out = scratch(sig == SIGINT ? "sigint" : "sigterm");
    const Child c = start_pera(
        out, with({"--set", "duration=300", "--set", "metrics.settle_time=290"}, kNoPictures));
    // Wait until the streamed trajectory has passed its first chunk (the loop is running).
    bool running = false;
    for (int i = 0; i < 3000 && !running; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(out, ec)) {
        if (e.path().filename().string().rfind(".pera-tmp.trajectory.csv.", 0) == 0 &&
            e.file_size(ec) > 300 * 1024) {
          running = true;
        }
      }
    }
    kill(c.pid, sig);
    const Ended e = wait_for(c);
    ASSERT_TRUE(running) << "the run never started writing";
    EXPECT_EQ(e.exit_code, 128 + sig) << e.err;
    const std::string summary = slurp(out / "summary.yaml");
    EXPECT_EQ(summary_value(summary, "status"), "interrupted") << summary;
    EXPECT_EQ(summary_value(summary, "interruption"),
              sig == SIGINT ? "\"interrupted by SIGINT\"" : "\"interrupted by SIGTERM\"");
    EXPECT_NE(summary.find("max_abs_after_settle_rad: null\n"), std::string::npos) << summary;
    // Every tick is a row (1 ms decimation at a 1 ms period), and the last one is complete.
    const std::string csv = slurp(out / "trajectory.csv");
    const long ticks = std::stol(summary_value(summary, "ticks"));
    // The signal came after the streamed file passed 300 KiB (the wait above) and before the
    // end: the kept recording holds at least that much, and not the whole run. (A tick count
    // would depend on the machine's speed: under the sanitizers 300 KiB is ~1000 ticks.)
    EXPECT_GT(csv.size(), 300u * 1024u);
    EXPECT_LT(ticks, 300001);
    EXPECT_EQ(lines(csv), ticks + 1);
    EXPECT_EQ(csv.back(), '\n');
    EXPECT_TRUE(temporaries(out).empty());
  }
}

// Two runs of different lengths into one folder at once, six times (the previous version, with
// fixed temporary names and no lock, left a mix in 2 of 10 tries): each time both succeed
// and the folder holds one run's set, its summary's tick count matching its trajectory's rows
// and its scenario.
TEST(CliOutputs, ConcurrentRunsLeaveOneConsistentSet) {
  const fs::path out = scratch("concurrent");
  for (int round = 0; round < 6; ++round) {
    const Child a = start_pera(out, with({"--set", "duration=2"}, kNoPictures));
    const Child b = start_pera(out, with({"--set", "duration=3"}, kNoPictures));
    const Ended ea = wait_for(a), eb = wait_for(b);
    ASSERT_EQ(ea.exit_code, 0) << ea.err;
    ASSERT_EQ(eb.exit_code, 0) << eb.err;
    const std::string summary = slurp(out / "summary.yaml");
    const long ticks = std::stol(summary_value(summary, "ticks"));
    EXPECT_TRUE(ticks == 2001 || ticks == 3001) << ticks;
    EXPECT_EQ(lines(slurp(out / "trajectory.csv")), ticks + 1);
    EXPECT_NE(slurp(out / "scenario.yaml").find(ticks == 2001 ? "duration: 2" : "duration: 3"),
              std::string::npos);
    EXPECT_TRUE(temporaries(out).empty());
  }
}

// The recording streams to disk: a 300 s run writes ten times the trajectory of a 30 s run
// (168 MB against 17 MB) and its peak resident memory must not follow. Measured (Release): 60.3
// MB for both, 0.15 MB apart; before streaming the 300 s run held its 77 MB table and the 168 MB
// CSV string. The bound, 8 MB more for the long run, is 30 times the streaming buffer (256 KiB)
// and a twentieth of what keeping the rows would cost, so it fails for anything that keeps them.
TEST(CliOutputs, MemoryDoesNotGrowWithTheRunsLength) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's quarantine makes resident memory grow with allocations";
#else
  const fs::path out = scratch("memory");
  const Ended short_run = run_pera(out, with({"--set", "duration=30"}, kNoPictures));
  ASSERT_EQ(short_run.exit_code, 0) << short_run.err;
  const Ended long_run = run_pera(out, with({"--set", "duration=300"}, kNoPictures));
  ASSERT_EQ(long_run.exit_code, 0) << long_run.err;
  const auto csv_kb = static_cast<long>(fs::file_size(out / "trajectory.csv") / 1024);
  EXPECT_GT(csv_kb, 150 * 1024);
  std::printf("peak RSS %ld kB (30 s) vs %ld kB (300 s), trajectory %ld kB\n", short_run.max_rss_kb,
              long_run.max_rss_kb, csv_kb);
  EXPECT_LT(long_run.max_rss_kb - short_run.max_rss_kb, 8 * 1024)
      << "peak RSS " << short_run.max_rss_kb << " kB (30 s) vs " << long_run.max_rss_kb
      << " kB (300 s), trajectory " << csv_kb << " kB";
  fs::remove_all(out);
#endif
}

// With snapshots (the default), the run keeps a bounded selection of rows for them
// (picture_rows.hpp), so its memory stops growing once that selection is full: at 10 ms ticks,
// 1500 s and 4500 s (1.5e5 and 4.5e5 rows) are both past it. Measured (Release): 298 MB and 313
// MB. What stays variable is where the selection is in its thinning cycle at the end (between
// half the bound and the bound, 65k-135k rows, and the renderer holds ~1.7 kB of geometry a
// row): up to ~110 MB. Keeping every row would add ~900 MB for the long run (3e5 more rows of
// the 32-value table and the renderer's geometry), so a 150 MB bound separates the two.
TEST(CliOutputs, MemoryWithSnapshotsIsBounded) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's quarantine makes resident memory grow with allocations";
#else
  const fs::path out = scratch("memory_snapshots");
  const std::vector<std::string> coarse = {"--set", "control_period=0.01",
                                           "--set", "plant.substep=0.01",
                                           "--set", "output.figures=false"};
  const Ended short_run = run_pera(out, with({"--set", "duration=1500"}, coarse));
  ASSERT_EQ(short_run.exit_code, 0) << short_run.err;
  ASSERT_TRUE(fs::exists(out / "snapshots" / "3d_final.png"));
  const Ended long_run = run_pera(out, with({"--set", "duration=4500"}, coarse));
  ASSERT_EQ(long_run.exit_code, 0) << long_run.err;
  ASSERT_TRUE(fs::exists(out / "snapshots" / "3d_final.png"));
  EXPECT_LT(long_run.max_rss_kb - short_run.max_rss_kb, 150 * 1024)
      << "peak RSS " << short_run.max_rss_kb << " kB (1500 s) vs " << long_run.max_rss_kb
      << " kB (4500 s)";
  fs::remove_all(out);
#endif
}

}  // namespace
