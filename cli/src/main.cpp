// The `pera` command: run PERA tracking scenarios from YAML files.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "certificate_progress.hpp"
#include "compare_command.hpp"
#include "error_line.hpp"
#include "exit_codes.hpp"
#include "pera/cli/certificate_command.hpp"
#include "pera/cli/check_report.hpp"
#include "pera/cli/gain_check.hpp"
#include "pera/cli/key_listing.hpp"
#include "pera/common/atomic_file.hpp"
#include "pera/io/certificate_report.hpp"
#include "pera/io/run_folder.hpp"
#include "pera/io/run_output.hpp"
#include "pera/io/run_purpose.hpp"
#include "pera/io/trajectory_stream.hpp"
#include "pera/render/run_pictures.hpp"
#include "pera/scenario/picture_rows.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_cost.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/tune.hpp"
#include "render_command.hpp"
#include "stop_signal.hpp"
#include "sweep_command.hpp"
#include "tune_command.hpp"

namespace {

// Exit codes (stated in the help text) and the stop signals: the command's one table and one
// handler (exit_codes.hpp, stop_signal.hpp).
using pera::cli::g_signal;
using pera::cli::g_stop;
using pera::cli::install_stop_handlers;
using pera::cli::kBadInput;
using pera::cli::kOk;
using pera::cli::kOutputError;
using pera::cli::kRunFailed;
using pera::cli::kSignalBase;
using pera::cli::print_error;
using pera::cli::signal_name;

const char* const kMainHelp =
    R"(pera: a simulation bench for the PERA arm and passivity-based tracking controllers

Usage:
  pera run SCENARIO.yaml [--out DIR] [--set key.path=value ...] [--quiet]
  pera check SCENARIO.yaml [--set key.path=value ...] [--certificate FILE] [--coupled]
  pera check --keys [KEY]
  pera render RUN_DIR [--view 3d|side] [--at t | --frames FPS | --video [FPS]] [--max-frames N]
  pera sweep SWEEP.yaml [--out DIR] [--threads N] [--shard K/N] [--quiet]
  pera sweep merge SHARD_DIR... --out DIR
  pera tune TUNE.yaml --out DIR [--threads N] [--quiet]
  pera compare RUN_A RUN_B [--out DIR] [--tolerance RAD]
  pera help | --help | -h
  pera run --help | pera render --help | pera sweep --help | pera compare --help

Commands:
  run     simulate the scenario and write its run folder (trajectory.csv, summary.yaml,
          timing.yaml, scenario.yaml, snapshots/, figures/)
  render  re-render a run folder's snapshots, a frame sequence or an MP4 video from its
          trajectory.csv
  check   validate the scenario (with its overrides) and print what it will cost; with
          --certificate FILE also the saturated law's torque certificate (a table, and YAML
          into FILE; docs/torque_certificate.md); with --coupled also the coupled closed
          loop's growth a tick (Floquet, along the run's orbit, sensor delay included:
          seconds of CPU; also with metrics.coupled_loop: true; docs/loop_analysis.md);
          with --keys, the scenario keys (or those
          under KEY, e.g. controller): type, range, unit, default and meaning
  sweep   run a scenario over a grid or random draws of its parameters, in parallel
  tune    optimise gains under the limits (no clamping, the torque certificate holding)
  compare two run folders of the same robot joint by joint: the largest |q_A - q_B|, when, and
          the two summaries side by side; exit 4 when they differ beyond --tolerance

Exit codes:
  0    success
  1    invalid scenario or arguments, or an output folder that cannot be used (not creatable,
       not writable, or not empty and not a pera run folder): found before simulating, nothing
       written
  2    the run failed after it started (NaN, divergence, an exception, out of memory): what was
       recorded is kept, summary.yaml says status: failed and why
  3    the outputs could not be written (e.g. disk full): the previous outputs are intact
  4    pera compare: the two runs differ (beyond the tolerance, or one stopped before the other)
  130  interrupted by SIGINT (143: SIGTERM): what was recorded is kept, status: interrupted
)";

const char* const kRunHelp = R"(pera run SCENARIO.yaml [options]

