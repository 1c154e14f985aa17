#include "pera/render/run_rendering.hpp"

#include "pera/urdf/robot_meshes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <thread>

#include "pera/common/real_folder.hpp"
#include "pera/render/frame_queue.hpp"
#include "pera/render/png_writer.hpp"
#include "pera/render/render_error.hpp"
#include "pera/render/run_picture.hpp"
#include "pera/render/video_encoder.hpp"
#include "pera/scenario/frame_sequence.hpp"

namespace pera::render {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A real folder of the run folder (never through a symlink: common/real_folder.hpp); the run
// folder itself is made if a caller of the library has not.
std::filesystem::path make_folder(const std::string& run_dir, const char* name) {
  std::error_code ec;
  std::filesystem::create_directories(run_dir, ec);
  return common::real_subfolder(run_dir, name);
}

std::string format_count(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(x) < 1e15 ? "%.0f" : "%.6g", x);
  return buf;
}

std::string title_for(const RunToDraw& run, const std::string& view) {
  return run.title + " - " + (view == "3d" ? std::string("3D view") : std::string("side view"));
}

// The frames of a sequence at `fps` over the recording: checked as a double before the
// conversion, and before anything is written, since a recording's times could make it anything
// (the pera command holds it to a smaller budget first).
long checked_frame_count(const RunPicture& picture, double fps) {
  const double count = scenario::frame_count(picture.start_time(), picture.end_time(), fps);
  if (!(count >= 1.0 && count <= static_cast<double>(scenario::kMaxFramesCeiling))) {
    throw RenderError("a sequence of " + format_count(count) + " frames: at most " +
                      std::to_string(scenario::kMaxFramesCeiling) + " are drawn at once");
  }
  return static_cast<long>(count);
}

}  // namespace

RenderTiming render_snapshots(const RunToDraw& run, const sim::RecordedTable& table,
                              const urdf::RobotDescription& robot,
                              const std::vector<scenario::SnapshotRequest>& requests) {
  const auto start = Clock::now();
  RenderTiming timing;
  if (requests.empty()) return timing;
  // The description is parsed only; drawing needs its triangles.
  const urdf::RobotDescription with_meshes = urdf::load_meshes(robot);
  RunPicture picture(with_meshes, table, run.settings.width, run.settings.height, run.style);
  const std::filesystem::path dir = make_folder(run.run_dir, "snapshots");
  Image image;
  for (const scenario::SnapshotRequest& r : requests) {
    const auto t0 = Clock::now();
    picture.render(r.time, picture.camera(r.view, run.settings), PictureLayers{},
                   title_for(run, r.view), image);
    const auto t1 = Clock::now();
    write_png((dir / r.file).string(), image);
    timing.render_s += std::chrono::duration<double>(t1 - t0).count();
    timing.encode_s += seconds_since(t1);
    ++timing.pictures;
  }
  timing.wall_s = seconds_since(start);
  return timing;
}

