// Videos through the pera command: `pera render --video [FPS]` and `output.video: true` write an
// MP4 into the run folder, listed in its manifest, that FFmpeg's decoder reads back with the
// frame count and size asked for; a full disk (exit 3) and a signal (130 / 143) leave neither
// the video nor a temporary file, and the manifest as it was.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "cli_support.hpp"
#include "video_reader.hpp"

namespace pera::render {
namespace {

namespace fs = std::filesystem;
using testing::slurp;
using testing::VideoReader;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(PERA_TEST_OUTPUT_DIR) / "video_cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

using pera::tests::testing::Child;
using pera::tests::testing::Ended;
using pera::tests::testing::wait_for;

// The pera command with `args` in a child process (tests/support/child_process.hpp), its streams
// in a folder next to `dir` (not in it: a run folder holds only pera's files).
// `file_size_limit`: a full disk past that many bytes.
Child start_pera(const fs::path& dir, const std::vector<std::string>& args,
                 std::optional<rlim_t> file_size_limit = std::nullopt) {
  static int counter = 0;
  const fs::path streams =
      dir.parent_path() / (dir.filename().string() + "_streams" + std::to_string(++counter));
  return pera::tests::testing::start_pera(streams, args, {file_size_limit});
}

Ended run_pera(const fs::path& dir, const std::vector<std::string>& args,
               std::optional<rlim_t> file_size_limit = std::nullopt) {
  return wait_for(start_pera(dir, args, file_size_limit));
}

// A run of the paper simulation of `duration` s with `width` x `height` pictures and none drawn.
void make_run(const fs::path& dir, const std::string& duration, int width, int height) {
  const Ended e = run_pera(
      dir, {"run", std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml", "--out",
            dir.string(), "--quiet", "--set", "duration=" + duration, "--set",
            "metrics.settle_time=0", "--set", "output.snapshots.final=false", "--set",
            "output.figures=false", "--set", "output.snapshots.width=" + std::to_string(width),
            "--set", "output.snapshots.height=" + std::to_string(height)});
  ASSERT_EQ(e.exit_code, 0) << e.err;
}

long decoded_frames(const fs::path& file) {
  VideoReader reader(file.string());
  Image img;
  double t = 0.0;
  long n = 0;
  while (reader.next(img, t)) ++n;
  return n;
}

bool has_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().rfind(".pera-tmp.", 0) == 0) return true;
  }
  return false;
}

