#include "pera/render/run_rendering.hpp"

#include "pera/urdf/robot_meshes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "pera/render/frame_sequence.hpp"
#include "pera/render/png_writer.hpp"
#include "pera/render/render_error.hpp"
#include "pera/render/run_picture.hpp"

namespace pera::render {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::filesystem::path make_folder(const std::string& run_dir, const char* name) {
  const std::filesystem::path dir = std::filesystem::path(run_dir) / name;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  return dir;
}

std::string format_count(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(x) < 1e15 ? "%.0f" : "%.6g", x);
  return buf;
}

std::string title_for(const RunToDraw& run, const std::string& view) {
  return run.title + " - " + (view == "3d" ? std::string("3D view") : std::string("side view"));
}

// Hands finished frames from the render thread to the encoder thread: at most one frame
// waiting, so memory stays at three frames whatever the sequence length.
class FrameQueue {
 public:
  void push(Image image, std::string path) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return !slot_ || failed_; });
    if (failed_) return;
    slot_.emplace(std::move(image), std::move(path));
    ready_.notify_one();
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_one();
  }
  // Blocks until a frame is there or the queue is closed and empty.
  std::optional<std::pair<Image, std::string>> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return slot_.has_value() || closed_; });
    if (!slot_) return std::nullopt;
    auto item = std::move(slot_);
    slot_.reset();
    space_.notify_one();
    return item;
  }
  void fail(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    failed_ = true;
    error_ = e;
    slot_.reset();
    space_.notify_all();
  }
  std::exception_ptr error() {
    std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::optional<std::pair<Image, std::string>> slot_;
  bool closed_ = false, failed_ = false;
  std::exception_ptr error_;
};

}  // namespace

RenderTiming render_snapshots(const RunToDraw& run, const app::RecordedTable& table,
                              const urdf::RobotDescription& robot,
                              const std::vector<SnapshotRequest>& requests) {
  const auto start = Clock::now();
  RenderTiming timing;
  if (requests.empty()) return timing;
  // The description is parsed only; drawing needs its triangles.
  const urdf::RobotDescription with_meshes = urdf::load_meshes(robot);
  RunPicture picture(with_meshes, table, run.settings.width, run.settings.height, run.style);
  const std::filesystem::path dir = make_folder(run.run_dir, "snapshots");
  Image image;
  for (const SnapshotRequest& r : requests) {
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

RenderTiming render_frames(const RunToDraw& run, const app::RecordedTable& table,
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
  // Checked as a double before the conversion, and before anything is written: a recording's
  // times could make it anything (the pera command holds it to a smaller budget first).
  const double count = frame_count(first, picture.end_time(), fps);
  if (!(count >= 1.0 && count <= static_cast<double>(kMaxFramesCeiling))) {
    throw RenderError("a sequence of " + format_count(count) + " frames: at most " +
                      std::to_string(kMaxFramesCeiling) + " are drawn at once");
  }
  const auto frames = static_cast<long>(count);
  // One camera for the whole sequence (framed on the whole run), so the picture does not jump.
  const Camera camera = picture.camera(view, run.settings);
  const std::filesystem::path dir = make_folder(run.run_dir, "frames");
  const std::string title = title_for(run, view);

  RenderTiming timing;
  FrameQueue queue;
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
      queue.push(std::move(image), (dir / name).string());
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

}  // namespace pera::render