RenderTiming render_frames(const RunToDraw& run, const sim::RecordedTable& table,
                           const urdf::RobotDescription& robot, double fps,
                           const std::string& view) {
  if (!(fps > 0.0 && fps <= 1000.0)) {
    throw std::invalid_argument("frames per second must be in (0, 1000]");
  }
  const auto start = Clock::now();
  // The description is parsed only; drawing needs its triangles.
  const urdf::RobotDescription with_meshes = urdf::load_meshes(robot);
  RunPicture picture(with_meshes, table, run.settings.width, run.settings.height, run.style);
  const double first = picture.start_time();
  const long frames = checked_frame_count(picture, fps);
  // One camera for the whole sequence (framed on the whole run), so the picture does not jump.
  const Camera camera = picture.camera(view, run.settings);
  const std::filesystem::path dir = make_folder(run.run_dir, "frames");
  const std::string title = title_for(run, view);

  RenderTiming timing;
  FrameQueue<std::pair<Image, std::string>> queue;
  double encode_s = 0.0;
  std::thread encoder([&] {
    try {
      while (auto item = queue.pop()) {
        const auto t0 = Clock::now();
        write_png(item->second, item->first);
        encode_s += seconds_since(t0);
      }
    } catch (...) {
      queue.fail(std::current_exception());
    }
  });
  try {
    for (long k = 0; k < frames && !queue.error(); ++k) {
      const auto r0 = Clock::now();
      Image image;
      picture.render(first + static_cast<double>(k) / fps, camera, PictureLayers{}, title, image);
      timing.render_s += seconds_since(r0);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05ld.png", k);
      queue.push({std::move(image), (dir / name).string()});
      ++timing.pictures;
    }
  } catch (...) {
    queue.close();
    encoder.join();
    throw;
  }
  queue.close();
  encoder.join();
  if (std::exception_ptr e = queue.error()) std::rethrow_exception(e);
  timing.encode_s = encode_s;
  timing.wall_s = seconds_since(start);
  return timing;
}

RenderTiming render_video(const RunToDraw& run, const sim::RecordedTable& table,
                          const urdf::RobotDescription& robot,
                          const scenario::VideoRequest& request) {
  const double fps = request.fps;
  if (!(fps >= scenario::kMinVideoFps && fps <= scenario::kMaxVideoFps)) {
    throw std::invalid_argument(std::string("frames per second must be in ") +
                                scenario::kVideoFpsRange);
  }
  if (request.view != "3d" && request.view != "side") {
    throw std::invalid_argument("the view must be 3d or side, not '" + request.view + "'");
  }
  const std::string odd = scenario::video_size_problem(run.settings.width, run.settings.height);
  if (!odd.empty()) throw RenderError(odd);
  const auto start = Clock::now();
  const urdf::RobotDescription with_meshes = urdf::load_meshes(robot);
  RunPicture picture(with_meshes, table, run.settings.width, run.settings.height, run.style);
  const double first = picture.start_time();
  const long frames = checked_frame_count(picture, fps);
  const Camera camera = picture.camera(request.view, run.settings);
  const std::string title = title_for(run, request.view);
  VideoEncoder encoder(std::filesystem::path(run.run_dir) / scenario::video_file_name(request.view),
                       run.settings.width, run.settings.height, fps);

  // Frame k renders here while the encoder thread converts and encodes frame k - 1 (and x264
  // runs its own threads): the encoding is mostly hidden behind the rendering.
  RenderTiming timing;
  FrameQueue<Image> queue;
  double encode_s = 0.0;
  std::thread encoder_thread([&] {
    try {
      while (auto image = queue.pop()) {
        const auto t0 = Clock::now();
        encoder.add(*image);
        encode_s += seconds_since(t0);
      }
    } catch (...) {
      queue.fail(std::current_exception());
    }
  });
  bool interrupted = false;
  try {
    for (long k = 0; k < frames && !queue.error(); ++k) {
      if (request.stop && request.stop->load(std::memory_order_relaxed)) {
        interrupted = true;
        break;
      }
      const auto r0 = Clock::now();
      Image image;
      picture.render(first + static_cast<double>(k) / fps, camera, PictureLayers{}, title, image);
      timing.render_s += seconds_since(r0);
      queue.push(std::move(image));
      ++timing.pictures;
      if (request.progress) request.progress(k + 1, frames);
    }
  } catch (...) {
    queue.close();
    encoder_thread.join();
    throw;
  }
  queue.close();
  encoder_thread.join();
  if (std::exception_ptr e = queue.error()) std::rethrow_exception(e);
  // The encoder, never finished, removes its temporary file as it goes.
  if (interrupted) throw RenderInterrupted();
  const auto f0 = Clock::now();
  encoder.finish();
  timing.encode_s = encode_s + seconds_since(f0);
  timing.wall_s = seconds_since(start);
  return timing;
}

}  // namespace pera::render
