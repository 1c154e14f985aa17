// Reading YAML values into the spec, for the loader's readers (scenario_loader.cpp and the
// section readers): where a value was written (Context), a mapping's keys checked against the
// schema (MapReader), and typed reads whose errors name file:line:col, the key and what was
// expected. The read_key_* functions take the type, the range and the words of a key from the
// schema (scenario_schema.hpp); the plain ones are for values outside it (list items, the
// pictures' settings, the paper model's parameters).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pera/model/types.hpp"
#include "pera/scenario/kinds.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_schema.hpp"

namespace pera::scenario::loader {

// Where values came from: the file, or a --set override (whose nodes have no useful mark).
struct Context {
  std::string source;
  std::vector<std::pair<std::string, std::string>> overrides;  // key path, "--set text"
  // Where each key that was read came from, for the checks of the validate stage, which run
  // on the final values (written or default) after the YAML nodes have been read.
  mutable std::map<std::string, std::string> locations;
  // The first joint list longer than kMaxDof, raised once the robots are loaded
  // (parse_with_context): for a robot with too many joints, the robot's own error ("the robot
  // has 8 moving joints, at most 7 are supported") is the real one, and comes first; a list too
  // long for a robot that fits is raised then.
  mutable std::optional<ScenarioError> too_many_joints;

  void record(const std::string& path, const YAML::Node& node) const {
    locations[path] = where(path, node);
  }
  bool written(const std::string& path) const { return locations.count(path) > 0; }

  // Of the keys that together make a value too large (ticks = duration / control_period), the
  // one to blame: the one a --set changed last (it is what the user just did), else `fallback`.
  std::string blame(std::initializer_list<const char*> keys, const std::string& fallback) const {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
      for (const char* k : keys) {
        if (it->first == k) return k;
      }
    }
    return fallback;
  }

  // A check of the validate stage failed for `path`: blame where it was written, or, for a
  // default, the nearest section that was.
  [[noreturn]] void fail_at(const std::string& path, const std::string& message) const {
    SpecLocations{source, locations}.fail_at(path, message);
  }

  std::string where(const std::string& path, const YAML::Node& node) const {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
      const std::string& p = it->first;
      if (path == p || (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                        (path[p.size()] == '.' || path[p.size()] == '['))) {
        return it->second;
      }
    }
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return source;
    return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }

  [[noreturn]] void fail(const std::string& path, const YAML::Node& node,
                         const std::string& message) const {
    throw ScenarioError(where(path, node), path, message);
  }
};

// Six significant digits: for values computed from the input, where round-off digits would
// only distract ("1000.5 periods", not "1000.4999999999999").
std::string format_short(double x);

// A value or key from the input as a message shows it: bytes that are not printable ASCII
// escaped (\xNN), so that a message stays one line of plain text whatever the file holds, and
// cut after 64 characters, so that a 10 MB value does not become a 10 MB message.
std::string shown(const std::string& text);

std::string join(const std::string& path, const std::string& key);

// "'3'", "a list", "a mapping", "nothing": what a node is, for "expected ..., got ..." messages.
std::string describe(const YAML::Node& node);

// Levenshtein distance, for "did you mean" hints on short keys.
std::size_t edit_distance(const std::string& a, const std::string& b);

// A programmer's error, not a user's: a reader asked for a key the schema does not declare, or
// read it as a type the schema does not give it, so that the README (tested against the schema)
// and `pera check --keys` would not describe what is read. Keys inside the sections the schema
// leaves to others (output.snapshots, *.parameters) pass.
void expect_in_schema(const std::string& path, std::initializer_list<ValueType> types = {});

