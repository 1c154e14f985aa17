// The scenario schema: every key a scenario file may write, declared once, with its type, its
// range, its unit, its default and its help. The loader reads each key by its entry (the type it
// expects, the range it enforces and the words it accepts come from here: a reader that asks
// for a key the table does not declare, or reads it as another type, is a programmer's error),
// `pera check --keys` lists the table, and a test holds the README's key table to it, default
// and help alike.
//
// Outside the table: the keys inside output.snapshots (the pictures', listed in
// docs/rendering.md) and inside plant.parameters / controller.parameters (the paper model's
// g L1 L2 m1 m2 I1 I2 I3), whose sections are in it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pera::scenario {

/// The URDF a plant or controller reads when the scenario names none: the PERA's, found
/// relative to the scenario (or in the data folder) as any written path is.
inline constexpr const char* kDefaultUrdf = "assets/pera/pera.urdf";

/// What a key's value is, as a file writes it.
enum class ValueType {
  kSection,            ///< a mapping of further keys
  kNumber,             ///< a finite number
  kWholeNumber,        ///< an integer
  kBool,               ///< true or false
  kWord,               ///< one of the entry's choices
  kWords,              ///< a list of the entry's choices, each at most once
  kText,               ///< a word of the user's (a name, a link)
  kPath,               ///< a file or folder path
  kJointVector,        ///< a list of numbers, one per joint
  kPoint,              ///< [x, y, z]
  kTimes,              ///< a list of times
  kJointVectors,       ///< a list of joint vectors, one per time
  kJointVectorOrList,  ///< trajectory.q: one joint vector (hold) or one per time (waypoints)
  kPoints,             ///< a list of points, one per time
  kParameters,         ///< a mapping of named numbers (the paper model's parameters)
  kSnapshots,          ///< false, or a mapping of picture settings (docs/rendering.md)
};

/// The values a number (or each number of a list) may take.
struct ValueRange {
  enum class Kind { kAny, kPositive, kNonNegative, kClosed };
  Kind kind = Kind::kAny;
  double low = 0.0, high = 0.0;  ///< kClosed: [low, high]
};

struct ScenarioKey {
  std::string path;  ///< "plant.sensors.seed"
  ValueType type = ValueType::kSection;
  /// The default as a value ("" where it has none: required, or computed from other values).
  /// Taken from the spec's initialisers (scenario.hpp), so it cannot drift from what a run uses.
  std::string default_value;
  /// What the README says of the default where it is not simply default_value ("required",
  /// "the URDF's efforts, ..."); "" when default_value says it.
  std::string default_note;
  ValueRange range;
  std::string unit;     ///< "s", "N m", ...; "" for none (written in help as [unit])
  std::string choices;  ///< kWord, kWords: the words, ", "-separated
  std::string help;     ///< the README's meaning column (Markdown)
};

/// Every key, parents before their children, in the README's order.
const std::vector<ScenarioKey>& scenario_keys();

/// The entry of `path`, list indices ignored ("controller.alpha[2]" is controller.alpha);
/// nullptr for a key outside the table.
const ScenarioKey* find_scenario_key(std::string_view path);

/// "number", "list of numbers (one per joint)", ...
const char* type_name(ValueType type);

/// "> 0", ">= 0", "[-360, 360]", "1..1000000"; "" for any value.
std::string range_text(const ScenarioKey& key);

}  // namespace pera::scenario