Simulates the scenario: at every control period the controller reads the plant's joint angles
and its torque is applied over the period. Outputs go to the scenario's output.dir (default
runs/<name>), each file written completely or not at all. The folder must be new, empty or a
previous pera run folder (it has a .pera-run manifest); a run replaces a previous run's files
as a whole. Ctrl-C (SIGINT) or SIGTERM stops the run at the next tick and keeps what was
recorded; during the torque certificate after the loop, it stops the certificate and keeps the
whole recording (status: interrupted, no certificate radius); a second one ends pera at once.

Options:
  --out DIR               write the run folder here instead of output.dir
  --set key.path=value    override one scenario value (repeatable, applied in order), e.g.
                            --set control_period=1e-4
                            --set controller.alpha=[11,1.7,6]
                          validated like the file itself; errors name the key path
  --quiet                 print nothing but errors
  -h, --help              this text

Exit codes: 0 success; 1 invalid input or unusable output folder (nothing written); 2 the run
failed after it started (recording kept); 3 outputs not written; 130/143 SIGINT/SIGTERM.

See README.md for the scenario keys and the output columns.
)";

struct Args {
  std::string command;
  std::string scenario;
  std::optional<std::string> out_dir;
  std::vector<pera::scenario::Override> overrides;
  std::optional<std::string> certificate;  ///< check: write the torque certificate here
  bool keys = false;                       ///< check --keys: list the scenario keys
  bool coupled = false;                    ///< check --coupled: the coupled loop's figure
  bool quiet = false;
  bool help = false;
};

// Returns an error message, empty when the arguments are fine.
std::string parse_args(int argc, char** argv, Args& a) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return "no command given (try pera --help)";
  a.command = args[0];
  if (a.command == "--help" || a.command == "-h" || a.command == "help") {
    a.help = true;
    return {};
  }
  if (a.command != "run" && a.command != "check") {
    return "unknown command '" + a.command +
           "' (expected run, check, render, sweep, tune or compare; see pera --help)";
  }
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument(std::string(name) + " needs a value");
      return args[++i];
    };
    if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (s == "--out") {
      a.out_dir = value("--out");
      if (a.out_dir->empty()) return "--out needs a folder, not an empty string";
    } else if (s == "--set") {
      a.overrides.push_back({value("--set")});
    } else if (s.rfind("--set=", 0) == 0) {
      a.overrides.push_back({s.substr(6)});
    } else if (s.rfind("--out=", 0) == 0) {
      a.out_dir = s.substr(6);
      if (a.out_dir->empty()) return "--out needs a folder, not an empty string";
    } else if (s == "--certificate" || s.rfind("--certificate=", 0) == 0) {
      if (a.command != "check") return "--certificate is an option of pera check";
      a.certificate = s == "--certificate" ? value("--certificate") : s.substr(14);
      if (a.certificate->empty()) return "--certificate needs a file, not an empty string";
    } else if (s == "--coupled") {
      if (a.command != "check") return "--coupled is an option of pera check";
      a.coupled = true;
    } else if (s == "--keys") {
      if (a.command != "check") return "--keys is an option of pera check";
      a.keys = true;
    } else if (s == "--quiet" || s == "-q") {
      a.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      return "unknown option '" + s + "' (see pera " + a.command + " --help)";
    } else if (a.scenario.empty()) {
      a.scenario = s;
    } else {
      return "more than one scenario file given ('" + a.scenario + "', '" + s + "')";
    }
  }
  if (a.keys) {
    // The scenario argument, if any, is the key to list under.
    if (!a.overrides.empty() || a.certificate || a.out_dir || a.coupled) {
      return "--keys lists the scenario keys: it takes a key, not a scenario's options";
    }
    return {};
  }
  if (!a.help && a.scenario.empty()) return "no scenario file given (see pera run --help)";
  return {};
}

std::string list(const pera::Vector& v, const char* fmt) {
  std::string s = "[";
  char buf[64];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, fmt, v(i));
    s += (i ? ", " : "") + std::string(buf);
  }
  return s + "]";
}

