#include "render_command.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "error_line.hpp"
#include "exit_codes.hpp"
#include "pera/common/number_text.hpp"
#include "pera/common/progress_bar.hpp"
#include "pera/io/run_folder.hpp"
#include "pera/io/run_output.hpp"
#include "pera/io/trajectory_fit.hpp"
#include "pera/io/trajectory_npy.hpp"
#include "pera/render/picture_choices.hpp"
#include "pera/render/renderer_loader.hpp"
#include "pera/scenario/frame_sequence.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/video_request.hpp"
#include "stop_signal.hpp"

namespace pera::cli {

namespace {

const char* const kHelp = R"(pera render RUN_DIR [options]

Renders pictures of a finished run from RUN_DIR/trajectory.csv (trajectory.npy when the run's
output.format is npy) and RUN_DIR/scenario.yaml,
without simulating again. Off-screen (OSMesa): no display or GPU needed.

Without options it writes the snapshots the scenario's output.snapshots asks for (default: a
final 3d and side view with the whole trace) to RUN_DIR/snapshots/, replacing the snapshots
there; --frames replaces the frame sequence; --video replaces the view's video; --at adds one
snapshot. RUN_DIR must be a pera run folder (it has a .pera-run manifest, which lists the new
pictures).

Options:
  --view 3d|side   only this view (3d: perspective, oblique; side: orthographic along the
                   normal of the desired circle's plane)
  --at T           one snapshot at time T [s] (the last recorded row at or before T)
  --frames FPS     a frame sequence RUN_DIR/frames/frame_00000.png ... at FPS frames per
                   simulated second, from one view (default 3d)
  --video [FPS]    an MP4 video (H.264, yuv420p) RUN_DIR/video_<view>.mp4 at FPS frames per
                   simulated second (default 30), from one view (default 3d), the size of the
                   snapshots (even width and height); encoded while the frames render, no PNG
                   written; a progress bar on a terminal, plain lines otherwise. Ctrl-C stops
                   it and leaves no video (exit 130)
  --max-frames N   with --frames or --video: allow up to N frames
                   (default 100000, at most 1000000); a sequence of more is refused before
                   anything is drawn
  -h, --help       this text

RUN_DIR/trajectory.csv (or .npy) is checked before drawing: at most 1 GiB, a t_s column in strictly
increasing time within the scenario's duration, finite numbers (H_J may be nan), distinct
column names, and q{i}_rad, q_d{i}_rad, e{i}_rad for each of the robot's joints and no other
q{i}_rad; an error names the file and line.

Exit codes: 0 success; 1 invalid arguments or run folder; 3 the pictures could not be written
(the temporary files removed); 130/143 a video stopped by SIGINT/SIGTERM (nothing written).
)";

// A video takes tens of seconds: SIGINT or SIGTERM stop it at the next frame, and the encoder
// removes its temporary file (stop_signal.hpp).

template <class Number>
std::optional<Number> parse_number(const std::string& s) {
  Number v{};
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// What the command line asks for. An empty view: the scenario's views (3d for a sequence).
struct RenderArgs {
  std::string run_dir, view;
  std::optional<double> at, fps, video_fps;
  std::optional<long> max_frames;
};

// The value after the option args[i], moving i onto it; nullopt (said on stderr) at the end.
std::optional<std::string> option_value(const std::vector<std::string>& args, std::size_t& i,
                                        const char* name) {
  if (i + 1 >= args.size()) {
    print_error("render: ", name, " needs a value");
    return std::nullopt;
  }
  return args[++i];
}

// Each read_* below reads the option at args[i] into r and leaves i on the last argument it
// took; false: the option is wrong, said on stderr.
bool read_view(const std::vector<std::string>& args, std::size_t& i, RenderArgs& r) {
  const auto v = option_value(args, i, "--view");
  if (!v) return false;
  if (*v != "3d" && *v != "side") {
    print_error("render: --view must be 3d or side, not '", *v, "'");
    return false;
  }
  r.view = *v;
  return true;
}

// --at T or --frames FPS: both a number, checked against their own range.
bool read_at_or_frames(const std::vector<std::string>& args, std::size_t& i, RenderArgs& r) {
  const std::string& a = args[i];
  const auto v = option_value(args, i, a.c_str());
  if (!v) return false;
  const std::optional<double> x = parse_number<double>(*v);
  if (!x || !(*x >= 0.0) || (a == "--frames" && !(*x > 0.0 && *x <= 1000.0))) {
    print_error("render: ", a, " expects ",
                (a == "--at" ? "a time >= 0 in seconds" : "frames per second in (0, 1000]"),
                ", not '", *v, "'");
    return false;
  }
  (a == "--at" ? r.at : r.fps) = *x;
  return true;
}

bool read_video(const std::vector<std::string>& args, std::size_t& i, RenderArgs& r) {
  // The rate is optional: a number after --video is it (a run folder is not a number).
  r.video_fps = scenario::kDefaultVideoFps;
  if (i + 1 < args.size() && !args[i + 1].empty() && args[i + 1][0] != '-') {
    const std::optional<double> x = parse_number<double>(args[i + 1]);
    if (x) {
      ++i;
      if (!(*x >= scenario::kMinVideoFps && *x <= scenario::kMaxVideoFps)) {
        print_error("render: --video expects frames per second in ", scenario::kVideoFpsRange,
                    ", not '", args[i], "'");
        return false;
      }
      r.video_fps = *x;
    }
  }
  return true;
}

bool read_max_frames(const std::vector<std::string>& args, std::size_t& i, RenderArgs& r) {
  const auto v = option_value(args, i, "--max-frames");
  if (!v) return false;
  const std::optional<long> n = parse_number<long>(*v);
  if (!n || *n < 1 || *n > scenario::kMaxFramesCeiling) {
    print_error("render: --max-frames expects a whole number in 1..", scenario::kMaxFramesCeiling,
                ", not '", *v, "'");
    return false;
  }
  r.max_frames = *n;
  return true;
}

// The options that only make sense together, or apart; the exit code when they do not.
std::optional<int> check_option_mix(const RenderArgs& r) {
  if (r.run_dir.empty()) {
    print_error("render: no run folder given (see pera render --help)");
    return kBadInput;
  }
  if ((r.at ? 1 : 0) + (r.fps ? 1 : 0) + (r.video_fps ? 1 : 0) > 1) {
    print_error("render: --at, --frames and --video exclude each other");
    return kBadInput;
  }
  if (r.max_frames && !r.fps && !r.video_fps) {
    print_error("render: --max-frames goes with --frames or --video");
    return kBadInput;
  }
  return std::nullopt;
}

// The arguments into r; an exit code when the command ends here (--help, or an error said on
// stderr), nullopt when it goes on.
std::optional<int> parse_args(const std::vector<std::string>& args, RenderArgs& r) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool ok = true;
    if (a == "-h" || a == "--help") {
      std::cout << kHelp;
      return kOk;
    } else if (a == "--view") {
      ok = read_view(args, i, r);
    } else if (a == "--at" || a == "--frames") {
      ok = read_at_or_frames(args, i, r);
    } else if (a == "--video") {
      ok = read_video(args, i, r);
    } else if (a == "--max-frames") {
      ok = read_max_frames(args, i, r);
    } else if (!a.empty() && a[0] == '-') {
      print_error("render: unknown option '", a, "' (see pera render --help)");
      return kBadInput;
    } else if (r.run_dir.empty()) {
      r.run_dir = a;
    } else {
      print_error("render: more than one run folder given");
      return kBadInput;
    }
    if (!ok) return kBadInput;
  }
  return check_option_mix(r);
}

