// libFuzzer target: the scenario loader's parse, resolve and validate stages (parse_scenario) on
// arbitrary text, as a scenario file or a --set could bring it (docs/fuzzing.md).
//
// The input is the scenario's YAML text. Each line that starts with "#--set " (a YAML comment, so
// the file parses the same without it) also gives an override, the rest of the line, applied in
// order as `pera run --set` would: one input exercises the file and the overrides together.
//
// The loader's contract, checked here; anything else is a finding (libFuzzer saves the input):
//   - it returns a Scenario or throws ScenarioError (the header's only error type): any other
//     exception escapes this function and ends the process;
//   - an error message is one line of printable text of bounded length (the loader echoes input
//     escaped and cut), so that `pera` prints one line whatever the file holds;
//   - a scenario it accepts is consistent: one value per joint in every vector the run uses, a
//     tick count within its budget;
//   - a scenario it accepts builds (check_builds: the validate stage's promise that what passes
//     starts in `pera run`), for the model plants: they are cheap and read no file; a Bullet
//     plant builds a physics world and may read the meshes, too slow for every input;
//   - the scenario as run (resolved_yaml, written to the run folder) loads again, to itself.
//
// Only the PERA's URDF exists for the fuzzed scenarios: read once at start-up from the source tree,
// handed to the loader by its UrdfReader for the path the scenarios use (the default); any other
// path is "not found" and no path from the input is ever opened (it could name /dev/zero).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "pera/scenario/scenario_loader.hpp"
#include "pera/urdf/robot_description.hpp"

namespace {

using pera::scenario::Override;
using pera::scenario::PlantKind;
using pera::scenario::Scenario;
using pera::scenario::ScenarioError;
using pera::scenario::TrajectoryKind;

// Messages: the longest the loader writes is the list of a section's keys with a cut key path and
// value (64 characters each) and its location; far below this.
constexpr std::size_t kMaxMessage = 1024;
constexpr const char* kSource = "fuzz.yaml";
constexpr const char* kSetPrefix = "#--set ";

std::shared_ptr<const pera::urdf::RobotDescription> pera_description;

std::shared_ptr<const pera::urdf::RobotDescription> read_urdf(const std::string& written,
                                                              const std::string&) {
  if (written == "assets/pera/pera.urdf") return pera_description;
  return nullptr;
}

// Prints what was found (bytes other than printable ASCII and newlines as \xNN) and ends the
// process: libFuzzer reports the signal and saves the input.
[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::string shown;
  for (const char c : detail) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n') || u >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      shown += buf;
    } else {
      shown += c;
    }
  }
  std::fprintf(stderr, "scenario_loader_fuzz: %s\n%s\n", what, shown.c_str());
  std::abort();
}

void check_message(const pera::scenario::ScenarioError& e) {
  const std::string message = e.what();
  if (message.empty() || message.size() > kMaxMessage) {
    finding("an error message is empty or longer than 1024 characters",
            message.substr(0, 2 * kMaxMessage));
  }
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f)
      finding("an error message holds a control or non-ASCII byte", message);
  }
}

void check_consistent(const pera::scenario::Scenario& s) {
  const int n = static_cast<int>(s.q0.size());
  const auto sized = [&](const pera::Vector& v, const char* name) {
    if (v.size() != n) finding("an accepted scenario has a vector of the wrong size", name);
  };
  if (n < 1) finding("an accepted scenario has no joints", s.resolved_yaml);
  sized(s.q_dot0, "q_dot0");
  sized(s.torque_limits, "torque_limits");
  sized(s.controller.x_c0, "controller.x_c0");
  if (s.controller.is_baseline()) {
    sized(s.controller.baseline.k_p, "controller.K_p");
    sized(s.controller.baseline.k_d, "controller.K_d");
  } else {
    sized(s.controller.gains.k_c, "controller.K_c");
    sized(s.controller.gains.r_c, "controller.R_c");
    if (s.controller.gains.shaping == pera::control::PotentialShaping::kSaturated) {
      sized(s.controller.gains.alpha, "controller.alpha");
      sized(s.controller.gains.beta, "controller.beta");
    } else {
      sized(s.controller.gains.k_i, "controller.K_I");
    }
  }
  const pera::scenario::TrajectorySpec& t = s.trajectory;
  if (t.kind == TrajectoryKind::kHold) sized(t.hold_q, "trajectory.q");
  if (t.kind == TrajectoryKind::kCartesianCircle || t.kind == TrajectoryKind::kCartesianWaypoints) {
    sized(t.posture, "trajectory.posture");
  }
  if (t.kind == TrajectoryKind::kCartesianWaypoints && t.points.size() != t.times.size()) {
    finding("an accepted scenario has points that are not one per time", s.resolved_yaml);
  }
  if (t.kind == TrajectoryKind::kWaypoints) {
    if (t.waypoints.size() != t.times.size() || t.times.size() < 2) {
      finding("an accepted scenario has waypoints that are not one per time", s.resolved_yaml);
    }
    for (const pera::Vector& q : t.waypoints) sized(q, "trajectory.q[i]");
    if (t.velocities) {
      if (t.velocities->size() != t.times.size()) {
        finding("an accepted scenario has velocities that are not one per time", s.resolved_yaml);
      }
      for (const pera::Vector& v : *t.velocities) sized(v, "trajectory.velocities[i]");
    }
  }
  if (!(s.periods() >= 1 && static_cast<double>(s.periods()) <= s.budget.max_ticks)) {
    finding("an accepted scenario has a tick count out of range", s.resolved_yaml);
  }
  if (s.output.decimation < 1) finding("an accepted scenario records never", s.resolved_yaml);
}