void print_summary(const pera::scenario::Scenario& s, const pera::sim::Result& r,
                   const std::string& dir) {
  const auto& m = r.metrics;
  std::printf("%s: %ld ticks, %.6g s simulated in %.3f s (real-time factor %.0f)\n", s.name.c_str(),
              m.ticks, m.simulated_time, r.wall_time_s,
              r.wall_time_s > 0 ? m.simulated_time / r.wall_time_s : 0.0);
  if (m.ticks_after_settle > 0) {
    std::printf("  max |error| after %.6g s: %s rad\n", m.settle_time,
                list(m.max_abs_error_after_settle, "%.4g").c_str());
  } else {
    std::printf("  max |error| after %.6g s: none (no tick after it)\n", m.settle_time);
  }
  std::printf("  max |command|:           %s N m (limits %s)\n",
              list(m.max_abs_command, "%.4g").c_str(), list(m.torque_limit, "%.4g").c_str());
  long clamps = 0;
  for (int i = 0; i < s.dof(); ++i) clamps += m.clamp_count[static_cast<std::size_t>(i)];
  std::printf("  clamped ticks:           %ld\n", clamps);
  std::printf("  outputs:                 %s/\n", dir.c_str());
  std::fflush(stdout);  // the warnings on stderr after the summary they qualify
  for (const std::string& w : pera::io::run_purpose(s, r).warnings) print_error("warning: ", w);
}

int check_command(const pera::scenario::Setup& setup, const std::optional<std::string>& certificate,
                  bool coupled) {
  try {
    pera::scenario::check_builds(setup);
  } catch (const pera::scenario::ScenarioError& e) {
    print_error(e.what());
    return kBadInput;
  }
  // The certificate is the check's long part (seconds to minutes for many joints): it reads
  // the stop flag, so that SIGINT / SIGTERM end the check within a fraction of a second.
  install_stop_handlers();
  // With --certificate, the gain check reads the certificate with bounds, whose table follows:
  // one computation, and the line agrees with the table.
  std::cout << pera::cli::check_report(setup);
  std::cout.flush();  // before the certificate's progress on stderr
  // metrics.certificate off: none for the plain check either (the line says so); asked for
  // with --certificate, computed all the same.
  const bool with_certificate =
      certificate.has_value() ||
      setup.scenario().certificate != pera::scenario::CertificateMode::kOff;
  pera::cli::CertificateProgressDisplay progress(/*quiet=*/false);
  const pera::cli::GainCheck gains = pera::cli::gain_check(
      setup, with_certificate,
      /*certificate_bounds=*/certificate.has_value(), &g_stop, progress.callback());
  progress.finish();
  for (const std::string& line : gains.lines) std::cout << "  " << line << "\n";
  bool coupled_interrupted = false;
  if ((coupled || setup.scenario().coupled_loop) && !gains.interrupted) {
    std::cout.flush();  // before the walk's progress on stderr
    pera::cli::CertificateProgressDisplay walk(/*quiet=*/false, "coupled loop", "ticks");
    const pera::cli::CoupledCheck c = pera::cli::coupled_check(setup, &g_stop, walk.callback());
    walk.finish();
    std::cout << "  " << c.line << "\n";
    coupled_interrupted = c.interrupted;
  }
  if (!with_certificate && setup.has_certificate()) {
    std::cout << "  certificate:    not computed (metrics.certificate is off)\n";
  }
  for (const std::string& w : gains.warnings) print_error("warning: ", w);
  if (certificate) {
    // Stopped in the gain check's certificate: this one stops at once and says what of FILE.
    const int code =
        pera::cli::certificate_command(setup, *certificate, std::cout, std::cerr, &g_stop);
    if (code != kOk || g_signal == 0) return code;
  } else if (gains.interrupted || coupled_interrupted) {
    const int sig = g_signal != 0 ? static_cast<int>(g_signal) : SIGINT;
    print_error(setup.scenario().source, ": ", signal_name(sig), ": the check was stopped before ",
                gains.interrupted ? "its torque certificate" : "its coupled loop", " finished");
    return kSignalBase + sig;
  }
  // The signal came after everything was computed: the report is whole, the exit code still
  // says the check was signalled (as for a run).
  if (g_signal != 0) {
    print_error(setup.scenario().source, ": ", signal_name(g_signal),
                " after the check: its report is complete");
    return kSignalBase + g_signal;
  }
  return kOk;
}

void print_pictures(const pera::render::RunPicturesReport& pictures, bool quiet) {
  for (const std::string& line : pictures.lines) {
    if (pictures.failed || pictures.interrupted) {
      print_error(line);
    } else if (!quiet) {
      std::cout << "  " << line << "\n";
    }
  }
}

