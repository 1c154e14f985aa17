// The MP4 videos (VideoEncoder, render_video), read back with FFmpeg's demuxer and h264 decoder
// (video_reader.hpp), not with the writer: the container says MP4 / H.264 / yuv420p at the asked
// size and rate, every frame is there once and in order at its time, and each decoded frame is
// the picture that was encoded up to H.264's loss. A stopped or abandoned video leaves no file.
#include "pera/render/video_encoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "pera/render/render_error.hpp"
#include "pera/render/run_picture.hpp"
#include "pera/render/run_rendering.hpp"
#include "pera/scenario/frame_sequence.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/urdf/robot_meshes.hpp"
#include "render_test_support.hpp"
#include "video_reader.hpp"

namespace pera::render {
namespace {

namespace fs = std::filesystem;
using testing::psnr_db;
using testing::VideoReader;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(PERA_TEST_OUTPUT_DIR) / "video" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Frame k of a synthetic clip: mid grey with a red 24x24 square whose left edge is at 6 k px and
// a blue bar whose height grows with k, so that neighbouring frames differ in hundreds of pixels.
Image synthetic_frame(int w, int h, int k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      const bool square = x >= 6 * k && x < 6 * k + 24 && y >= 20 && y < 44;
      const bool bar = x >= w - 16 && y < 3 * k;
      p[0] = square ? 220 : bar ? 30 : 128;
      p[1] = square ? 40 : bar ? 60 : 128;
      p[2] = square ? 40 : bar ? 200 : 128;
      p[3] = 255;
    }
  }
  return img;
}

std::vector<Image> decode_all(VideoReader& reader, std::vector<double>& times) {
  std::vector<Image> frames;
  Image img;
  double t = 0.0;
  while (reader.next(img, t)) {
    frames.push_back(img);
    times.push_back(t);
  }
  return frames;
}

TEST(VideoEncoder, FramesComeBackInOrderThroughAnIndependentDecoder) {
  const fs::path dir = scratch("synthetic");
  const int w = 160, h = 96, n = 25;
  std::vector<Image> source;
  {
    VideoEncoder encoder(dir / "clip.mp4", w, h, 25.0);
    for (int k = 0; k < n; ++k) {
      source.push_back(synthetic_frame(w, h, k));
      encoder.add(source.back());
    }
    EXPECT_EQ(encoder.frames(), n);
    EXPECT_EQ(encoder.encoder_name(), "libx264");
    encoder.finish();
  }
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"clip.mp4"});  // no temporary left

  VideoReader reader((dir / "clip.mp4").string());
  EXPECT_NE(reader.format_name().find("mp4"), std::string::npos) << reader.format_name();
  EXPECT_EQ(reader.codec_name(), "h264");
  EXPECT_EQ(reader.pixel_format(), "yuv420p");
  EXPECT_EQ(reader.width(), w);
  EXPECT_EQ(reader.height(), h);
  EXPECT_DOUBLE_EQ(reader.fps(), 25.0);
  EXPECT_EQ(reader.stated_frames(), n);
  EXPECT_EQ(reader.colour_space(), AVCOL_SPC_BT709);
  EXPECT_EQ(reader.colour_range(), AVCOL_RANGE_MPEG);
  std::vector<double> times;
  const std::vector<Image> decoded = decode_all(reader, times);
  ASSERT_EQ(decoded.size(), static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    // Presentation times k / 25 s: the MP4's time base represents them exactly up to its tick.
    EXPECT_NEAR(times[k], k / 25.0, 1e-3) << "frame " << k;
    // Flat colours and sharp edges at CRF 20: measured 38.7-45.7 dB against the source (35 dB
    // is an RMS error of 4.5 levels); against a neighbour, the square 6 px away, 23.6-28.3 dB.
    const double same = psnr_db(source[k], decoded[k]);
    EXPECT_GT(same, 35.0) << "frame " << k;
    for (const int other : {k - 1, k + 1}) {
      if (other < 0 || other >= n) continue;
      EXPECT_GT(same, psnr_db(source[other], decoded[k]) + 6.0) << "frame " << k << " vs " << other;
    }
  }
  // The square's centre keeps its colour (BT.709 both ways: a matrix mix-up moves red by ~20).
  const auto p = decoded[10].pixel(6 * 10 + 12, 32);
  EXPECT_NEAR(p[0], 220, 8);
  EXPECT_NEAR(p[1], 40, 8);
  EXPECT_NEAR(p[2], 40, 8);
}

TEST(VideoEncoder, OddSizesAndBadRatesAreRefusedBeforeAnyFile) {
  const fs::path dir = scratch("odd");
  EXPECT_THROW(VideoEncoder(dir / "a.mp4", 161, 96, 25.0), VideoError);
  EXPECT_THROW(VideoEncoder(dir / "a.mp4", 160, 95, 25.0), VideoError);
  EXPECT_THROW(VideoEncoder(dir / "a.mp4", 160, 96, 0.0), VideoError);
  EXPECT_THROW(VideoEncoder(dir / "a.mp4", 160, 96, 1001.0), VideoError);
  EXPECT_TRUE(files_in(dir).empty());
  VideoEncoder encoder(dir / "a.mp4", 160, 96, 25.0);
  EXPECT_THROW(encoder.add(synthetic_frame(80, 48, 0)), VideoError);
}