// Reads the keys of one YAML mapping, remembering which ones the schema knows, so that
// finish() can reject the rest (Drake's loader rejects unknown keys by default, and so do we).
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const Context& ctx)
      : node_(node), path_(std::move(path)), ctx_(ctx) {
    if (!path_.empty()) ctx_.record(path_, node_);
    if (!node_.IsMap()) {
      ctx_.fail(path_.empty() ? std::string() : path_, node_,
                "expected a mapping of keys to values, got " + describe(node_));
    }
    std::set<std::string> seen;  // a set: a mapping of 1e5 keys must not take seconds
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) ctx_.fail(join(path_, shown(key)), kv.first, "duplicate key");
    }
  }

  bool has(const std::string& key) {
    expect_in_schema(join(path_, key));
    known_.push_back(key);
    return static_cast<bool>(node_[key]);
  }

  YAML::Node at(const std::string& key) {
    if (!has(key)) {
      // A misspelt key would otherwise surface as "missing" with no hint: name it.
      for (const auto& kv : node_) {
        const std::string other = kv.first.Scalar();
        if (edit_distance(other, key) <= 2) {
          ctx_.fail(join(path_, key), kv.first,
                    "missing (required); is '" + shown(other) + "' a misspelling of it?");
        }
      }
      ctx_.fail(join(path_, key), node_, "missing (required)");
    }
    return node_[key];
  }

  std::string path(const std::string& key) const { return join(path_, key); }
  const YAML::Node& node() const { return node_; }

  // Rejects a key that belongs to another variant (e.g. K_I on the saturated law).
  void forbid(const std::string& key, const std::string& why) {
    expect_in_schema(join(path_, key));
    known_.push_back(key);
    if (node_[key]) ctx_.fail(join(path_, key), node_[key], why);
  }

  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      bool known = false;
      for (const auto& k : known_) known = known || k == key;
      if (!known) {
        std::string expected;
        for (const auto& k : known_) expected += (expected.empty() ? "" : ", ") + k;
        // Located by the key as written (a --set's path is matched as given), shown escaped.
        throw ScenarioError(ctx_.where(join(path_, key), kv.first), join(path_, shown(key)),
                            "unknown key (expected one of: " + expected + ")");
      }
    }
  }

 private:
  YAML::Node node_;
  std::string path_;
  const Context& ctx_;
  std::vector<std::string> known_;
};

double read_number(const YAML::Node& node, const std::string& path, const Context& ctx);
double read_positive(const YAML::Node& node, const std::string& path, const Context& ctx);
long read_integer(const YAML::Node& node, const std::string& path, const Context& ctx);
double read_in_range(const YAML::Node& node, const std::string& path, const Context& ctx,
                     double low, double high);
std::string read_word(const YAML::Node& node, const std::string& path, const Context& ctx,
                      const std::vector<std::string>& choices);
bool read_bool(const YAML::Node& node, const std::string& path, const Context& ctx);
Eigen::Vector3d read_point(const YAML::Node& node, const std::string& path, const Context& ctx);

// A non-empty scalar (a name, a link, a path); else "expected <what>".
std::string read_text(const YAML::Node& node, const std::string& path, const Context& ctx,
                      const char* what);

// A list of joint vectors, one per time (waypoints' q and velocities); their lengths are checked
// against the robot's joints in the validate stage.
std::vector<Vector> read_vector_list(const YAML::Node& node, const std::string& path,
                                     const Context& ctx);

// The schema's keys, read with the entry's range (and words). `hint`, if given, says more than
// "(not X)" after a value outside the range ("must not be negative (0: no approach)").
double read_key_number(const YAML::Node& node, const std::string& path, const Context& ctx,
                       const char* hint = nullptr);
long read_key_whole(const YAML::Node& node, const std::string& path, const Context& ctx);
// A list of numbers of any length: its length is checked against the robot's joints in the
// validate stage, once the robot is known.
Vector read_key_numbers(const YAML::Node& node, const std::string& path, const Context& ctx);
std::string read_key_word(const YAML::Node& node, const std::string& path, const Context& ctx);
// A non-empty list of the schema's words, each at most once (in the order written).
std::vector<std::string> read_key_words(const YAML::Node& node, const std::string& path,
                                        const Context& ctx);

// A kind's word (kinds.hpp), one of `allowed` (default: all of the kind's words).
template <class Kind>
Kind read_kind(const YAML::Node& node, const std::string& path, const Context& ctx,
               std::vector<Kind> allowed = {}) {
  expect_in_schema(path, {ValueType::kWord});
  std::vector<std::string> words;
  for (const auto& [kind, word] : KindWords<Kind>::table) {
    if (allowed.empty() || std::find(allowed.begin(), allowed.end(), kind) != allowed.end()) {
      words.emplace_back(word);
    }
  }
  return *kind_of<Kind>(read_word(node, path, ctx, words));
}

// A URDF path (or a trajectory file) as written in a scenario: absolute, or relative to the
// scenario file's folder or one of its parents (so "assets/pera/pera.urdf" works from configs/ and
// from tests/ alike), to the working directory, or to the data folder (so that the installed pera
// finds the installed PERA's from anywhere).
std::string resolve_input_path(const std::string& written, const Context& ctx);

}  // namespace pera::scenario::loader
