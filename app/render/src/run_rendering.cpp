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

#include "pera/app/resource_paths.hpp"
#include "pera/render/png_writer.hpp"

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

std::string title_for(const app::Scenario& scenario, const std::string& view) {
  return scenario.name + " - " + (view == "3d" ? std::string("3D view") : std::string("side view"));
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

std::string default_robot_urdf() { return app::assets_dir() + "/pera/pera.urdf"; }

std::shared_ptr<const urdf::RobotDescription> robot_to_draw(const app::Scenario& scenario) {
  // The scenario's description is parsed only; drawing needs its triangles.
  const auto& parsed = scenario.plant.model.description;
  return std::make_shared<const urdf::RobotDescription>(
      urdf::load_meshes(parsed ? *parsed : urdf::RobotDescription::load(default_robot_urdf())));
}

PictureStyle picture_style_for(const app::Scenario& scenario) {
  PictureStyle style;
  if (scenario.trajectory.type == "circle") style.dash_period_s = scenario.trajectory.period / 40.0;
  style.plane_fit_from_s = scenario.trajectory.approach_duration;
  return style;
}

std::vector<SnapshotRequest> snapshot_requests(const app::SnapshotSpec& spec, double end_time) {
  std::vector<double> times = spec.times;
  if (spec.every > 0.0) {
    // k * every rather than a running sum, so that the times are what the user wrote.
    for (long k = 0; static_cast<double>(k) * spec.every <= end_time + 1e-9; ++k) {
      times.push_back(static_cast<double>(k) * spec.every);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              times.end());
  std::vector<SnapshotRequest> out;
  for (double t : times) {
    if (t > end_time + 1e-9) continue;  // a run that stopped early has no picture after its end
    for (const std::string& view : spec.views) {
      char name[64];
      std::snprintf(name, sizeof name, "%s_t%08.3f.png", view.c_str(), t);
      out.push_back({t, view, name});
    }
  }
  if (spec.final) {
    for (const std::string& view : spec.views) out.push_back({end_time, view, view + "_final.png"});
  }
  return out;
}

RenderTiming render_snapshots(const std::string& run_dir, const app::Scenario& scenario,
                              const app::RecordedTable& table,
                              const std::vector<SnapshotRequest>& requests) {
  const auto start = Clock::now();
  RenderTiming timing;
  if (requests.empty()) return timing;
  const std::shared_ptr<const urdf::RobotDescription> robot = robot_to_draw(scenario);
  RunPicture picture(*robot, table, scenario.snapshots.width, scenario.snapshots.height,
                     picture_style_for(scenario));
  const std::filesystem::path dir = make_folder(run_dir, "snapshots");
  Image image;
  for (const SnapshotRequest& r : requests) {
    const auto t0 = Clock::now();
    picture.render(r.time, picture.camera(r.view, scenario.snapshots), PictureLayers{},
                   title_for(scenario, r.view), image);
    const auto t1 = Clock::now();
    write_png((dir / r.file).string(), image);
    timing.render_s += std::chrono::duration<double>(t1 - t0).count();
    timing.encode_s += seconds_since(t1);
    ++timing.pictures;
  }
  timing.wall_s = seconds_since(start);
  return timing;
}

RenderTiming render_frames(const std::string& run_dir, const app::Scenario& scenario,
                           const app::RecordedTable& table, double fps, const std::string& view) {
  if (!(fps > 0.0 && fps <= 1000.0)) {
    throw std::invalid_argument("frames per second must be in (0, 1000]");
  }
  const auto start = Clock::now();
  const std::shared_ptr<const urdf::RobotDescription> robot = robot_to_draw(scenario);
  RunPicture picture(*robot, table, scenario.snapshots.width, scenario.snapshots.height,
                     picture_style_for(scenario));
  // One camera for the whole sequence (framed on the whole run), so the picture does not jump.
  const Camera camera = picture.camera(view, scenario.snapshots);
  const std::filesystem::path dir = make_folder(run_dir, "frames");
  const std::string title = title_for(scenario, view);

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
    const double t0 = picture.start_time();
    const auto frames = static_cast<long>(std::floor((picture.end_time() - t0) * fps + 1e-9)) + 1;
    for (long k = 0; k < frames && !queue.error(); ++k) {
      const auto r0 = Clock::now();
      Image image;
      picture.render(t0 + static_cast<double>(k) / fps, camera, PictureLayers{}, title, image);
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
