// Reading a scenario from YAML, with overrides from the command line, and validating every key,
// in stages:
//   parse     YAML to the spec (scenario.hpp), each value checked on its own against its key's
//             entry in the schema (scenario_schema.hpp), each key's file:line:col (or --set)
//             remembered; defaults are the spec's initialisers
//   resolve   the files it names: URDFs found and parsed (the plant and controller share one)
//   validate  every check between values, on the final values, defaults included (physics step
//             against control period, vector lengths against the robot, initial state against
//             the URDF joint limits, torque limits against the efforts, the work budget)
// The loader builds nothing: compile() (setup.hpp) turns the validated spec into a Setup
// (trajectory and inverse kinematics, gain design, offset start), with errors that blame the
// key as the loader's do; check_builds() then constructs a plant and a controller from it, as a
// run would, so that a scenario `pera check` calls valid starts in `pera run`.
//
// Errors are ScenarioError: one line that says where (file:line:col, or the --set that brought
// the value), which key (a path like controller.alpha[2]) and what was expected. Unknown keys,
// duplicate keys, wrong types, wrong vector lengths and out-of-range values are all rejected.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/scenario/scenario.hpp"
#include "pera/scenario/scenario_schema.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::scenario {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string location, std::string key_path, std::string message);
  const std::string& location() const { return location_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string location_, key_path_, detail_;
};

/// The ceilings a budget (budget.*, scenario.hpp) may be raised to: beyond them a count no
/// longer fits the integers that hold it (ticks in a long, steps per period in an int, bytes in
/// a file offset), whatever the user asks for.
inline constexpr double kCeilingTicks = 1e12;
inline constexpr double kCeilingPlantStepsPerTick = 1e9;
inline constexpr double kCeilingOutputBytes = 1e15;
inline constexpr double kCeilingPictures = 1e9;
inline constexpr double kCeilingPathSamples = 4e5;  // planning::kMaxCartesianPathSamples
inline constexpr double kCeilingCertificateBoxes = 1e15;
/// A scenario file is a few kB; reading stops past this.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

/// One `--set key.path=value` override; value is YAML (a number, a word, or [1, 2, 3]).
struct Override {
  std::string text;  ///< as given, "controller.alpha=[1,2,3]"
};

/// Loads and validates the scenario in `path` with `overrides` applied in order: the spec,
/// nothing built (q0 of an offset start and `gains: auto` unresolved until compile()).
Scenario load_spec(const std::string& path, const std::vector<Override>& overrides = {});

/// load_spec, then compile() with `previous` (whose parts with equal inputs are shared).
std::shared_ptr<const Setup> load_setup(const std::string& path,
                                        const std::vector<Override>& overrides = {},
                                        const Setup* previous = nullptr);

/// The scenario as compiled (load_setup(...)->scenario()), for callers that want the resolved
/// values alone: the Setup's trajectory is built and dropped, so a command keeps the Setup.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

/// Constructs a plant and a controller from the Setup, as a run would. Throws ScenarioError
/// (naming the scenario file) for what a constructor rejects.
void check_builds(const Setup& setup);

/// How the resolve stage reads a URDF that a scenario names: `written_path` as plant.urdf or
/// controller.urdf give it (or the default), `scenario_source` the scenario's name it is relative
/// to. Returns nullptr when there is no such file (the loader's usual "not found" error); a
/// urdf::DescriptionError becomes the key's error. Empty, the loader's own: the file is looked
/// for next to the scenario, in its parent folders, the working directory and the data folder,
/// then read. The fuzz target (tests/fuzz) gives one that opens no file: a fuzzed path may name
/// /dev/zero or a FIFO. With a reader given the loader opens no file of its own either: a `csv`
/// trajectory is then an error (its trajectory.file is not read).
using UrdfReader = std::function<std::shared_ptr<const urdf::RobotDescription>(
    const std::string& written_path, const std::string& scenario_source)>;

/// load_spec from YAML text; `source_name` stands for the file name in messages.
Scenario parse_spec(const std::string& yaml_text, const std::string& source_name,
                    const std::vector<Override>& overrides = {}, const UrdfReader& read_urdf = {});

/// parse_spec for a variation of `previous`, a scenario parsed (and maybe compiled) from the same
/// text with other overrides: the URDFs it read (by resolved path) and its `csv` trajectory's
/// rows (the same file, checked against the same plant URDF) are taken from it, not read again;
/// a file the variation names anew is read. Python's Scenario.with_overrides (docs/python.md).
Scenario parse_variation(const std::string& yaml_text, const std::string& source_name,
                         const std::vector<Override>& overrides, const Scenario& previous);

/// parse_spec, compiled (as load_scenario).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides = {},
                        const UrdfReader& read_urdf = {});

}  // namespace pera::scenario