// After the loop: the recording, the summary and the pictures go into the folder, then its
// manifest; the exit code says how the run ended.
int write_outputs(const Args& args, const pera::scenario::Setup& setup, pera::io::RunFolder& folder,
                  pera::io::TrajectoryStream& stream, const pera::sim::Result& result,
                  const pera::scenario::PictureRows* picture_rows) {
  const pera::scenario::Scenario& scenario = setup.scenario();
  const std::string& dir = scenario.output.dir;
  std::vector<std::string> files;
  pera::render::RunPicturesReport pictures;
  bool renamed = false;  // the run's four files replaced the previous ones
  try {
    pera::common::TempFile& trajectory = stream.finish();
    files = pera::io::commit_run_files(folder, scenario, result, &trajectory, &stream.timing());
    renamed = true;
    // metrics.certificate full: the certificate with its bounds, as `pera check --certificate`
    // writes it. The Setup keeps the one the run computed (a certificate that was interrupted
    // or failed has no radius in the summary, and no file).
    if (scenario.certificate == pera::scenario::CertificateMode::kFull && result.certificate &&
        result.certificate->tube_radius) {
      pera::common::write_file_atomically(
          (folder.path() / "certificate.yaml").string(),
          pera::io::format_certificate_yaml(setup, *setup.certificate(true)));
      files.push_back("certificate.yaml");
    }
    if (!args.quiet) print_summary(scenario, result, dir);
    if (!result.status.interrupted && !g_stop.load()) {
      pictures = pera::render::make_run_pictures(
          dir, scenario,
          picture_rows != nullptr ? picture_rows->table() : pera::sim::RecordedTable(), &g_stop,
          args.quiet);
      print_pictures(pictures, args.quiet);
    }
    files.insert(files.end(), pictures.files.begin(), pictures.files.end());
    folder.commit_manifest(files, [](const std::string&) { return true; });
  } catch (const std::exception& e) {
    folder.unlock();
    print_error(scenario.name, ": the outputs could not be written to ", dir, "/ (", e.what(),
                "); ",
                (renamed ? "the run's files are there, its pictures or manifest incomplete"
                         : "the previous outputs there are intact"));
    return kOutputError;
  }
  folder.unlock();

  const pera::sim::RunStatus& st = result.status;
  if (g_signal != 0) {
    if (st.interrupted_after_loop) {
      print_error(scenario.name, ": ", signal_name(g_signal), ": stopped in ", st.after_loop_stage,
                  ", after the loop (the whole recording "
                  "and its summary, status interrupted, are in ",
                  dir, "/)");
    } else if (st.interrupted) {
      print_error(scenario.name, ": ", signal_name(g_signal),
                  ": run stopped at t = ", (st.failure_time ? *st.failure_time : 0.0),
                  " s (the recording up to then is in ", dir, "/)");
    } else {
      print_error(scenario.name, ": ", signal_name(g_signal), " after the run: its outputs are in ",
                  dir, "/");
    }
    return kSignalBase + g_signal;
  }
  if (!st.completed) {
    print_error(scenario.name, ": run stopped at t = ", (st.failure_time ? *st.failure_time : 0.0),
                " s: ", st.message, " (the recording up to then is in ", dir, "/)");
    return kRunFailed;
  }
  // A run that failed says so above with its own exit code; pictures are extra.
  return pictures.failed ? kOutputError : kOk;
}

