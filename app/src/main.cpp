// The `pera` command: run PERA tracking scenarios from YAML files.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "pera/app/render_command.hpp"
#include "pera/app/run_output.hpp"
#include "pera/app/run_pictures.hpp"
#include "pera/app/runner.hpp"
#include "pera/app/scenario_loader.hpp"

namespace {

// Exit codes, stated in the help text.
constexpr int kOk = 0;
constexpr int kBadInput = 1;
constexpr int kRunFailed = 2;
constexpr int kOutputError = 3;

const char* const kMainHelp =
    R"(pera: a simulation bench for the PERA arm and passivity-based tracking controllers

Usage:
  pera run SCENARIO.yaml [--out DIR] [--set key.path=value ...] [--quiet]
  pera check SCENARIO.yaml [--set key.path=value ...]
  pera render RUN_DIR [--view 3d|side] [--at t | --frames FPS]
  pera help | --help | -h
  pera run --help | pera render --help

Commands:
  run     simulate the scenario and write its run folder (trajectory.csv, summary.yaml,
          timing.yaml, scenario.yaml, snapshots/, figures/)
  render  re-render a run folder's snapshots or a frame sequence from its trajectory.csv
  check   validate the scenario (with its overrides) and print what would run

Exit codes: 0 success; 1 invalid scenario or arguments (nothing written); 2 the run failed
numerically (what was recorded is kept); 3 the outputs could not be written.
)";

const char* const kRunHelp = R"(pera run SCENARIO.yaml [options]

Simulates the scenario: at every control period the controller reads the plant's joint angles
and its torque is applied over the period. Outputs go to the scenario's output.dir (default
runs/<name>), each file written completely or not at all.

Options:
  --out DIR               write the run folder here instead of output.dir
  --set key.path=value    override one scenario value (repeatable, applied in order), e.g.
                            --set control_period=1e-4
                            --set controller.alpha=[11,1.7,6]
                          validated like the file itself; errors name the key path
  --quiet                 print nothing but errors
  -h, --help              this text

See README.md for the scenario keys and the output columns.
)";

struct Args {
  std::string command;
  std::string scenario;
  std::string out_dir;
  std::vector<pera::app::Override> overrides;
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
    return "unknown command '" + a.command + "' (expected run, check or render; see pera --help)";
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
    } else if (s == "--set") {
      a.overrides.push_back({value("--set")});
    } else if (s.rfind("--set=", 0) == 0) {
      a.overrides.push_back({s.substr(6)});
    } else if (s.rfind("--out=", 0) == 0) {
      a.out_dir = s.substr(6);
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

void print_summary(const pera::app::Scenario& s, const pera::app::Result& r,
                   const std::string& dir) {
  const auto& m = r.metrics;
  std::printf("%s: %ld ticks, %.6g s simulated in %.3f s (real-time factor %.0f)\n", s.name.c_str(),
              m.ticks, m.simulated_time, r.wall_time_s,
              r.wall_time_s > 0 ? m.simulated_time / r.wall_time_s : 0.0);
  std::printf("  max |error| after %.6g s: %s rad\n", m.settle_time,
              list(m.max_abs_error_after_settle, "%.3g").c_str());
  std::printf("  max |command|:           %s N m (limits %s)\n",
              list(m.max_abs_command, "%.3g").c_str(), list(m.torque_limit, "%.4g").c_str());
  long clamps = 0;
  for (int i = 0; i < s.dof(); ++i) clamps += m.clamp_count[static_cast<std::size_t>(i)];
  std::printf("  clamped ticks:           %ld\n", clamps);
  std::printf("  outputs:                 %s/\n", dir.c_str());
}

// The snapshots and figures of a written run folder; the renderer is loaded only if the
// scenario asks for snapshots. Returns false when they were asked for and not written.
bool make_pictures(const pera::app::Scenario& scenario, const pera::app::Result& result,
                   bool quiet) {
  const pera::app::RunPicturesReport pictures =
      pera::app::make_run_pictures(scenario.output_dir, scenario, result.trajectory);
  for (const std::string& line : pictures.lines) {
    if (pictures.failed) {
      std::cerr << "pera: " << line << "\n";
    } else if (!quiet) {
      std::cout << "  " << line << "\n";
    }
  }
  return !pictures.failed;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "render") {
    return pera::app::render_command(std::vector<std::string>(argv + 2, argv + argc));
  }
  Args args;
  std::string usage_error;
  try {
    usage_error = parse_args(argc, argv, args);
  } catch (const std::invalid_argument& e) {
    usage_error = e.what();
  }
  if (!usage_error.empty()) {
    std::cerr << "pera: " << usage_error << "\n";
    return kBadInput;
  }
  if (args.help) {
    std::cout << (args.command == "run" ? kRunHelp : kMainHelp);
    return kOk;
  }

  pera::app::Scenario scenario;
  try {
    scenario = pera::app::load_scenario(args.scenario, args.overrides);
  } catch (const pera::app::ScenarioError& e) {
    std::cerr << "pera: " << e.what() << "\n";
    return kBadInput;
  }
  if (!args.out_dir.empty()) scenario.output_dir = args.out_dir;

  if (args.command == "check") {
    try {
      pera::app::check_builds(scenario);
    } catch (const pera::app::ScenarioError& e) {
      std::cerr << "pera: " << e.what() << "\n";
      return kBadInput;
    }
    std::cout << scenario.source << ": valid; " << scenario.periods() + 1 << " ticks of "
              << scenario.control_period << " s, outputs to " << scenario.output_dir << "/\n";
    return kOk;
  }

  pera::app::Result result;
  try {
    result = pera::app::run_scenario(scenario);
  } catch (const std::exception& e) {
    std::cerr << "pera: " << scenario.source << ": cannot run: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    pera::app::write_run_folder(scenario.output_dir, scenario, result);
  } catch (const std::exception& e) {
    std::cerr << "pera: " << e.what() << "\n";
    return kOutputError;
  }
  if (!args.quiet) print_summary(scenario, result, scenario.output_dir);
  const bool pictures_written = make_pictures(scenario, result, args.quiet);
  // A run that failed numerically says so below with its own exit code; pictures are extra.
  if (!pictures_written && result.status.completed) return kOutputError;
  if (!result.status.completed) {
    std::cerr << "pera: " << scenario.name << ": run stopped at t = "
              << (result.status.failure_time ? *result.status.failure_time : 0.0)
              << " s: " << result.status.message << " (the recording up to then is in "
              << scenario.output_dir << "/)\n";
    return kRunFailed;
  }
  return kOk;
}