// A finished run as the pictures need it: its folder, scenario (nothing built), recorded table
// and robot.
struct RecordedRun {
  std::optional<io::RunFolder> folder;
  scenario::Scenario scenario;
  sim::RecordedTable table;
  std::shared_ptr<const urdf::RobotDescription> robot;
};

// Reads and checks the run folder into run; false (said on stderr) when it is not usable.
bool read_run(const std::string& run_dir, RecordedRun& run) {
  const std::filesystem::path dir(run_dir);
  try {
    run.folder.emplace(io::RunFolder::open_existing(run_dir));
    run.scenario =
        scenario::load_spec((dir / "scenario.yaml").string());  // pictures need nothing built
    // The file the run wrote: its scenario's output.format says which.
    const std::string file = (dir / io::trajectory_file_name(run.scenario.output.format)).string();
    run.table = io::read_trajectory_file(file);
    run.robot = render::robot_to_draw(run.scenario);
    io::check_trajectory_fits(run.table, file,
                              {run.robot->dof(), run.robot->name(), run.scenario.duration});
  } catch (const std::exception& e) {
    print_error("render: ", e.what());
    return false;
  }
  return true;
}

// A video's size must suit the encoder, and a sequence must stay within its frame limit; false
// (said on stderr) when the request does not fit the run from start to end [s].
bool request_fits(const RenderArgs& r, const scenario::Scenario& scenario,
                  const std::filesystem::path& dir, double start, double end) {
  if (r.video_fps) {
    const scenario::SnapshotSpec& size = scenario.output.snapshots;
    const std::string odd = scenario::video_size_problem(size.width, size.height);
    if (!odd.empty()) {
      print_error("render: --video: ", odd, " (output.snapshots.width and height of ",
                  (dir / "scenario.yaml").string(), ")");
      return false;
    }
  }
  if (r.fps || r.video_fps) {
    const double rate = r.fps ? *r.fps : *r.video_fps;
    const char* const option = r.fps ? "--frames " : "--video ";
    const long limit = r.max_frames.value_or(scenario::kDefaultMaxFrames);
    const double frames = scenario::frame_count(start, end, rate);
    if (!(frames <= static_cast<double>(limit))) {
      print_error("render: ", option, common::format_number(rate), " over ",
                  common::format_number(start), "..", common::format_number(end), " s is ",
                  common::format_number(frames), " frames, more than the ", limit, " allowed",
                  (frames <= static_cast<double>(scenario::kMaxFramesCeiling)
                       ? " (raise the limit on purpose with --max-frames " +
                             common::format_number(frames) + ")"
                       : " (at most " + std::to_string(scenario::kMaxFramesCeiling) +
                             " with --max-frames: ask for fewer frames a second)"));
      return false;
    }
  }
  return true;
}