int run_command(const Args& args) {
  // Before simulating: every problem is exit 1 and leaves nothing behind.
  std::shared_ptr<const pera::scenario::Setup> setup;
  try {
    pera::scenario::Scenario spec = pera::scenario::load_spec(args.scenario, args.overrides);
    if (args.out_dir) spec.output.dir = *args.out_dir;
    setup = pera::scenario::compile(spec);
  } catch (const pera::scenario::ScenarioError& e) {
    print_error(e.what());
    return kBadInput;
  }
  if (args.command == "check") return check_command(*setup, args.certificate, args.coupled);
  const pera::scenario::Scenario& scenario = setup->scenario();

  const std::vector<std::string> columns =
      pera::sim::trajectory_columns(scenario.dof(), scenario.output.columns);
  // The snapshots, which trace the whole run, keep a bounded selection of the rows
  // (picture_rows.hpp); the figures' script reads the file. So memory does not grow with the
  // duration. Declared before the stream, whose writer thread feeds it: it outlives the thread.
  std::optional<pera::scenario::PictureRows> picture_rows;
  pera::scenario::RunParts parts;
  std::optional<pera::io::RunFolder> folder;
  std::optional<pera::io::TrajectoryStream> stream;
  try {
    parts = setup->make_parts();
    folder.emplace(pera::io::RunFolder::open_for_run(scenario.output.dir));
    if (pera::scenario::pictures_asked(scenario)) {
      picture_rows.emplace(columns, scenario.dof(), pera::scenario::kPictureRowSpacing,
                           pera::scenario::picture_times(scenario));
    }
    stream.emplace(folder->path(), scenario, columns, picture_rows ? &*picture_rows : nullptr);
  } catch (const std::exception& e) {
    print_error(scenario.source, ": cannot run: ", e.what());
    return kBadInput;
  }

  // The run: simulate() turns whatever goes wrong in the loop into a failed status. The rows
  // go as raw doubles to the stream's writer thread, which formats and writes them.
  install_stop_handlers();
  pera::sim::RunSettings settings = pera::scenario::run_settings(scenario);
  settings.stop = &g_stop;
  settings.keep_rows = false;
  settings.rows = &stream->sink();
  pera::cli::CertificateProgressDisplay progress(args.quiet);
  pera::cli::CertificateProgressDisplay coupled_progress(args.quiet, "coupled loop", "ticks");
  pera::sim::Result result = pera::scenario::run_scenario(
      *setup, parts, settings, progress.callback(), coupled_progress.callback());
  progress.finish();
  coupled_progress.finish();
  if (result.status.interrupted) {
    result.status.message = std::string("interrupted by ") + signal_name(g_signal);
    if (result.status.interrupted_after_loop) {
      result.status.message += " in " + result.status.after_loop_stage + ", after the loop";
    }
  }
  return write_outputs(args, *setup, *folder, *stream, result,
                       picture_rows ? &*picture_rows : nullptr);
}

int dispatch(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "render") {
    return pera::cli::render_command(std::vector<std::string>(argv + 2, argv + argc));
  }
  if (argc > 1 && std::string(argv[1]) == "tune") {
    return pera::cli::tune_command(std::vector<std::string>(argv + 2, argv + argc));
  }
  if (argc > 1 && std::string(argv[1]) == "compare") {
    return pera::cli::compare_command(std::vector<std::string>(argv + 2, argv + argc));
  }
  if (argc > 1 && std::string(argv[1]) == "sweep") {
    return pera::cli::sweep_command(std::vector<std::string>(argv + 2, argv + argc));
  }
  Args args;
  std::string usage_error;
  try {
    usage_error = parse_args(argc, argv, args);
  } catch (const std::invalid_argument& e) {
    usage_error = e.what();
  }
  if (!usage_error.empty()) {
    print_error(usage_error);
    return kBadInput;
  }
  if (args.help) {
    std::cout << (args.command == "run" ? kRunHelp : kMainHelp);
    return kOk;
  }
  if (args.keys) {
    const std::string listing = pera::cli::scenario_key_listing(args.scenario);
    if (listing.empty()) {
      print_error("no scenario key '", args.scenario, "' (pera check --keys lists them all)");
      return kBadInput;
    }
    std::cout << listing;
    return kOk;
  }
  return run_command(args);
}

// PERA_BUILD_COUNTS set: the expensive builds of this process on stderr at exit (the tests
// that hold compile-once to its word read them; setup.hpp).
void report_build_counts() {
  if (std::getenv("PERA_BUILD_COUNTS") == nullptr) return;
  const pera::scenario::BuildCounts& c = pera::scenario::build_counts();
  std::fprintf(stderr,
               "pera build counts: robot_models %ld target_trajectories %ld inverse_kinematics %ld "
               "gain_designs %ld certificates %ld\n",
               c.robot_models.load(), c.target_trajectories.load(), c.inverse_kinematics.load(),
               c.gain_designs.load(), c.certificates.load());
}

}  // namespace

// Nothing escapes: run_command maps the failures of each phase to its exit code, and what
// still gets here happened before any run started.
int main(int argc, char** argv) {
  // The counters first: constructed before the handler is registered, they outlive it.
  (void)pera::scenario::build_counts();
  std::atexit(report_build_counts);
  try {
    return dispatch(argc, argv);
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
  } catch (const std::exception& e) {
    print_error(e.what());
  } catch (...) {
    print_error("an unknown error");
  }
  return kBadInput;
}
