// The loader's stages on a scenario's draft (scenario_loader.hpp has the stages):
//   parse     the section readers (plant_controller_readers.cpp, trajectory_reader.cpp,
//             output_reader.cpp) turn each section's YAML into the spec, checking every value on
//             its own (type, sign, range, known words: the schema's). Defaults are the spec's
//             initialisers (scenario.hpp): a reader only overwrites what the file says. Nothing
//             there depends on another key's value.
//   validate  spec_validation.cpp: every check between values, on the final values.
#pragma once

#include <optional>
#include <string>

#include "pera/scenario/scenario.hpp"
#include "yaml_reading.hpp"

namespace pera::scenario::loader {

// The draft of a scenario between the stages: the spec plus what is only known as written.
struct Draft {
  Scenario s;
  std::string plant_urdf = kDefaultUrdf, controller_urdf = kDefaultUrdf;  // as written
  bool plant_joint_limits_written = false;
  std::optional<Vector> q, q_offset;  // initial_state: exactly one of them
  std::string trajectory_file;        // trajectory.file as written
  bool opens_files = true;            // false with the caller's UrdfReader: no file is opened
  // A variation's earlier spec (parse_variation): its URDFs and csv rows are taken, not read.
  const Scenario* previous = nullptr;
};

// Stage 1, one reader a section.
void read_plant(const YAML::Node& node, const Context& ctx, Draft& d);
void read_controller(const YAML::Node& node, const Context& ctx, Draft& d);
void read_initial_state(const YAML::Node& node, const Context& ctx, Draft& d);
void read_trajectory(const YAML::Node& node, const Context& ctx, Draft& d);
void read_output(const YAML::Node& node, const Context& ctx, Draft& d);
void read_budget(const YAML::Node& node, const Context& ctx, BudgetSpec& budget);

// Stage 3: every check that involves more than one value, on the final values (defaults
// included), so that what passes here starts in `pera run`.
void validate_stage(Draft& d, const Context& ctx);

}  // namespace pera::scenario::loader