// What one mode drew: the files it wrote (relative to the run folder), the prefix of the earlier
// files it replaces, and how long it took.
struct Pictures {
  std::vector<std::string> written;
  std::string replaced_prefix;  // empty: nothing replaced (--at adds one picture)
  render::RenderTiming timing;
};

// The draw_* below throw what the renderer reports, for the caller to say.
render::RenderTiming timing_of(const render::RenderOutcome& out) {
  if (!out.error.empty()) throw std::runtime_error(out.error);
  return out.timing;
}

// nullopt: stopped by SIGINT or SIGTERM, nothing written.
std::optional<Pictures> draw_video(const render::RendererPlugin& plugin,
                                   const render::RunToDraw& to_draw, const RecordedRun& run,
                                   double fps, const std::string& view) {
  scenario::VideoRequest request;
  request.fps = fps;
  request.view = view;
  install_stop_handlers();
  request.stop = &g_stop;
  std::optional<common::ProgressBar> bar;
  request.progress = [&](long done, long total) {
    if (!bar) bar.emplace("video", "frames", total, 0, false);
    bar->update(done);
  };
  const render::RenderOutcome out = plugin.render_video(to_draw, run.table, *run.robot, request);
  if (out.interrupted) return std::nullopt;
  Pictures p;
  p.timing = timing_of(out);
  p.written.push_back(scenario::video_file_name(view));
  return p;
}

Pictures draw_frames(const render::RendererPlugin& plugin, const render::RunToDraw& to_draw,
                     const RecordedRun& run, double fps, const std::string& view) {
  Pictures p;
  p.timing = timing_of(plugin.render_frames(to_draw, run.table, *run.robot, fps, view));
  for (int k = 0; k < p.timing.pictures; ++k) {
    char name[40];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", k);
    p.written.emplace_back(name);
  }
  p.replaced_prefix = "frames/";
  return p;
}