// The parse, resolve and validate stages alone (parse_spec), for inputs too costly to compile:
// their errors well formed, and the scenario as read (resolved_yaml) reads again to itself.
void check_spec_only(const std::string& text, const std::vector<Override>& overrides) {
  pera::scenario::Scenario s;
  try {
    s = pera::scenario::parse_spec(text, kSource, overrides, read_urdf);
  } catch (const pera::scenario::ScenarioError& e) {
    check_message(e);
    return;
  }
  try {
    const pera::scenario::Scenario again =
        pera::scenario::parse_spec(s.resolved_yaml, kSource, {}, read_urdf);
    if (again.resolved_yaml != s.resolved_yaml) {
      finding("the scenario as read loads to another scenario",
              s.resolved_yaml + "---- loads as ----\n" + again.resolved_yaml);
    }
  } catch (const pera::scenario::ScenarioError& e) {
    finding("the scenario as read does not load again",
            s.resolved_yaml + "---- error ----\n" + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pera_description = std::make_shared<const pera::urdf::RobotDescription>(
      pera::urdf::RobotDescription::load(PERA_SOURCE_DIR "/assets/pera/pera.urdf"));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<pera::scenario::Override> overrides;
  for (std::size_t line = 0; line < text.size();) {
    std::size_t end = text.find('\n', line);
    if (end == std::string::npos) end = text.size();
    if (text.compare(line, std::char_traits<char>::length(kSetPrefix), kSetPrefix) == 0) {
      const std::size_t from = line + std::char_traits<char>::length(kSetPrefix);
      overrides.push_back({text.substr(from, end - from)});
    }
    line = end + 1;
  }
  // A Cartesian path's inverse kinematics costs 11 us a sample in Release, several times that
  // here: at the default budget (4e5 samples) one input could take 20 s, past the 2 s timeout
  // that tells a hang. The last override (it wins) caps it at 2e4 samples, about 1 s here; the
  // budget's own check is still exercised below that.
  if (text.find("cartesian_waypoints") != std::string::npos) {
    overrides.push_back({"budget.max_path_samples=2e4"});
  }

  // A Cartesian circle is 720 inverse-kinematics samples whatever the budget (planning's
  // kCircleSamplesPerPeriod): 8 to 12 s a compile in this build, measured 2026-12-22 on the
  // corpus's cartesian_circle.yaml with its override commented out (24 s for the input, a false
  // timeout; 0.16 s for `pera check` on it in Release). Such an input is parsed and validated
  // only: its messages and the reload of the scenario as run are still checked.
  if (text.find("cartesian_circle") != std::string::npos) {
    check_spec_only(text, overrides);
    return 0;
  }

  // Loaded and compiled (the trajectory's inverse kinematics, the gain design): both stages'
  // errors are the user's and must be well formed.
  std::shared_ptr<const pera::scenario::Setup> setup;
  try {
    setup =
        pera::scenario::compile(pera::scenario::parse_spec(text, kSource, overrides, read_urdf));
  } catch (const pera::scenario::ScenarioError& e) {
    check_message(e);
    return 0;
  }
  const pera::scenario::Scenario& s = setup->scenario();
  check_consistent(s);
  if (s.plant.kind == PlantKind::kModel) {
    try {
      pera::scenario::check_builds(*setup);
    } catch (const pera::scenario::ScenarioError& e) {
      finding("a scenario the loader accepted does not build", e.what());
    }
  }
  try {
    const pera::scenario::Scenario again =
        pera::scenario::parse_scenario(s.resolved_yaml, kSource, {}, read_urdf);
    if (again.resolved_yaml != s.resolved_yaml) {
      finding("the scenario as run loads to another scenario",
              s.resolved_yaml + "---- loads as ----\n" + again.resolved_yaml);
    }
  } catch (const pera::scenario::ScenarioError& e) {
    finding("the scenario as run does not load again",
            s.resolved_yaml + "---- error ----\n" + e.what());
  }
  return 0;
}
