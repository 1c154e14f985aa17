#include "pera/render/run_pictures.hpp"

#include <sys/stat.h>
#include <time.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>

#include "pera/common/progress_bar.hpp"
#include "pera/io/run_figures.hpp"
#include "pera/io/run_output.hpp"
#include "pera/render/picture_choices.hpp"
#include "pera/render/renderer_loader.hpp"

namespace pera::render {

namespace {

// A regular file modified at or after `since`: written by this step, not left by an earlier run.
bool written_since(const std::filesystem::path& p, const timespec& since) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  return st.st_mtim.tv_sec > since.tv_sec ||
         (st.st_mtim.tv_sec == since.tv_sec && st.st_mtim.tv_nsec >= since.tv_nsec);
}

timespec now() {
  timespec t{};
  // The coarse clock is the one the kernel stamps files with: a file written after this call
  // never looks older than it.
  ::clock_gettime(CLOCK_REALTIME_COARSE, &t);
  return t;
}

}  // namespace

RunPicturesReport make_run_pictures(const std::string& run_dir, const scenario::Scenario& scenario,
                                    const sim::RecordedTable& table, const std::atomic<bool>* stop,
                                    bool quiet) {
  RunPicturesReport report;
  const timespec start = now();
  if (table.rows() > 0) {
    const double end = table.at(table.rows() - 1, table.column_index("t_s"));
    const auto requests = scenario::snapshot_requests(scenario.output.snapshots, end);
    if (!requests.empty()) {
      try {
        const RenderOutcome out = renderer().render_snapshots(run_to_draw(scenario, run_dir), table,
                                                              *robot_to_draw(scenario), requests);
        if (!out.error.empty()) {
          report.lines.push_back("no snapshots: " + out.error);
          report.failed = true;
          for (const scenario::SnapshotRequest& r : requests) {
            const std::string f = "snapshots/" + r.file;
            if (written_since(std::filesystem::path(run_dir) / f, start)) report.files.push_back(f);
          }
        } else {
          char line[160];
          std::snprintf(line, sizeof line, "%d snapshots in %s/snapshots/ (%.0f ms each)",
                        out.timing.pictures, run_dir.c_str(),
                        1e3 * out.timing.wall_s / out.timing.pictures);
          report.lines.emplace_back(line);
          for (const scenario::SnapshotRequest& r : requests) {
            report.files.push_back("snapshots/" + r.file);
          }
        }
      } catch (const std::exception& e) {
        report.lines.push_back(std::string("no snapshots: ") + e.what());
        report.failed = true;
      }
    }
  }
  if (scenario.output.video && table.rows() > 0 && !(stop && stop->load())) {
    const std::string file = scenario::video_file_name("3d");
    try {
      scenario::VideoRequest request;
      request.stop = stop;
      std::optional<common::ProgressBar> progress;
      request.progress = [&](long done, long total) {
        if (!progress) progress.emplace("video", "frames", total, 0, quiet);
        progress->update(done);
      };
      const RenderOutcome out = renderer().render_video(run_to_draw(scenario, run_dir), table,
                                                        *robot_to_draw(scenario), request);
      if (out.interrupted) {
        report.lines.push_back("no video: interrupted");
        report.interrupted = true;
      } else if (!out.error.empty()) {
        report.lines.push_back("no video: " + out.error);
        report.failed = true;
      } else {
        char line[200];
        std::snprintf(line, sizeof line, "video %s/%s: %d frames in %.1f s", run_dir.c_str(),
                      file.c_str(), out.timing.pictures, out.timing.wall_s);
        report.lines.emplace_back(line);
        report.files.push_back(file);
      }
    } catch (const std::exception& e) {
      report.lines.push_back(std::string("no video: ") + e.what());
      report.failed = true;
    }
  }
  if (scenario.output.figures && !(stop && stop->load())) {
    report.lines.push_back(
        io::make_run_figures(run_dir, io::trajectory_file_name(scenario.output.format)).message);
    // tools/plot_run.py's files, those it wrote now even if it failed later: an older one is
    // left out, so that committing the manifest removes it.
    for (const char* name : {"joints.png", "errors.png", "torques.png"}) {
      const std::string f = std::string("figures/") + name;
      if (written_since(std::filesystem::path(run_dir) / f, start)) report.files.push_back(f);
    }
  }
  return report;
}

}  // namespace pera::render