// The scenario's snapshots (of one view with --view), or with --at one snapshot at that time.
Pictures draw_snapshots(const render::RendererPlugin& plugin, const render::RunToDraw& to_draw,
                        const RecordedRun& run, const RenderArgs& r, double end) {
  Pictures p;
  scenario::SnapshotSpec spec = run.scenario.output.snapshots;
  if (!r.view.empty()) spec.views = {r.view};
  if (r.at) {
    spec.times = {std::min(*r.at, end)};
    spec.every = 0.0;
    spec.final = false;
  } else {
    p.replaced_prefix = "snapshots/";
  }
  const auto requests = scenario::snapshot_requests(spec, end);
  p.timing = timing_of(plugin.render_snapshots(to_draw, run.table, *run.robot, requests));
  for (const scenario::SnapshotRequest& q : requests) p.written.push_back("snapshots/" + q.file);
  return p;
}

void print_timing(const RenderArgs& r, const std::string& view, const render::RenderTiming& t) {
  if (r.video_fps) {
    const std::string file =
        (std::filesystem::path(r.run_dir) / scenario::video_file_name(view)).string();
    std::printf(
        "%d frames in %s in %.1f s (render %.1f ms, encode %.1f ms a frame, encoding on a "
        "second thread)\n",
        t.pictures, file.c_str(), t.wall_s, 1e3 * t.render_s / t.pictures,
        1e3 * t.encode_s / t.pictures);
  } else if (r.fps) {
    std::printf(
        "%d frames in %s/frames/ in %.1f s (render %.1f ms, encode %.1f ms a frame, "
        "encoding on a second thread)\n",
        t.pictures, r.run_dir.c_str(), t.wall_s, 1e3 * t.render_s / t.pictures,
        1e3 * t.encode_s / t.pictures);
  } else {
    std::printf("%d snapshots in %s/snapshots/ (render %.1f ms, encode %.1f ms each)\n", t.pictures,
                r.run_dir.c_str(), 1e3 * t.render_s / std::max(1, t.pictures),
                1e3 * t.encode_s / std::max(1, t.pictures));
  }
}

}  // namespace

int render_command(const std::vector<std::string>& args) {
  RenderArgs r;
  if (const std::optional<int> done = parse_args(args, r)) return *done;
  const std::string chosen_view = r.view.empty() ? "3d" : r.view;

  // Everything that can be wrong with the run folder or the request is found here, before the
  // renderer is loaded: exit 1, nothing drawn. What fails after this is the drawing or writing.
  RecordedRun run;
  if (!read_run(r.run_dir, run)) return kBadInput;
  const std::size_t time_col = run.table.column_index("t_s");
  const double start = run.table.at(0, time_col);
  const double end = run.table.at(run.table.rows() - 1, time_col);
  if (!request_fits(r, run.scenario, std::filesystem::path(r.run_dir), start, end)) {
    return kBadInput;
  }
  // Under the folder's lock, so that a run into the same folder does not interleave with it.
  // Each mode replaces its own earlier pictures: the manifest lists the new ones and the files
  // of the previous set that are not written again are removed.
  try {
    // The renderer is loaded only now, once the arguments and the run folder are known good.
    const render::RendererPlugin& plugin = render::renderer();
    const render::RunToDraw to_draw = render::run_to_draw(run.scenario, r.run_dir);
    run.folder->lock();
    std::optional<Pictures> drawn;
    if (r.video_fps) {
      drawn = draw_video(plugin, to_draw, run, *r.video_fps, chosen_view);
      if (!drawn) {
        run.folder->unlock();
        const int sig = g_signal != 0 ? static_cast<int>(g_signal) : SIGINT;
        print_error("render: ", (sig == SIGINT ? "SIGINT" : "SIGTERM"),
                    ": the video was stopped; nothing was written");
        return kSignalBase + sig;
      }
    } else if (r.fps) {
      drawn = draw_frames(plugin, to_draw, run, *r.fps, chosen_view);
    } else {
      drawn = draw_snapshots(plugin, to_draw, run, r, end);
    }
    const std::string& replaced = drawn->replaced_prefix;
    run.folder->commit_manifest(drawn->written, [&](const std::string& f) {
      return !replaced.empty() && f.rfind(replaced, 0) == 0;
    });
    run.folder->unlock();
    print_timing(r, chosen_view, drawn->timing);
    return kOk;
  } catch (const render::RendererLoadError& e) {
    print_error("render: ", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    run.folder->unlock();
    print_error("render: ", e.what());
    return kOutputError;
  }
}

}  // namespace pera::cli