TEST(VideoEncoder, AnAbandonedVideoLeavesNothing) {
  const fs::path dir = scratch("abandoned");
  {
    VideoEncoder encoder(dir / "clip.mp4", 160, 96, 25.0);
    for (int k = 0; k < 5; ++k) encoder.add(synthetic_frame(160, 96, k));
    EXPECT_EQ(files_in(dir).size(), 1u);  // the temporary file
  }
  EXPECT_TRUE(files_in(dir).empty());
}

const char* const kScenario = R"(
duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10.0}
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
output:
  snapshots: {width: 320, height: 180}
)";

RunToDraw run_of(const scenario::Scenario& s, const fs::path& dir) {
  return {dir.string(), s.name, s.output.snapshots, PictureStyle{}};
}

// The video of a run holds the frames `pera render --frames` draws: frame k is the picture at
// k / fps, decoded back to within H.264's loss, and no other frame is as close to it.
TEST(RunVideo, EveryFrameIsThePictureAtItsTime) {
  testing::forget_display();
  const fs::path dir = scratch("run");
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "test.yaml");
  // 0.05 rad off the circle on the shoulder: the actual trace is visible beside the desired one.
  const sim::RecordedTable table = testing::circle_recording(2.0, Eigen::Vector3d(0.0, 0.05, 0.0));
  const urdf::RobotDescription robot = urdf::RobotDescription::load(testing::pera_urdf());
  scenario::VideoRequest request;
  request.fps = 10.0;
  request.view = "side";
  std::vector<long> progress;
  request.progress = [&](long done, long total) {
    progress.push_back(done);
    EXPECT_EQ(total, 21);
  };
  const RenderTiming t = render_video(run_of(s, dir), table, robot, request);
  EXPECT_EQ(t.pictures, 21);  // frame_count(0, 2, 10): 0, 0.1, ..., 2.0
  ASSERT_EQ(progress.size(), 21u);
  EXPECT_EQ(progress.back(), 21);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"video_side.mp4"});

  VideoReader reader((dir / "video_side.mp4").string());
  EXPECT_EQ(reader.width(), 320);
  EXPECT_EQ(reader.height(), 180);
  EXPECT_DOUBLE_EQ(reader.fps(), 10.0);
  std::vector<double> times;
  const std::vector<Image> decoded = decode_all(reader, times);
  ASSERT_EQ(decoded.size(), 21u);

  // The reference pictures, drawn as render_frames draws them (same camera for the sequence).
  const urdf::RobotDescription with_meshes = urdf::load_meshes(robot);
  RunPicture picture(with_meshes, table, 320, 180, PictureStyle{});
  const Camera camera = picture.camera("side", s.output.snapshots);
  std::vector<Image> expected(21);
  for (int k = 0; k < 21; ++k) {
    picture.render(k / 10.0, camera, PictureLayers{}, s.name + " - side view", expected[k]);
  }
  for (int k = 0; k < 21; ++k) {
    EXPECT_NEAR(times[k], k / 10.0, 1e-3);
    // Thin anti-aliased lines and text at 320x180, H.264's hardest case: measured 35.7-37.7 dB
    // (33 dB is an RMS error of 5.7 levels). The picture 0.1 s away (the arm moved a little, the
    // clock text changed) is 29.4-30.4 dB from the decoded frame: a frame shifted by one, or
    // drawn at another row, fails the margin of 3 dB.
    const double same = psnr_db(expected[k], decoded[k]);
    EXPECT_GT(same, 33.0) << "frame " << k;
    const int other = k < 20 ? k + 1 : k - 1;
    EXPECT_GT(same, psnr_db(expected[other], decoded[k]) + 3.0) << "frame " << k;
  }
}

// A stop request (a signal's flag) ends the video at the next frame: an exception that says so,
// and neither the video nor its temporary file is left.
TEST(RunVideo, AStopRequestLeavesNoFile) {
  testing::forget_display();
  const fs::path dir = scratch("stopped");
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "test.yaml");
  const sim::RecordedTable table = testing::circle_recording(2.0, Eigen::Vector3d::Zero());
  const urdf::RobotDescription robot = urdf::RobotDescription::load(testing::pera_urdf());
  std::atomic<bool> stop{false};
  scenario::VideoRequest request;
  request.fps = 30.0;
  request.stop = &stop;
  long drawn = 0;
  request.progress = [&](long done, long) {
    drawn = done;
    if (done == 3) stop = true;
  };
  EXPECT_THROW(render_video(run_of(s, dir), table, robot, request), RenderInterrupted);
  EXPECT_EQ(drawn, 3);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(RunVideo, AnOddPictureSizeIsRefused) {
  testing::forget_display();
  const fs::path dir = scratch("odd_run");
  scenario::Scenario s = scenario::parse_scenario(kScenario, "test.yaml");
  s.output.snapshots.width = 321;
  const sim::RecordedTable table = testing::circle_recording(1.0, Eigen::Vector3d::Zero());
  const urdf::RobotDescription robot = urdf::RobotDescription::load(testing::pera_urdf());
  EXPECT_THROW(render_video(run_of(s, dir), table, robot, scenario::VideoRequest{}), RenderError);
  EXPECT_TRUE(files_in(dir).empty());
}

}  // namespace
}  // namespace pera::render