TEST(VideoCli, RenderWritesAVideoListedInTheManifest) {
  const fs::path dir = scratch("render");
  make_run(dir, "2", 128, 72);
  const Ended e = run_pera(dir, {"render", dir.string(), "--video", "10", "--view", "side"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  // Not a terminal: plain progress lines, the last one at the end.
  EXPECT_NE(e.err.find("video: 21/21 frames"), std::string::npos) << e.err;
  VideoReader reader((dir / "video_side.mp4").string());
  EXPECT_EQ(reader.codec_name(), "h264");
  EXPECT_EQ(reader.width(), 128);
  EXPECT_EQ(reader.height(), 72);
  EXPECT_DOUBLE_EQ(reader.fps(), 10.0);
  EXPECT_EQ(decoded_frames(dir / "video_side.mp4"), 21);  // 0, 0.1, ..., 2 s
  EXPECT_NE(slurp(dir / ".pera-run").find("  - video_side.mp4\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "frames"));  // no PNG written for a video
  // Without a rate: 30 frames a second, the 3d view, beside the side view's video.
  const Ended d = run_pera(dir, {"render", dir.string(), "--video"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(decoded_frames(dir / "video_3d.mp4"), 61);
  const std::string manifest = slurp(dir / ".pera-run");
  EXPECT_NE(manifest.find("  - video_3d.mp4\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("  - video_side.mp4\n"), std::string::npos) << manifest;
  EXPECT_FALSE(has_temporaries(dir));
}

TEST(VideoCli, BadVideoRequestsAreRefusedBeforeDrawing) {
  const fs::path odd = scratch("refused_odd"), even = scratch("refused");
  make_run(odd, "2", 129, 72);
  make_run(even, "2", 128, 72);
  const std::string odd_manifest = slurp(odd / ".pera-run"), manifest = slurp(even / ".pera-run");
  struct Case {
    fs::path dir;
    std::vector<std::string> args;
    std::string expected;
  };
  const Case cases[] = {
      {odd, {"--video"}, "needs an even width and height (H.264 in yuv420p), not 129x72"},
      {even, {"--video", "0"}, "--video expects frames per second in [0.01, 1000], not '0'"},
      // Below the floor the encoder's time base is not representable (libx264 refused 1e-6).
      {even,
       {"--video", "1e-300"},
       "--video expects frames per second in [0.01, 1000], not '1e-300'"},
      {even,
       {"--video", "0.0099"},
       "--video expects frames per second in [0.01, 1000], not '0.0099'"},
      {even, {"--video", "30", "--frames", "30"}, "--at, --frames and --video exclude each other"},
      // 1000 fps over 2 s: 2001 frames, within the default budget, not within this one.
      {even, {"--video", "1000", "--max-frames", "100"}, "is 2001 frames, more than the 100"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"render", c.dir.string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Ended e = run_pera(c.dir, args);
    EXPECT_EQ(e.exit_code, 1) << c.args.back() << ": " << e.err;
    EXPECT_NE(e.err.find(c.expected), std::string::npos) << e.err;
  }
  EXPECT_EQ(slurp(odd / ".pera-run"), odd_manifest);
  EXPECT_EQ(slurp(even / ".pera-run"), manifest);
  EXPECT_FALSE(fs::exists(odd / "video_3d.mp4"));
  EXPECT_FALSE(fs::exists(even / "video_3d.mp4"));
}

// output.video: true makes `pera run` write video_3d.mp4 at 30 fps from the rows it kept for
// its pictures; an odd size is refused by the loader, naming the key.
TEST(VideoCli, RunWritesTheVideoTheScenarioAsksFor) {
  const fs::path dir = scratch("run");
  const std::string config = std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml";
  const std::vector<std::string> base{"run",   config,
                                      "--out", dir.string(),
                                      "--set", "duration=2",
                                      "--set", "metrics.settle_time=0",
                                      "--set", "output.figures=false",
                                      "--set", "output.video=true",
                                      "--set", "output.snapshots.final=false",
                                      "--set", "output.snapshots.height=72"};
  std::vector<std::string> odd = base;
  odd.insert(odd.end(), {"--set", "output.snapshots.width=127"});
  const Ended refused = run_pera(dir, odd);
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_NE(refused.err.find("output.snapshots.width: output.snapshots.width is 127: "
                             "output.video needs an even width and height"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir));

  std::vector<std::string> ok = base;
  ok.insert(ok.end(), {"--set", "output.snapshots.width=128"});
  const Ended e = run_pera(dir, ok);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(decoded_frames(dir / "video_3d.mp4"), 61);
  VideoReader reader((dir / "video_3d.mp4").string());
  EXPECT_EQ(reader.width(), 128);
  EXPECT_EQ(reader.height(), 72);
  EXPECT_NE(slurp(dir / ".pera-run").find("  - video_3d.mp4\n"), std::string::npos);
  EXPECT_FALSE(has_temporaries(dir));
}

// A video larger than the file size limit (RLIMIT_FSIZE: writes past it fail as on a full
// disk): exit 3, the previous video byte for byte, no temporary, the manifest unchanged.
TEST(VideoCli, AFullDiskExits3AndKeepsThePreviousVideo) {
  const fs::path dir = scratch("full_disk");
  make_run(dir, "2", 320, 180);
  const Ended first = run_pera(dir, {"render", dir.string(), "--video", "30"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string video = slurp(dir / "video_3d.mp4");
  const std::string manifest = slurp(dir / ".pera-run");
  const rlim_t limit = 4096;
  ASSERT_GT(video.size(), 2 * limit) << "the video must be larger than the limit";
  const Ended e = run_pera(dir, {"render", dir.string(), "--video", "30"}, limit);
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_NE(e.err.find("video_3d.mp4"), std::string::npos) << e.err;
  EXPECT_TRUE(slurp(dir / "video_3d.mp4") == video);
  EXPECT_EQ(slurp(dir / ".pera-run"), manifest);
  EXPECT_FALSE(has_temporaries(dir));
}

// SIGINT or SIGTERM while a long video encodes (after its first progress line): pera stops at
// the next frame and exits 128 + the signal, leaving no video and no temporary file.
TEST(VideoCli, ASignalStopsTheVideoAndLeavesNoFile) {
  const fs::path dir = scratch("signal");
  make_run(dir, "30", 640, 360);
  const std::string manifest = slurp(dir / ".pera-run");
  for (const int sig : {SIGINT, SIGTERM}) {
    const Child c = start_pera(dir, {"render", dir.string(), "--video", "30"});
    bool started = false;
    for (int i = 0; i < 6000 && !started; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      started = slurp(c.err).find("video: ") != std::string::npos;
    }
    kill(c.pid, sig);
    const Ended e = wait_for(c);
    ASSERT_TRUE(started) << "no progress line: " << e.err;
    // 901 frames of 640x360 take 10 s or more: the first line (90 frames) comes long before.
    EXPECT_EQ(e.err.find("video: 901/901"), std::string::npos) << "finished before the signal";
    EXPECT_EQ(e.exit_code, 128 + sig) << e.err;
    EXPECT_NE(e.err.find("the video was stopped; nothing was written"), std::string::npos) << e.err;
    EXPECT_FALSE(fs::exists(dir / "video_3d.mp4"));
    EXPECT_FALSE(has_temporaries(dir));
    EXPECT_EQ(slurp(dir / ".pera-run"), manifest);
  }
}

}  // namespace
}  // namespace pera::render
