// Cost of a 1280x720 snapshot of the paper run on llvmpipe with 4x MSAA: rendering (scene
// building, drawing, resolve, read-out) and PNG encoding measured apart; and the H.264 encoding
// of the paper run's 901-frame video on its own (decoding its frames back and encoding them
// again, less the decoding alone). A measurement, not a test: run
// build/tests/render/render_bench.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "pera/render/picture_choices.hpp"
#include "pera/render/png_writer.hpp"
#include "pera/render/run_picture.hpp"
#include "pera/render/run_rendering.hpp"
#include "pera/render/video_encoder.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/robot_meshes.hpp"
#include "video_reader.hpp"

namespace {

using namespace pera;

struct PaperRun {
  scenario::Scenario scenario;
  pera::sim::Result result;
  urdf::RobotDescription robot;
  PaperRun()
      : scenario(scenario::load_scenario(std::string(PERA_SOURCE_DIR) +
                                         "/configs/paper_simulation.yaml")),
        result(scenario::run_scenario(scenario)),
        robot(urdf::load_meshes(urdf::RobotDescription::load(render::default_robot_urdf()))) {}
};

PaperRun& paper_run() {
  static PaperRun run;
  return run;
}

void BM_RenderFrame(benchmark::State& state, const char* view) {
  unsetenv("DISPLAY");
  PaperRun& run = paper_run();
  render::RunPicture picture(run.robot, run.result.trajectory, 1280, 720,
                             render::picture_style_for(run.scenario));
  const render::Camera camera = picture.camera(view, run.scenario.output.snapshots);
  render::Image image;
  picture.render(0.0, camera, {}, "warm-up", image);  // compiles the shaders (~160 ms once)
  double t = 0.0;
  for (auto _ : state) {
    picture.render(t, camera, {}, "paper_simulation", image);
    t = t >= 30.0 ? 0.0 : t + 1.0 / 30.0;
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK_CAPTURE(BM_RenderFrame, 3d, "3d")->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(BM_RenderFrame, side, "side")->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_EncodePng(benchmark::State& state) {
  unsetenv("DISPLAY");
  PaperRun& run = paper_run();
  render::RunPicture picture(run.robot, run.result.trajectory, 1280, 720,
                             render::picture_style_for(run.scenario));
  render::Image image;
  picture.render(30.0, picture.camera("3d", run.scenario.output.snapshots), {}, "paper_simulation",
                 image);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = render::encode_png(image, static_cast<int>(state.range(0)));
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1e3;
}
BENCHMARK(BM_EncodePng)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The paper run's video at 30 fps, 1280x720 (901 frames), made once through render_video.
const std::string& paper_video() {
  static const std::string path = [] {
    unsetenv("DISPLAY");
    PaperRun& run = paper_run();
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("pera_render_bench_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    scenario::SnapshotSpec spec = run.scenario.output.snapshots;
    render::render_video(
        {dir.string(), "paper_simulation", spec, render::picture_style_for(run.scenario)},
        run.result.trajectory, urdf::RobotDescription::load(render::default_robot_urdf()),
        scenario::VideoRequest{});
    return (dir / scenario::video_file_name("3d")).string();
  }();
  return path;
}

// Decodes the paper video's frames and, with `encode`, encodes each again (VideoEncoder:
// libx264 veryfast, CRF 20): the difference of the two is the encoding's cost.
void BM_Video901Frames(benchmark::State& state, bool encode) {
  const std::string& source = paper_video();
  const std::string copy = source + ".again.mp4";
  long frames = 0;
  for (auto _ : state) {
    render::testing::VideoReader reader(source);
    std::optional<render::VideoEncoder> encoder;
    if (encode) encoder.emplace(copy, reader.width(), reader.height(), reader.fps());
    render::Image image;
    double t = 0.0;
    frames = 0;
    while (reader.next(image, t)) {
      if (encoder) encoder->add(image);
      ++frames;
    }
    if (encoder) encoder->finish();
  }
  state.counters["frames"] = static_cast<double>(frames);
  if (encode) {
    state.counters["mp4_kB"] = static_cast<double>(std::filesystem::file_size(copy)) / 1e3;
  }
}
BENCHMARK_CAPTURE(BM_Video901Frames, decode, false)
    ->Unit(benchmark::kSecond)
    ->Iterations(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Video901Frames, decode_and_encode, true)
    ->Unit(benchmark::kSecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
