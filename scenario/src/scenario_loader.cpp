#include "pera/scenario/scenario_loader.hpp"

#include "pera/scenario/setup.hpp"

#include "pera/common/bounded_file.hpp"
#include "pera/common/number_text.hpp"
#include "pera/common/resource_paths.hpp"
#include "pera/planning/cartesian_waypoint_trajectory.hpp"
#include "pera/scenario/frame_sequence.hpp"
#include "pera/scenario/kinds.hpp"
#include "pera/scenario/scenario_cost.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/scenario/video_request.hpp"
#include "waypoint_csv.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

namespace pera::scenario {

ScenarioError::ScenarioError(std::string location, std::string key_path, std::string message)
    : std::runtime_error(location + ": " + (key_path.empty() ? "" : key_path + ": ") + message),
      location_(std::move(location)),
      key_path_(std::move(key_path)),
      detail_(std::move(message)) {}

long Scenario::periods() const { return std::lround(duration / control_period); }

void SpecLocations::fail_at(const std::string& path, const std::string& message) const {
  for (std::string p = path;; p = p.substr(0, p.find_last_of(".["))) {
    const auto it = written.find(p);
    if (it != written.end()) throw ScenarioError(it->second, path, message);
    if (p.find_last_of(".[") == std::string::npos) break;
  }
  throw ScenarioError(source, path, message);
}

namespace {

// Where values came from: the file, or a --set override (whose nodes have no useful mark).
struct Context {
  std::string source;
  std::vector<std::pair<std::string, std::string>> overrides;  // key path, "--set text"
  // Where each key that was read came from, for the checks of the validate stage, which run
  // on the final values (written or default) after the YAML nodes have been read.
  mutable std::map<std::string, std::string> locations;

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
std::string format_short(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// A value or key from the input as a message shows it: bytes that are not printable ASCII
// escaped (\xNN), so that a message stays one line of plain text whatever the file holds, and
// cut after 64 characters, so that a 10 MB value does not become a 10 MB message.
std::string shown(const std::string& text) {
  constexpr std::size_t kMax = 64;
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= kMax) return out + "...";
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\\') {
      out += "\\\\";
    } else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + shown(node.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

// Levenshtein distance, for "did you mean" hints on short keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A programmer's error, not a user's: a reader asked for a key the key table does not list, so
// the README (tested against the table) would not document it.
void require_in_key_table(const std::string& path) {
  for (const char* own : {"output.snapshots.", "plant.parameters.", "controller.parameters."}) {
    if (path.rfind(own, 0) == 0) return;
  }
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.path == path) return;
  }
  throw std::logic_error("scenario loader: key '" + path + "' is missing from scenario_keys()");
}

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
    require_in_key_table(join(path_, key));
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
    require_in_key_table(join(path_, key));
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

double read_number(const YAML::Node& node, const std::string& path, const Context& ctx) {
  ctx.record(path, node);
  if (!node.IsScalar()) ctx.fail(path, node, "expected a number, got " + describe(node));
  const std::string& s = node.Scalar();
  double value = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || first == last) {
    ctx.fail(path, node, "expected a number, got '" + shown(s) + "'");
  }
  if (!std::isfinite(value)) {
    ctx.fail(path, node, "expected a finite number, got '" + shown(s) + "'");
  }
  return value;
}

double read_positive(const YAML::Node& node, const std::string& path, const Context& ctx) {
  const double v = read_number(node, path, ctx);
  if (!(v > 0.0)) ctx.fail(path, node, "must be positive (not " + shown(node.Scalar()) + ")");
  return v;
}

long read_integer(const YAML::Node& node, const std::string& path, const Context& ctx) {
  ctx.record(path, node);
  if (!node.IsScalar()) ctx.fail(path, node, "expected a whole number, got " + describe(node));
  const std::string& s = node.Scalar();
  long value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) {
    ctx.fail(path, node, "expected a whole number, got '" + shown(s) + "'");
  }
  return value;
}

std::string read_word(const YAML::Node& node, const std::string& path, const Context& ctx,
                      const std::vector<std::string>& choices) {
  ctx.record(path, node);
  if (!node.IsScalar()) ctx.fail(path, node, "expected a word, got " + describe(node));
  const std::string& s = node.Scalar();
  std::string list;
  for (const auto& c : choices) {
    if (c == s) return s;
    list += (list.empty() ? "" : ", ") + c;
  }
  ctx.fail(path, node, "unknown value '" + shown(s) + "' (expected one of: " + list + ")");
}

// A kind's word (kinds.hpp), one of `allowed` (default: all of the kind's words).
template <class Kind>
Kind read_kind(const YAML::Node& node, const std::string& path, const Context& ctx,
               std::vector<Kind> allowed = {}) {
  std::vector<std::string> words;
  for (const auto& [kind, word] : KindWords<Kind>::table) {
    if (allowed.empty() || std::find(allowed.begin(), allowed.end(), kind) != allowed.end()) {
      words.emplace_back(word);
    }
  }
  return *kind_of<Kind>(read_word(node, path, ctx, words));
}

enum class Sign { kAny, kPositive, kNonNegative };

// A list of numbers of any length: its length is checked against the robot's joints in the
// validate stage, once the robot is known.
Vector read_numbers(const YAML::Node& node, const std::string& path, const Context& ctx,
                    Sign sign = Sign::kAny) {
  ctx.record(path, node);
  if (!node.IsSequence()) {
    ctx.fail(path, node, "expected a list of numbers (one per joint), got " + describe(node));
  }
  if (node.size() > static_cast<std::size_t>(kMaxDof)) {
    ctx.fail(path, node,
             "expected a list of at most " + std::to_string(kMaxDof) +
                 " numbers (one per joint), got " + std::to_string(node.size()));
  }
  Vector v(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const YAML::Node item = node[i];
    v(static_cast<Eigen::Index>(i)) = read_number(item, p, ctx);
    const double x = v(static_cast<Eigen::Index>(i));
    if (sign == Sign::kPositive && !(x > 0.0)) {
      ctx.fail(p, item, "must be positive (not " + shown(item.Scalar()) + ")");
    }
    if (sign == Sign::kNonNegative && !(x >= 0.0)) {
      ctx.fail(p, item, "must not be negative (not " + shown(item.Scalar()) + ")");
    }
  }
  return v;
}

// The PERA's motor limits [N m] (docs/control_law.md, "Torque limits"), the default for the paper's
// analytic model.
Vector pera_motor_limits() {
  Vector v(3);
  v << 18.77, 3.32, 7.72;
  return v;
}

// A URDF path (or a trajectory file) as written in a scenario: absolute, or relative to the
// scenario file's folder or one of its parents (so "assets/pera/pera.urdf" works from configs/ and
// from tests/ alike), to the working directory, or to the data folder (so that the installed pera
// finds the installed PERA's from anywhere). The default is the PERA's.
constexpr const char* kDefaultUrdf = "assets/pera/pera.urdf";

std::string resolve_input_path(const std::string& written, const Context& ctx) {
  namespace fs = std::filesystem;
  const fs::path p(written);
  if (p.is_absolute()) return p.string();
  std::error_code ec;
  for (fs::path dir = fs::absolute(fs::path(ctx.source), ec).parent_path(); !dir.empty();
       dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / p, ec)) return (dir / p).lexically_normal().string();
    if (dir == dir.parent_path()) break;
  }
  if (!fs::is_regular_file(p, ec)) {
    if (const fs::path data = fs::path(common::data_dir()) / p; fs::is_regular_file(data, ec)) {
      return data.lexically_normal().string();
    }
  }
  return fs::absolute(p, ec).lexically_normal().string();
}

bool read_bool(const YAML::Node& node, const std::string& path, const Context& ctx) {
  ctx.record(path, node);
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  ctx.fail(path, node, "expected true or false, got " + describe(node));
}

Eigen::Vector3d read_point(const YAML::Node& node, const std::string& path, const Context& ctx) {
  const Vector v = read_numbers(node, path, ctx);
  if (v.size() != 3) {
    ctx.fail(path, node,
             "expected a point [x, y, z] in metres, got " + std::to_string(v.size()) + " numbers");
  }
  return Eigen::Vector3d(v(0), v(1), v(2));
}

double read_in_range(const YAML::Node& node, const std::string& path, const Context& ctx,
                     double low, double high) {
  const double v = read_number(node, path, ctx);
  if (!(v >= low && v <= high)) {
    ctx.fail(path, node,
             "must be in [" + common::format_number(low) + ", " + common::format_number(high) +
                 "] (not " + shown(node.Scalar()) + ")");
  }
  return v;
}

// `output.snapshots: false` asks for none; a mapping says which. Times are checked against the
// duration in the validate stage.
SnapshotSpec read_snapshots(const YAML::Node& node, const std::string& path, const Context& ctx) {
  SnapshotSpec spec;
  if (node.IsScalar()) {
    if (read_bool(node, path, ctx)) return spec;
    spec.final = false;
    return spec;
  }
  MapReader m(node, path, ctx);
  if (m.has("times")) {
    const YAML::Node t = m.node()["times"];
    if (!t.IsSequence()) ctx.fail(m.path("times"), t, "expected a list of times in seconds");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string p = m.path("times") + "[" + std::to_string(i) + "]";
      spec.times.push_back(read_number(t[i], p, ctx));
    }
  }
  if (m.has("every")) {
    spec.every = read_positive(m.node()["every"], m.path("every"), ctx);
    // 10 ms apart at the closest: a finer series is a frame sequence (pera render --frames).
    if (spec.every < 0.01) ctx.fail(m.path("every"), m.node()["every"], "must be at least 0.01 s");
  }
  if (m.has("final")) spec.final = read_bool(m.node()["final"], m.path("final"), ctx);
  if (m.has("views")) {
    const YAML::Node v = m.node()["views"];
    if (!v.IsSequence() || v.size() == 0) {
      ctx.fail(m.path("views"), v, "expected a list of views (3d, side)");
    }
    spec.views.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = m.path("views") + "[" + std::to_string(i) + "]";
      const std::string view = read_word(v[i], p, ctx, {"3d", "side"});
      for (const auto& seen : spec.views) {
        if (seen == view) ctx.fail(p, v[i], "view '" + view + "' listed twice");
      }
      spec.views.push_back(view);
    }
  }
  auto size = [&](const char* key, int& value) {
    if (!m.has(key)) return;
    const YAML::Node n = m.node()[key];
    const long px = read_integer(n, m.path(key), ctx);
    if (px < 16 || px > 8192) ctx.fail(m.path(key), n, "must be in 16..8192 pixels");
    value = static_cast<int>(px);
  };
  size("width", spec.width);
  size("height", spec.height);
  if (m.has("camera_3d")) {
    MapReader c(m.node()["camera_3d"], m.path("camera_3d"), ctx);
    Camera3dSpec& cam = spec.camera_3d;
    if (c.has("target")) cam.target = read_point(c.node()["target"], c.path("target"), ctx);
    if (c.has("azimuth_deg")) {
      cam.azimuth_deg =
          read_in_range(c.node()["azimuth_deg"], c.path("azimuth_deg"), ctx, -360.0, 360.0);
    }
    if (c.has("elevation_deg")) {
      // Not straight up or down: the picture's up direction (world z) would be undefined.
      cam.elevation_deg =
          read_in_range(c.node()["elevation_deg"], c.path("elevation_deg"), ctx, -85.0, 85.0);
    }
    if (c.has("distance")) {
      cam.distance = read_positive(c.node()["distance"], c.path("distance"), ctx);
    }
    if (c.has("fov_deg")) {
      cam.fov_deg = read_in_range(c.node()["fov_deg"], c.path("fov_deg"), ctx, 5.0, 120.0);
    }
    c.finish();
  }
  if (m.has("camera_side")) {
    MapReader c(m.node()["camera_side"], m.path("camera_side"), ctx);
    CameraSideSpec& cam = spec.camera_side;
    if (c.has("target")) cam.target = read_point(c.node()["target"], c.path("target"), ctx);
    if (c.has("height")) cam.height = read_positive(c.node()["height"], c.path("height"), ctx);
    if (c.has("direction")) {
      cam.direction = read_point(c.node()["direction"], c.path("direction"), ctx);
      if (!(cam.direction->norm() > 0.0)) {
        ctx.fail(c.path("direction"), c.node()["direction"], "must not be the zero vector");
      }
    }
    c.finish();
  }
  m.finish();
  return spec;
}

// budget.*: each limit positive, and at most its ceiling (scenario_loader.hpp).
void read_budget(const YAML::Node& node, const Context& ctx, BudgetSpec& budget) {
  MapReader b(node, "budget", ctx);
  const char* too_many = "beyond it the count does not fit the integers that hold it";
  const std::tuple<const char*, double*, double, const char*> limits[] = {
      {"max_ticks", &budget.max_ticks, kCeilingTicks, too_many},
      {"max_plant_steps_per_tick", &budget.max_plant_steps_per_tick, kCeilingPlantStepsPerTick,
       too_many},
      {"max_output_bytes", &budget.max_output_bytes, kCeilingOutputBytes, too_many},
      {"max_pictures", &budget.max_pictures, kCeilingPictures, too_many},
      {"max_path_samples", &budget.max_path_samples, kCeilingPathSamples,
       "the most a Cartesian path may have (1000 s of path at 2.5 ms)"}};
  for (const auto& [key, value, ceiling, why] : limits) {
    if (!b.has(key)) continue;
    const YAML::Node n = b.node()[key];
    *value = read_positive(n, b.path(key), ctx);
    if (*value > ceiling) {
      ctx.fail(b.path(key), n,
               "at most " + format_short(ceiling) + " (not " + shown(n.Scalar()) + "): " + why);
    }
  }
  b.finish();
}

// Applies `--set a.b.c=value` to the document: creates missing mappings along the path.
void apply_override(YAML::Node& root, const Override& o, Context& ctx) {
  const std::string location = "--set " + shown(o.text);
  const auto eq = o.text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(location, "", "expected key.path=value");
  }
  const std::string path = o.text.substr(0, eq);
  const std::string value_text = o.text.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw ScenarioError(location, shown(path), "empty key in the path");
    keys.push_back(k);
  }
  if (path.back() == '.') throw ScenarioError(location, shown(path), "empty key in the path");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(location, shown(path), "value is not valid YAML: " + shown(e.msg));
  }
  if (!value.IsDefined() || value.IsNull()) {
    throw ScenarioError(location, shown(path), "expected a value after '='");
  }
  YAML::Node node = root;
  std::string so_far;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    so_far = join(so_far, keys[i]);
    YAML::Node child = node[keys[i]];
    if (!child.IsDefined() || child.IsNull()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[keys[i]];
      // The section exists only because of this override: an error about it (an unknown
      // section, a missing key in it) is the override's.
      ctx.overrides.emplace_back(so_far, location);
    } else if (!child.IsMap()) {
      throw ScenarioError(location, shown(so_far), "is not a mapping, cannot set a key inside it");
    }
    node.reset(child);  // reset, not '=': assignment would overwrite the referenced node
  }
  node[keys.back()] = value;
  ctx.overrides.emplace_back(path, location);
}

// ---------------------------------------------------------------------------------------------
// Stage 1, parse: each section's reader turns its YAML into the spec, checking every value on
// its own (type, sign, range, known words). Defaults are the spec's initialisers (scenario.hpp):
// a reader only overwrites what the file says. Nothing here depends on another key's value.

// The draft of a scenario between the stages: the spec plus what is only known as written.
struct Draft {
  Scenario s;
  std::string plant_urdf = kDefaultUrdf, controller_urdf = kDefaultUrdf;  // as written
  bool plant_joint_limits_written = false;
  std::optional<Vector> q, q_offset;  // initial_state: exactly one of them
  std::string trajectory_file;        // trajectory.file as written
  bool opens_files = true;            // false with the caller's UrdfReader: no file is opened
};

void read_paper_parameters(MapReader& section, const Context& ctx, model::PaperModelParameters& m) {
  if (!section.has("parameters")) return;
  MapReader p(section.node()["parameters"], section.path("parameters"), ctx);
  auto param = [&](const char* key, double& value) {
    if (p.has(key)) value = read_positive(p.node()[key], p.path(key), ctx);
  };
  param("g", m.g);
  param("L1", m.L1);
  param("L2", m.L2);
  param("m1", m.m1);
  param("m2", m.m2);
  param("I1", m.I1);
  param("I2", m.I2);
  param("I3", m.I3);
  p.finish();
}

// The robot model keys of the plant or controller section: model, urdf, parameters.
void read_model(MapReader& section, const Context& ctx, ModelSpec& spec, std::string& urdf,
                const std::vector<ModelKind>& choices, bool required) {
  if (required || section.has("model")) {
    spec.kind = read_kind<ModelKind>(section.at("model"), section.path("model"), ctx, choices);
  }
  if (spec.kind == ModelKind::kUrdf) {
    section.forbid("parameters",
                   "belongs to model 'paper' (a URDF model's parameters are the file)");
    if (section.has("urdf")) {
      const YAML::Node u = section.node()["urdf"];
      ctx.record(section.path("urdf"), u);
      if (!u.IsScalar() || u.Scalar().empty()) {
        ctx.fail(section.path("urdf"), u, "expected a file path");
      }
      urdf = u.Scalar();
    }
    return;
  }
  section.forbid("urdf", "belongs to model 'urdf'");
  read_paper_parameters(section, ctx, spec.paper);
}

plant::JointFriction read_friction(const YAML::Node& node, const Context& ctx) {
  MapReader f(node, "plant.friction", ctx);
  plant::JointFriction friction;
  if (f.has("viscous")) {
    friction.viscous = read_numbers(node["viscous"], f.path("viscous"), ctx, Sign::kNonNegative);
  }
  if (f.has("coulomb")) {
    friction.coulomb = read_numbers(node["coulomb"], f.path("coulomb"), ctx, Sign::kNonNegative);
  }
  if (f.has("coulomb_velocity")) {
    friction.coulomb_velocity =
        read_positive(node["coulomb_velocity"], f.path("coulomb_velocity"), ctx);
  }
  f.finish();
  return friction;
}

plant::SensorOptions read_sensors(const YAML::Node& node, const Context& ctx) {
  MapReader r(node, "plant.sensors", ctx);
  plant::SensorOptions o;
  if (r.has("counts_per_revolution")) {
    const YAML::Node c = node["counts_per_revolution"];
    o.counts_per_revolution = read_integer(c, r.path("counts_per_revolution"), ctx);
    if (o.counts_per_revolution < 1 || o.counts_per_revolution > (1L << 40)) {
      ctx.fail(r.path("counts_per_revolution"), c,
               o.counts_per_revolution < 1 ? "must be at least 1 (omit it for none)"
                                           : "must be at most 2^40");
    }
  }
  if (r.has("noise_std")) {
    o.noise_std = read_numbers(node["noise_std"], r.path("noise_std"), ctx, Sign::kNonNegative);
  }
  if (r.has("seed")) {
    const YAML::Node c = node["seed"];
    const long seed = read_integer(c, r.path("seed"), ctx);
    if (seed < 0) ctx.fail(r.path("seed"), c, "must not be negative");
    o.seed = static_cast<std::uint64_t>(seed);
  }
  if (r.has("delay_ticks")) {
    const YAML::Node c = node["delay_ticks"];
    const long d = read_integer(c, r.path("delay_ticks"), ctx);
    if (d < 0 || d > 1000) ctx.fail(r.path("delay_ticks"), c, "must be in 0..1000");
    o.delay_ticks = static_cast<int>(d);
  }
  r.finish();
  return o;
}

urdf::Payload read_payload(const YAML::Node& node, const Context& ctx) {
  MapReader r(node, "plant.payload", ctx);
  urdf::Payload p;
  p.mass = read_positive(r.at("mass"), r.path("mass"), ctx);
  if (r.has("link")) {
    const YAML::Node l = node["link"];
    ctx.record(r.path("link"), l);
    if (!l.IsScalar() || l.Scalar().empty()) ctx.fail(r.path("link"), l, "expected a link name");
    p.link = l.Scalar();
  }
  if (r.has("position")) p.position = read_point(node["position"], r.path("position"), ctx);
  r.finish();
  return p;
}

void read_plant(const YAML::Node& node, const Context& ctx, Draft& d) {
  PlantSpec& spec = d.s.plant;
  MapReader p(node, "plant", ctx);
  spec.kind = read_kind<PlantKind>(p.at("type"), "plant.type", ctx);
  if (spec.kind == PlantKind::kBullet) {
    // Bullet simulates the physical arm: a URDF robot, never the paper's analytic model.
    spec.model.kind = ModelKind::kUrdf;
    read_model(p, ctx, spec.model, d.plant_urdf, {ModelKind::kUrdf}, /*required=*/false);
    p.forbid("substep", "belongs to plant type 'model' (the Bullet plant has physics_step)");
    if (p.has("physics_step")) {
      spec.bullet.physics_step = read_positive(p.node()["physics_step"], "plant.physics_step", ctx);
    }
    if (p.has("integrator")) {
      spec.bullet.integrator =
          read_word(p.node()["integrator"], "plant.integrator", ctx, {"rk4", "euler"}) == "rk4"
              ? plant::BulletIntegrator::kRk4
              : plant::BulletIntegrator::kSemiImplicitEuler;
    }
    if (p.has("collision_shapes")) {
      spec.bullet.collision_shapes =
          read_bool(p.node()["collision_shapes"], "plant.collision_shapes", ctx);
    }
    if (p.has("friction")) spec.friction = read_friction(p.node()["friction"], ctx);
  } else {
    read_model(p, ctx, spec.model, d.plant_urdf, {}, /*required=*/true);
    if (p.has("substep")) spec.substep = read_positive(p.node()["substep"], "plant.substep", ctx);
    for (const char* key : {"physics_step", "integrator", "collision_shapes", "friction"}) {
      p.forbid(key, "belongs to plant type 'bullet'");
    }
  }
  if (p.has("joint_limits")) {
    spec.joint_limits = read_bool(p.node()["joint_limits"], "plant.joint_limits", ctx);
    d.plant_joint_limits_written = true;
  }
  if (p.has("sensors")) spec.sensors = read_sensors(p.node()["sensors"], ctx);
  if (p.has("mass_scale")) {
    spec.masses.mass_scale =
        read_numbers(p.node()["mass_scale"], "plant.mass_scale", ctx, Sign::kPositive);
  }
  if (p.has("payload")) spec.masses.payload = read_payload(p.node()["payload"], ctx);
  p.finish();
}

void read_controller(const YAML::Node& node, const Context& ctx, Draft& d) {
  ControllerSpec& spec = d.s.controller;
  MapReader c(node, "controller", ctx);
  const LawKind law = read_kind<LawKind>(c.at("type"), "controller.type", ctx);
  spec.law = law;
  read_model(c, ctx, spec.model, d.controller_urdf, {}, /*required=*/true);
  control::PassivityGains& g = spec.gains;
  if (spec.is_baseline()) {
    // The baselines: PD gains (for computed torque, the outer loop's omega^2 and 2 zeta omega).
    const std::string why = "belongs to the paper's laws (saturated, unsaturated)";
    for (const char* k : {"alpha", "beta", "K_I", "K_c", "R_c", "x_c0"}) c.forbid(k, why);
    spec.baseline.k_p = read_numbers(c.at("K_p"), "controller.K_p", ctx, Sign::kPositive);
    spec.baseline.k_d = read_numbers(c.at("K_d"), "controller.K_d", ctx, Sign::kNonNegative);
    if (law == LawKind::kPdGravityFiltered) {
      spec.baseline.velocity_cutoff =
          read_positive(c.at("velocity_cutoff"), "controller.velocity_cutoff", ctx);
    } else {
      c.forbid("velocity_cutoff", "belongs to controller type 'pd_gravity_filtered'");
    }
    c.finish();
    return;
  }
  // gains: auto fills in what the file does not give (controller/starting_gains.hpp).
  if (law != LawKind::kSaturated) {
    c.forbid("gains", "'auto' designs the saturated law's gains (controller type 'saturated')");
    c.forbid("bandwidth", "belongs to controller.gains: auto");
  } else if (c.has("gains")) {
    read_word(c.node()["gains"], "controller.gains", ctx, {"auto"});
    spec.auto_gains = true;
    if (c.has("bandwidth")) {
      spec.bandwidth = read_positive(c.node()["bandwidth"], "controller.bandwidth", ctx);
    }
  } else {
    c.forbid("bandwidth", "belongs to controller.gains: auto");
  }
  auto gain = [&](const char* key) {
    const std::string path = std::string("controller.") + key;
    if (spec.auto_gains && !c.has(key)) return Vector();
    return read_numbers(c.at(key), path, ctx, Sign::kPositive);
  };
  if (law == LawKind::kSaturated) {
    g.shaping = control::PotentialShaping::kSaturated;
    g.alpha = gain("alpha");
    g.beta = gain("beta");
    c.forbid("K_I", "belongs to controller type 'unsaturated' (Proposition 1)");
  } else {
    g.shaping = control::PotentialShaping::kLinear;
    g.k_i = read_numbers(c.at("K_I"), "controller.K_I", ctx, Sign::kPositive);
    c.forbid("alpha", "belongs to controller type 'saturated' (Proposition 3)");
    c.forbid("beta", "belongs to controller type 'saturated' (Proposition 3)");
  }
  g.k_c = gain("K_c");
  g.r_c = gain("R_c");
  if (c.has("x_c0")) spec.x_c0 = read_numbers(c.node()["x_c0"], "controller.x_c0", ctx);
  for (const char* k : {"K_p", "K_d", "velocity_cutoff"}) {
    c.forbid(k, "belongs to the baselines (pd_gravity, pd_gravity_filtered, computed_torque)");
  }
  c.finish();
}

// A list of joint vectors, one per time (waypoints' q and velocities); their lengths are checked
// against the robot's joints in the validate stage.
std::vector<Vector> read_vector_list(const YAML::Node& node, const std::string& path,
                                     const Context& ctx) {
  ctx.record(path, node);
  if (!node.IsSequence() || node.size() == 0) {
    ctx.fail(
        path, node,
        "expected a list of joint vectors (one list of numbers per time), got " + describe(node));
  }
  std::vector<Vector> rows;
  for (std::size_t i = 0; i < node.size(); ++i) {
    rows.push_back(read_numbers(node[i], path + "[" + std::to_string(i) + "]", ctx));
  }
  return rows;
}

void read_trajectory(const YAML::Node& node, const Context& ctx, Draft& d) {
  TrajectorySpec& spec = d.s.trajectory;
  MapReader t(node, "trajectory", ctx);
  spec.kind = read_kind<TrajectoryKind>(t.at("type"), "trajectory.type", ctx);
  using K = TrajectoryKind;
  const K type = spec.kind;
  const bool circle = type == K::kCircle || type == K::kCartesianCircle;
  if (circle) {
    spec.radius = read_positive(t.at("radius"), "trajectory.radius", ctx);
    spec.period = read_positive(t.at("period"), "trajectory.period", ctx);
  } else {
    for (const char* k : {"radius", "period"}) {
      t.forbid(k, "belongs to trajectory types 'circle' and 'cartesian_circle'");
    }
  }
  if (type == K::kHold) {
    spec.hold_q = read_numbers(t.at("q"), "trajectory.q", ctx);
  } else if (type == K::kWaypoints) {
    spec.waypoints = read_vector_list(t.at("q"), "trajectory.q", ctx);
    if (t.has("velocities")) {
      spec.velocities = read_vector_list(t.node()["velocities"], "trajectory.velocities", ctx);
    }
  } else {
    t.forbid("q", "belongs to trajectory types 'hold' and 'waypoints'");
  }
  if (type == K::kWaypoints || type == K::kCartesianWaypoints) {
    const YAML::Node times = t.at("times");
    ctx.record("trajectory.times", times);
    if (!times.IsSequence() || times.size() < 2) {
      ctx.fail("trajectory.times", times,
               "expected a list of at least 2 times in seconds (for one, use type hold), got " +
                   describe(times));
    }
    for (std::size_t i = 0; i < times.size(); ++i) {
      const std::string p = "trajectory.times[" + std::to_string(i) + "]";
      const double x = read_number(times[i], p, ctx);
      if (i == 0 && x != 0.0)
        ctx.fail(p, times[i], "the first time must be 0 (not " + shown(times[i].Scalar()) + ")");
      if (i > 0 && !(x > spec.times.back())) {
        ctx.fail(
            p, times[i],
            "must be after the previous time (" + common::format_number(spec.times.back()) + " s)");
      }
      spec.times.push_back(x);
    }
  } else {
    t.forbid("times", "belongs to trajectory types 'waypoints' and 'cartesian_waypoints'");
  }
  if (type != K::kWaypoints) t.forbid("velocities", "belongs to trajectory type 'waypoints'");
  if (type == K::kCartesianWaypoints) {
    const YAML::Node points = t.at("points");
    ctx.record("trajectory.points", points);
    if (!points.IsSequence() || points.size() == 0) {
      ctx.fail("trajectory.points", points,
               "expected a list of points [x, y, z] (one per time), got " + describe(points));
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      spec.points.push_back(
          read_point(points[i], "trajectory.points[" + std::to_string(i) + "]", ctx));
    }
  } else {
    t.forbid("points", "belongs to trajectory type 'cartesian_waypoints'");
  }
  if (type == K::kCsv) {
    const YAML::Node f = t.at("file");
    ctx.record("trajectory.file", f);
    if (!f.IsScalar() || f.Scalar().empty()) ctx.fail("trajectory.file", f, "expected a file path");
    d.trajectory_file = f.Scalar();
  } else {
    t.forbid("file", "belongs to trajectory type 'csv'");
  }
  if (type == K::kCartesianCircle) {
    spec.center = read_point(t.at("center"), "trajectory.center", ctx);
    spec.normal = read_point(t.at("normal"), "trajectory.normal", ctx);
    if (!(spec.normal.norm() > 1e-9)) {
      ctx.fail("trajectory.normal", t.node()["normal"],
               "must not be zero (it is the plane's normal)");
    }
    if (t.has("start_angle")) {
      spec.start_angle = read_number(t.node()["start_angle"], "trajectory.start_angle", ctx);
    }
  } else {
    for (const char* k : {"center", "normal", "start_angle"}) {
      t.forbid(k, "belongs to trajectory type 'cartesian_circle'");
    }
  }
  if (type == K::kCartesianCircle || type == K::kCartesianWaypoints) {
    if (t.has("tool_frame")) {
      const YAML::Node f = t.node()["tool_frame"];
      ctx.record("trajectory.tool_frame", f);
      if (!f.IsScalar() || f.Scalar().empty()) {
        ctx.fail("trajectory.tool_frame", f, "expected a link name");
      }
      spec.tool_frame = f.Scalar();
    }
    if (t.has("posture")) {
      spec.posture = read_numbers(t.node()["posture"], "trajectory.posture", ctx);
    }
  } else {
    for (const char* k : {"tool_frame", "posture"}) {
      t.forbid(k, "belongs to trajectory types 'cartesian_circle' and 'cartesian_waypoints'");
    }
  }
  if (t.has("approach_duration")) {
    const YAML::Node a = t.node()["approach_duration"];
    spec.approach_duration = read_number(a, "trajectory.approach_duration", ctx);
    if (spec.approach_duration < 0.0) {
      ctx.fail("trajectory.approach_duration", a, "must not be negative (0: no approach)");
    }
  }
  t.finish();
}

void read_initial_state(const YAML::Node& node, const Context& ctx, Draft& d) {
  MapReader i(node, "initial_state", ctx);
  const bool has_q = i.has("q");
  const bool has_offset = i.has("q_offset_from_desired");
  if (has_q == has_offset) {
    ctx.fail("initial_state", i.node(), "give exactly one of q, q_offset_from_desired");
  }
  if (has_q) {
    d.q = read_numbers(i.node()["q"], "initial_state.q", ctx);
  } else {
    d.q_offset =
        read_numbers(i.node()["q_offset_from_desired"], "initial_state.q_offset_from_desired", ctx);
  }
  if (i.has("q_dot")) d.s.q_dot0 = read_numbers(i.node()["q_dot"], "initial_state.q_dot", ctx);
  i.finish();
}

void read_output(const YAML::Node& node, const Context& ctx, Draft& d) {
  MapReader o(node, "output", ctx);
  if (o.has("dir")) {
    const YAML::Node dir = o.node()["dir"];
    ctx.record("output.dir", dir);
    if (!dir.IsScalar() || dir.Scalar().empty())
      ctx.fail("output.dir", dir, "expected a folder path");
    d.s.output.dir = dir.Scalar();
  }
  if (o.has("decimation")) {
    const YAML::Node k = o.node()["decimation"];
    const long n = read_integer(k, "output.decimation", ctx);
    if (n < 1 || n > 1000000) ctx.fail("output.decimation", k, "must be in 1..1000000");
    d.s.output.decimation = static_cast<int>(n);
  }
  if (o.has("snapshots")) {
    d.s.output.snapshots = read_snapshots(o.node()["snapshots"], "output.snapshots", ctx);
  }
  if (o.has("figures")) d.s.output.figures = read_bool(o.node()["figures"], "output.figures", ctx);
  if (o.has("lyapunov")) {
    d.s.output.lyapunov = read_bool(o.node()["lyapunov"], "output.lyapunov", ctx);
  }
  if (o.has("video")) d.s.output.video = read_bool(o.node()["video"], "output.video", ctx);
  o.finish();
}

Draft parse_stage(const YAML::Node& root, const Context& ctx) {
  Draft d;
  Scenario& s = d.s;
  MapReader top(root, "", ctx);
  s.source = ctx.source;
  s.name = std::filesystem::path(ctx.source).stem().string();
  if (top.has("name")) {
    const YAML::Node n = root["name"];
    ctx.record("name", n);
    if (!n.IsScalar() || n.Scalar().empty()) ctx.fail("name", n, "expected a word");
    s.name = n.Scalar();
    for (char c : s.name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
        ctx.fail("name", n, "use letters, digits, '_', '-' and '.' only (it names files)");
      }
    }
    // "." and ".." are made of allowed characters but name folders, not runs.
    if (s.name.find_first_not_of('.') == std::string::npos) {
      ctx.fail("name", n, "must contain a letter or a digit (it names files)");
    }
  }
  s.duration = read_positive(top.at("duration"), "duration", ctx);
  if (top.has("control_period")) {
    s.control_period = read_positive(root["control_period"], "control_period", ctx);
  }
  read_plant(top.at("plant"), ctx, d);
  read_controller(top.at("controller"), ctx, d);
  read_trajectory(top.at("trajectory"), ctx, d);
  read_initial_state(top.at("initial_state"), ctx, d);
  if (top.has("torque_limits")) {
    s.torque_limits = read_numbers(root["torque_limits"], "torque_limits", ctx, Sign::kPositive);
  }
  if (top.has("metrics")) {
    MapReader m(root["metrics"], "metrics", ctx);
    if (m.has("settle_time")) {
      s.settle_time = read_number(m.node()["settle_time"], "metrics.settle_time", ctx);
    }
    m.finish();
  }
  if (top.has("output")) read_output(root["output"], ctx, d);
  if (top.has("budget")) read_budget(root["budget"], ctx, s.budget);
  top.finish();
  return d;
}

// ---------------------------------------------------------------------------------------------
// Stage 2, resolve: the files a scenario names (URDFs, and with them their meshes' presence).

// Loaded URDFs of this scenario by resolved path: plant and controller share one description.
using DescriptionCache =
    std::vector<std::pair<std::string, std::shared_ptr<const urdf::RobotDescription>>>;

void resolve_model(ModelSpec& spec, const std::string& written, const std::string& key,
                   const Context& ctx, const UrdfReader& read_urdf, DescriptionCache& cache) {
  if (spec.kind != ModelKind::kUrdf) return;
  const std::string not_found = "URDF file '" + shown(written) +
                                "' not found (looked next to the scenario, in its parent folders "
                                "and in the working directory)";
  if (read_urdf) {  // the caller's files (the fuzz target's): nothing is opened here
    try {
      spec.description = read_urdf(written, ctx.source);
    } catch (const urdf::DescriptionError& e) {
      ctx.fail_at(key, e.what());
    }
    if (!spec.description) ctx.fail_at(key, not_found);
    spec.urdf = spec.description->source();
    return;
  }
  spec.urdf = resolve_input_path(written, ctx);
  for (const auto& [path, description] : cache) {
    if (path == spec.urdf) spec.description = description;
  }
  if (spec.description) return;
  if (!std::filesystem::is_regular_file(spec.urdf)) ctx.fail_at(key, not_found);
  try {
    spec.description =
        std::make_shared<const urdf::RobotDescription>(urdf::RobotDescription::load(spec.urdf));
  } catch (const urdf::DescriptionError& e) {
    ctx.fail_at(key, e.what());
  }
  cache.emplace_back(spec.urdf, spec.description);
}

void resolve_stage(Draft& d, const Context& ctx, const UrdfReader& read_urdf) {
  DescriptionCache cache;
  resolve_model(d.s.plant.model, d.plant_urdf, "plant.urdf", ctx, read_urdf, cache);
  resolve_model(d.s.controller.model, d.controller_urdf, "controller.urdf", ctx, read_urdf, cache);
}

// ---------------------------------------------------------------------------------------------
// Stage 3, validate: every check that involves more than one value, on the final values
// (defaults included), so that what passes here starts in `pera run`.

int model_dof(const ModelSpec& m) { return m.kind == ModelKind::kUrdf ? m.description->dof() : 3; }

std::string joint_name(const urdf::RobotDescription& d, int i) {
  return d.joints()[static_cast<std::size_t>(d.moving_joints()[static_cast<std::size_t>(i)])].name;
}

void require_size(const Context& ctx, const std::string& path, const Vector& v, int n) {
  if (v.size() != n) {
    ctx.fail_at(path, "expected a list of " + std::to_string(n) + " numbers (one per joint), got " +
                          std::to_string(v.size()));
  }
}

// Counts computed from doubles are range-checked before any cast (a huge ratio is not an int).
void validate_timing(Scenario& s, const Context& ctx, int n) {
  if (s.control_period > s.duration) {
    ctx.fail_at("control_period",
                "must not exceed the duration (" + common::format_number(s.duration) + " s)");
  }
  const BudgetSpec& budget = s.budget;
  const double ticks = s.duration / s.control_period;
  if (!(ticks <= budget.max_ticks)) {
    ctx.fail_at(ctx.blame({"duration", "control_period", "budget.max_ticks"}, "duration"),
                "duration " + common::format_number(s.duration) + " s at control_period " +
                    common::format_number(s.control_period) + " s is " + format_short(ticks) +
                    " control ticks, more than budget.max_ticks (" +
                    format_short(budget.max_ticks) + "; raise it on purpose to run this)");
  }
  if (std::abs(ticks - std::round(ticks)) > 1e-6 * ticks) {
    ctx.fail_at("duration",
                "must be a whole number of control periods (" + format_short(ticks) + " here)");
  }
  if (s.plant.kind == PlantKind::kBullet) {
    const double h = s.plant.bullet.physics_step;
    const double steps = s.control_period / h;
    if (!(std::round(steps) >= 1.0) || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      ctx.fail_at("plant.physics_step",
                  "must divide the control period (" + common::format_number(s.control_period) +
                      " s) into a whole number of steps (" + format_short(steps) + " here" +
                      (ctx.written("plant.physics_step")
                           ? std::string(")")
                           : ", with the default " + common::format_number(h) + " s: set it)"));
    }
    if (!(steps <= budget.max_plant_steps_per_tick)) {
      ctx.fail_at(
          ctx.blame({"plant.physics_step", "control_period", "budget.max_plant_steps_per_tick"},
                    "plant.physics_step"),
          "a step of " + common::format_number(h) + " s gives " + format_short(steps) +
              " physics steps per control period, more than "
              "budget.max_plant_steps_per_tick (" +
              format_short(budget.max_plant_steps_per_tick) + "; raise it on purpose to run this)");
    }
  } else {
    const double steps = std::ceil(s.control_period / s.plant.substep);
    if (!(steps <= budget.max_plant_steps_per_tick)) {
      ctx.fail_at(ctx.blame({"plant.substep", "control_period", "budget.max_plant_steps_per_tick"},
                            "plant.substep"),
                  "a step of " + common::format_number(s.plant.substep) + " s gives " +
                      format_short(steps) +
                      " RK4 steps per control period, more than budget.max_plant_steps_per_tick (" +
                      format_short(budget.max_plant_steps_per_tick) +
                      "; raise it on purpose to run this)");
    }
  }
  if (!(s.settle_time >= 0.0 && s.settle_time < s.duration)) {
    ctx.fail_at("metrics.settle_time",
                "must be in [0, duration) = [0, " + common::format_number(s.duration) + ")");
  }
  // Recording: every 1 ms by default, whatever the control period (at least every tick).
  if (!ctx.written("output.decimation")) {
    s.output.decimation =
        static_cast<int>(std::clamp(std::floor(1e-3 / s.control_period + 1e-9), 1.0, 1e6));
  }
  // The recording streams to disk: its size, at most, against the budget (the typical size is
  // about 0.7 of that bound; pera check prints both).
  // Without the rows kept for the snapshots (no check here needs them): counting those lists
  // every snapshot, which must wait for the count check below.
  const ScenarioCost cost = scenario_cost(s, n, /*keeps_rows=*/false);
  if (!(cost.csv_bytes_at_most <= budget.max_output_bytes)) {
    ctx.fail_at(
        ctx.blame({"duration", "control_period", "output.decimation", "budget.max_output_bytes"},
                  ctx.written("output.decimation") ? "output.decimation" : "duration"),
        "trajectory.csv would take up to " + common::format_bytes(cost.csv_bytes_at_most) + " (" +
            format_short(cost.rows) + " rows of " + std::to_string(cost.columns) +
            " values), more than budget.max_output_bytes (" +
            common::format_bytes(budget.max_output_bytes) +
            "): record less often (output.decimation) or raise the budget on purpose");
  }
  // The snapshots, counted before any list of them is made (every: 0.01 over 1e5 s would be
  // 1e7 times): at most this many, repeats and the final one included.
  const SnapshotSpec& snap = s.output.snapshots;
  const double pictures = cost.pictures;
  if (!(pictures <= budget.max_pictures)) {
    ctx.fail_at(ctx.blame({"output.snapshots.every", "output.snapshots.times", "duration",
                           "budget.max_pictures"},
                          snap.every > 0.0 ? "output.snapshots.every" : "output.snapshots.times"),
                "asks for up to " + format_short(pictures) + " snapshots (about 1 s each), more " +
                    "than budget.max_pictures (" + format_short(budget.max_pictures) +
                    "; raise it on purpose to draw them)");
  }
  if (s.output.video) {
    // yuv420p halves both sizes for the colour planes; the frames are the snapshots' size.
    for (const auto& [key, px] : {std::pair{"output.snapshots.width", snap.width},
                                  std::pair{"output.snapshots.height", snap.height}}) {
      if (px % 2 != 0) {
        ctx.fail_at(ctx.written(key) ? key : "output.video",
                    key + std::string(" is ") + std::to_string(px) +
                        ": output.video needs an even width and height (H.264 in yuv420p)");
      }
    }
    // The same budget as `pera render --frames` and `--video` without --max-frames.
    const double frames = frame_count(0.0, s.duration, kDefaultVideoFps);
    if (!(frames <= static_cast<double>(kDefaultMaxFrames))) {
      ctx.fail_at(ctx.blame({"output.video", "duration"}, "output.video"),
                  "a video of " + common::format_number(s.duration) + " s at " +
                      common::format_number(kDefaultVideoFps) + " fps is " + format_short(frames) +
                      " frames, more than " + std::to_string(kDefaultMaxFrames) +
                      " (make it afterwards with pera render --video FPS --max-frames N)");
    }
  }
  for (std::size_t i = 0; i < s.output.snapshots.times.size(); ++i) {
    const double t = s.output.snapshots.times[i];
    if (!(t >= 0.0 && t <= s.duration)) {
      ctx.fail_at("output.snapshots.times[" + std::to_string(i) + "]",
                  "must be in [0, " + common::format_number(s.duration) + "] (not " +
                      common::format_number(t) + ")");
    }
  }
}

void validate_sizes(const Scenario& s, const Context& ctx, int n) {
  const int nc = model_dof(s.controller.model);
  if (nc != n) {
    ctx.fail_at("controller.model",
                "has " + std::to_string(nc) + " joints, the plant's robot " + std::to_string(n));
  }
  const control::PassivityGains& g = s.controller.gains;
  const std::pair<const char*, const Vector*> vectors[] = {
      {"plant.friction.viscous", &s.plant.friction.viscous},
      {"plant.friction.coulomb", &s.plant.friction.coulomb},
      {"plant.sensors.noise_std", &s.plant.sensors.noise_std},
      {"plant.mass_scale", &s.plant.masses.mass_scale},
      {"controller.alpha", &g.alpha},
      {"controller.beta", &g.beta},
      {"controller.K_I", &g.k_i},
      {"controller.K_c", &g.k_c},
      {"controller.R_c", &g.r_c},
      {"controller.x_c0", &s.controller.x_c0},
      {"controller.K_p", &s.controller.baseline.k_p},
      {"controller.K_d", &s.controller.baseline.k_d},
      {"initial_state.q_dot", &s.q_dot0},
      {"torque_limits", &s.torque_limits}};
  for (const auto& [path, v] : vectors) {
    if (ctx.written(path)) require_size(ctx, path, *v, n);
  }
  // trajectory.q is one configuration for hold, one per time for waypoints (validate_waypoints).
  if (s.trajectory.kind == TrajectoryKind::kHold)
    require_size(ctx, "trajectory.q", s.trajectory.hold_q, n);
}

// The joint names of the robot: the plant's URDF (the arm that moves), else the controller's,
// else the PERA's (the paper's model is the PERA: its joints are named as in pera.urdf).
std::vector<std::string> robot_joint_names(const Scenario& s, int n) {
  for (const ModelSpec* m : {&s.plant.model, &s.controller.model}) {
    if (m->kind != ModelKind::kUrdf) continue;
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back(joint_name(*m->description, i));
    return names;
  }
  return {kPeraJointNames.begin(), kPeraJointNames.end()};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + shown(w);
  return out;
}

// The joints' URDF position limits against the values a trajectory passes through (the plant's
// robot: it is the arm that moves).
void check_within_limits(const Scenario& s, const Context& ctx, const std::string& path,
                         const Vector& q, const std::string& what) {
  const ModelSpec& robot = s.plant.model;
  if (robot.kind != ModelKind::kUrdf) return;
  const Vector lower = robot.description->lower_limits();
  const Vector upper = robot.description->upper_limits();
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q(i) >= lower(i) && q(i) <= upper(i))) {
      ctx.fail_at(path + "[" + std::to_string(i) + "]",
                  what + " joint '" + joint_name(*robot.description, static_cast<int>(i)) +
                      "' at " + common::format_number(q(i)) + " rad, outside its URDF limits [" +
                      common::format_number(lower(i)) + ", " + common::format_number(upper(i)) +
                      "]");
    }
  }
}

void validate_waypoints(const Scenario& s, const Context& ctx, int n) {
  const TrajectorySpec& t = s.trajectory;
  if (t.kind == TrajectoryKind::kCsv)
    return;  // checked row by row as the file was read (waypoint_csv.hpp)
  if (t.waypoints.size() != t.times.size()) {
    ctx.fail_at("trajectory.q", "expected one joint vector per time (" +
                                    std::to_string(t.times.size()) + "), got " +
                                    std::to_string(t.waypoints.size()));
  }
  for (std::size_t i = 0; i < t.waypoints.size(); ++i) {
    const std::string p = "trajectory.q[" + std::to_string(i) + "]";
    require_size(ctx, p, t.waypoints[i], n);
    check_within_limits(s, ctx, p, t.waypoints[i], "puts");
  }
  if (!t.velocities) return;
  if (t.velocities->size() != t.times.size()) {
    ctx.fail_at("trajectory.velocities", "expected one joint vector per time (" +
                                             std::to_string(t.times.size()) + "), got " +
                                             std::to_string(t.velocities->size()));
  }
  for (std::size_t i = 0; i < t.velocities->size(); ++i) {
    require_size(ctx, "trajectory.velocities[" + std::to_string(i) + "]", (*t.velocities)[i], n);
  }
  if (!t.velocities->back().isZero(0.0)) {
    ctx.fail_at("trajectory.velocities[" + std::to_string(t.velocities->size() - 1) + "]",
                "must be zero: the trajectory holds still after the last waypoint");
  }
}

// trajectory.file: its rows become the waypoints, each checked (waypoint_csv.hpp) and within
// the URDF joint limits, errors at FILE:LINE.
void read_trajectory_file(Draft& d, const Context& ctx, int n) {
  TrajectorySpec& t = d.s.trajectory;
  if (!d.opens_files) {
    ctx.fail_at("trajectory.file", "file '" + shown(d.trajectory_file) +
                                       "' not read (this caller's loader opens no files)");
  }
  t.file = resolve_input_path(d.trajectory_file, ctx);
  WaypointTable table;
  try {
    table = read_waypoint_csv(t.file, t.file, robot_joint_names(d.s, n));
  } catch (const WaypointCsvError& e) {
    throw ScenarioError(e.where(), "", e.message());
  }
  const ModelSpec& robot = d.s.plant.model;
  if (robot.kind == ModelKind::kUrdf) {
    const Vector lower = robot.description->lower_limits();
    const Vector upper = robot.description->upper_limits();
    for (std::size_t r = 0; r < table.q.size(); ++r) {
      for (int i = 0; i < n; ++i) {
        const double q = table.q[r](i);
        if (!(q >= lower(i) && q <= upper(i))) {
          throw ScenarioError(t.file + ":" + std::to_string(table.lines[r]), "",
                              "puts joint '" + joint_name(*robot.description, i) + "' at " +
                                  common::format_number(q) + " rad, outside its URDF limits [" +
                                  common::format_number(lower(i)) + ", " +
                                  common::format_number(upper(i)) + "]");
        }
      }
    }
  }
  t.times = std::move(table.times);
  t.waypoints = std::move(table.q);
}

void validate_trajectory(Draft& d, const Context& ctx, int n) {
  Scenario& s = d.s;
  TrajectorySpec& t = s.trajectory;
  if (t.kind == TrajectoryKind::kCsv) read_trajectory_file(d, ctx, n);
  if (t.kind == TrajectoryKind::kWaypoints || t.kind == TrajectoryKind::kCsv)
    validate_waypoints(s, ctx, n);
  if (t.kind == TrajectoryKind::kCartesianWaypoints && t.points.size() != t.times.size()) {
    ctx.fail_at("trajectory.points", "expected one point per time (" +
                                         std::to_string(t.times.size()) + "), got " +
                                         std::to_string(t.points.size()));
  }
  if (t.kind == TrajectoryKind::kCartesianCircle || t.kind == TrajectoryKind::kCartesianWaypoints) {
    if (ctx.written("trajectory.posture")) {
      require_size(ctx, "trajectory.posture", t.posture, n);
    } else if (d.q) {
      t.posture = *d.q;
    } else {
      ctx.fail_at("trajectory",
                  std::string(word_of(t.kind)) +
                      " with initial_state.q_offset_from_desired needs "
                      "trajectory.posture (the joint angles inverse kinematics starts from)");
    }
    const ModelSpec& m = s.controller.model;
    if (!t.tool_frame.empty() &&
        (m.kind != ModelKind::kUrdf || m.description->link_index(t.tool_frame) < 0)) {
      ctx.fail_at(
          "trajectory.tool_frame",
          "'" + shown(t.tool_frame) + "' is not a link of the controller's robot" +
              (m.kind == ModelKind::kUrdf ? "" : " (the paper's model has only its tip: omit it)"));
    }
    // The path's samples, counted before inverse kinematics solves them.
    if (t.kind == TrajectoryKind::kCartesianWaypoints && !t.times.empty()) {
      const double samples = std::ceil(t.times.back() / planning::kCartesianPathStep);
      if (!(samples <= s.budget.max_path_samples)) {
        ctx.fail_at(ctx.blame({"trajectory.times", "budget.max_path_samples"}, "trajectory.times"),
                    "a path of " + common::format_number(t.times.back()) + " s is " +
                        format_short(samples) + " inverse-kinematics samples of " +
                        common::format_number(planning::kCartesianPathStep) +
                        " s, more than budget.max_path_samples (" +
                        format_short(s.budget.max_path_samples) +
                        (s.budget.max_path_samples < kCeilingPathSamples
                             ? "; raise it on purpose to build this)"
                             : ", the most a path may have)"));
      }
    }
    return;  // the path's inverse kinematics is solved by compile()
  }
  if (t.kind != TrajectoryKind::kCircle) return;
  const std::vector<std::string> names = robot_joint_names(s, n);
  if (names != std::vector<std::string>(kPeraJointNames.begin(), kPeraJointNames.end())) {
    ctx.fail_at("trajectory.type",
                "'circle' is the PERA's joint-space circle (joints " +
                    joined({kPeraJointNames.begin(), kPeraJointNames.end()}) +
                    "); this robot's joints are " + joined(names) +
                    ": use type cartesian_circle (a circle of the tool frame for any arm)");
  }
  // The circle is defined through the controller model's forearm length.
  const double l2 = forearm_length(s.controller.model);
  if (!(l2 > 0.0)) {
    ctx.fail_at("trajectory.type",
                "the controller's URDF has no frame beyond its last joint (like the PERA's "
                "tool0) to give the circle's forearm length");
  }
  if (!(t.radius < l2)) {
    ctx.fail_at("trajectory.radius",
                "must be smaller than the controller model's forearm length L2 = " +
                    common::format_number(l2) + " m");
  }
}

void validate_initial_state(Draft& d, const Context& ctx, int n) {
  Scenario& s = d.s;
  if (d.q) {
    require_size(ctx, "initial_state.q", *d.q, n);
    s.q0 = *d.q;
  } else {
    require_size(ctx, "initial_state.q_offset_from_desired", *d.q_offset, n);
    if (s.trajectory.approach_duration > 0.0) {
      ctx.fail_at("initial_state.q_offset_from_desired",
                  "cannot be combined with trajectory.approach_duration (the approach starts at "
                  "initial_state.q)");
    }
    // q0 is the offset from the target's first sample: compile() builds the target.
    s.q_offset = d.q_offset;
  }
  if (!ctx.written("initial_state.q_dot")) s.q_dot0 = Vector::Zero(n);
  if (s.trajectory.approach_duration > 0.0 && !s.q_dot0.isZero(0.0)) {
    ctx.fail_at("initial_state.q_dot",
                "must be zero with trajectory.approach_duration (the approach starts at rest)");
  }
  if (!ctx.written("controller.x_c0")) s.controller.x_c0 = Vector::Zero(n);
  // The physical robot's joint range: the plant's URDF (it is the arm that moves).
  const ModelSpec& robot = s.plant.model;
  if (robot.kind != ModelKind::kUrdf) return;
  const Vector lower = robot.description->lower_limits();
  const Vector upper = robot.description->upper_limits();
  const std::string key = "initial_state.q";
  for (int i = 0; d.q && i < n; ++i) {
    if (!(s.q0(i) >= lower(i) && s.q0(i) <= upper(i))) {
      ctx.fail_at(key + "[" + std::to_string(i) + "]",
                  "starts joint '" + joint_name(*robot.description, i) + "' at " +
                      common::format_number(s.q0(i)) + " rad, outside its URDF limits [" +
                      common::format_number(lower(i)) + ", " + common::format_number(upper(i)) +
                      "]");
    }
  }
  if (s.trajectory.kind == TrajectoryKind::kHold)
    check_within_limits(s, ctx, "trajectory.q", s.trajectory.hold_q, "holds");
}

// A URDF robot's limits come from its <limit effort> (the plant's robot first, it is the
// physical one); a scenario may lower them, never raise them. The paper's model has none of its
// own: the PERA's motors by default.
void validate_torque_limits(Scenario& s, const Context& ctx, int n) {
  const ModelSpec& limited =
      s.plant.model.kind == ModelKind::kUrdf ? s.plant.model : s.controller.model;
  const bool from_urdf = limited.kind == ModelKind::kUrdf;
  const Vector urdf_limits = from_urdf ? limited.description->effort_limits() : Vector();
  if (!ctx.written("torque_limits")) {
    s.torque_limits = from_urdf ? urdf_limits : pera_motor_limits();
    if (s.torque_limits.size() != n) {
      ctx.fail_at("torque_limits",
                  "the PERA's default motor limits are for 3 joints, this robot "
                  "has " +
                      std::to_string(n) + ": give torque_limits");
    }
    return;
  }
  for (int i = 0; from_urdf && i < n; ++i) {
    if (s.torque_limits(i) > urdf_limits(i)) {
      ctx.fail_at("torque_limits[" + std::to_string(i) + "]",
                  "must not exceed the URDF's effort limit of joint '" +
                      joint_name(*limited.description, i) + "' (" +
                      common::format_number(urdf_limits(i)) +
                      " N m): a scenario may lower limits, never raise them");
    }
  }
}

// The plant's masses changed (sizes were checked with the other vectors): the plant gets its own
// copy of the description, the controller's model keeps the file's even when both name one URDF.
void apply_mass_changes(Scenario& s, const Context& ctx) {
  const urdf::MassChanges& changes = s.plant.masses;
  if (changes.empty()) return;
  ModelSpec& robot = s.plant.model;
  const char* key = changes.payload ? "plant.payload" : "plant.mass_scale";
  if (robot.kind != ModelKind::kUrdf) {
    ctx.fail_at(key,
                "needs a URDF plant (the paper's analytic model's masses are plant.parameters)");
  }
  if (changes.payload && !changes.payload->link.empty() &&
      robot.description->link_index(changes.payload->link) < 0) {
    std::string links;
    for (const urdf::Link& l : robot.description->links()) {
      if (!links.empty()) links += ", ";
      links += l.name;
    }
    ctx.fail_at("plant.payload.link", "no link '" + shown(changes.payload->link) +
                                          "' in the plant's URDF (its links: " + links + ")");
  }
  try {
    robot.description = std::make_shared<const urdf::RobotDescription>(
        urdf::with_mass_changes(*robot.description, changes));
  } catch (const urdf::DescriptionError& e) {
    ctx.fail_at(changes.payload ? "plant.payload.link" : "plant.mass_scale", e.what());
  }
}

void validate_stage(Draft& d, const Context& ctx) {
  Scenario& s = d.s;
  const int n = model_dof(s.plant.model);
  validate_timing(s, ctx, n);
  validate_sizes(s, ctx, n);
  validate_trajectory(d, ctx, n);
  validate_initial_state(d, ctx, n);
  validate_torque_limits(s, ctx, n);
  apply_mass_changes(s, ctx);
  if (s.plant.model.kind != ModelKind::kUrdf && s.plant.joint_limits &&
      d.plant_joint_limits_written) {
    ctx.fail_at("plant.joint_limits", "the paper's analytic model has no joint limits");
  }
  if (s.plant.model.kind != ModelKind::kUrdf) s.plant.joint_limits = false;
  if (!ctx.written("output.dir")) s.output.dir = "runs/" + s.name;
}

// The start of the second document of a YAML stream, if it has one (the other events ignored).
class DocumentStarts final : public YAML::EventHandler {
 public:
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++count_ == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  int count_ = 0;
};

Scenario parse_with_context(const std::string& text, Context ctx,
                            const std::vector<Override>& overrides, const UrdfReader& read_urdf) {
  YAML::Node root;
  std::optional<YAML::Mark> second;
  try {
    root = YAML::Load(text);
    // YAML::Load reads the first document and ignores the rest, so that the keys of a second
    // one (two files concatenated) went unchecked: the stream's events say whether there is
    // one. Not YAML::LoadAll: yaml-cpp 0.7 loops for ever, allocating, on some inputs
    // (",#\xe7\xff", found by the fuzz target); here the parser runs twice at most.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts) && parser.HandleNextDocument(starts)) {
      second = starts.second;
    }
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(ctx.source + ":" + std::to_string(e.mark.line + 1) + ":" +
                            std::to_string(e.mark.column + 1),
                        "", "YAML syntax error: " + shown(e.msg));
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw ScenarioError(ctx.source, "", "empty scenario (expected a mapping of keys to values)");
  }
  if (!root.IsMap()) ctx.fail("", root, "expected a mapping of keys to values at the top");
  if (second) {
    throw ScenarioError(ctx.source + ":" + std::to_string(second->line + 1) + ":" +
                            std::to_string(second->column + 1),
                        "", "a second YAML document (after '---'): a scenario is one document");
  }
  for (const auto& o : overrides) apply_override(root, o, ctx);
  Draft d = parse_stage(root, ctx);
  d.opens_files = !read_urdf;
  resolve_stage(d, ctx, read_urdf);
  validate_stage(d, ctx);
  YAML::Emitter out;
  out << root;
  d.s.resolved_yaml = std::string(out.c_str()) + "\n";
  d.s.locations = std::make_shared<const SpecLocations>(SpecLocations{ctx.source, ctx.locations});
  return std::move(d.s);
}

}  // namespace

Scenario parse_spec(const std::string& yaml_text, const std::string& source_name,
                    const std::vector<Override>& overrides, const UrdfReader& read_urdf) {
  return parse_with_context(yaml_text, Context{source_name, {}, {}}, overrides, read_urdf);
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides, const UrdfReader& read_urdf) {
  return compile(parse_spec(yaml_text, source_name, overrides, read_urdf))->scenario();
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  return compile(load_spec(path, overrides))->scenario();
}

std::shared_ptr<const Setup> load_setup(const std::string& path,
                                        const std::vector<Override>& overrides,
                                        const Setup* previous) {
  return compile(load_spec(path, overrides), previous);
}

Scenario load_spec(const std::string& path, const std::vector<Override>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ScenarioError(path, "", "is a folder, not a scenario file");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
    throw ScenarioError(path, "", "is not a regular file");
  }
  // Bounded: a scenario is a few kB; reading stops past the limit instead of filling memory.
  std::string text;
  const common::BoundedRead read = common::read_bounded_file(path, kMaxScenarioBytes, text);
  if (read == common::BoundedRead::kCannotOpen) {
    throw ScenarioError(path, "", "cannot open the scenario file");
  }
  if (read == common::BoundedRead::kTooLarge) {
    throw ScenarioError(
        path, "",
        "larger than " + std::to_string(kMaxScenarioBytes >> 20) + " MB: not a scenario file");
  }
  return parse_spec(text, path, overrides);
}

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> keys = [] {
    const Scenario s;
    const PlantSpec& p = s.plant;
    auto number = [](double x) { return common::format_number(x); };
    auto boolean = [](bool b) { return std::string(b ? "true" : "false"); };
    return std::vector<ScenarioKey>{
        {"name", ""},
        {"duration", ""},
        {"control_period", number(s.control_period)},
        {"plant", ""},
        {"plant.type", ""},
        {"plant.model", ""},
        {"plant.urdf", kDefaultUrdf},
        {"plant.parameters", ""},
        {"plant.substep", number(p.substep)},
        {"plant.physics_step", number(p.bullet.physics_step)},
        {"plant.integrator",
         p.bullet.integrator == plant::BulletIntegrator::kRk4 ? "rk4" : "euler"},
        {"plant.collision_shapes", boolean(p.bullet.collision_shapes)},
        {"plant.joint_limits", boolean(p.joint_limits)},
        {"plant.friction", ""},
        {"plant.friction.viscous", ""},
        {"plant.friction.coulomb", ""},
        {"plant.friction.coulomb_velocity", number(p.friction.coulomb_velocity)},
        {"plant.sensors", ""},
        {"plant.sensors.counts_per_revolution", ""},
        {"plant.sensors.noise_std", ""},
        {"plant.sensors.seed", std::to_string(p.sensors.seed)},
        {"plant.sensors.delay_ticks", std::to_string(p.sensors.delay_ticks)},
        {"plant.mass_scale", ""},
        {"plant.payload", ""},
        {"plant.payload.mass", ""},
        {"plant.payload.link", ""},
        {"plant.payload.position", "[0, 0, 0]"},
        {"initial_state", ""},
        {"initial_state.q", ""},
        {"initial_state.q_offset_from_desired", ""},
        {"initial_state.q_dot", ""},
        {"trajectory", ""},
        {"trajectory.type", ""},
        {"trajectory.radius", ""},
        {"trajectory.period", ""},
        {"trajectory.q", ""},
        {"trajectory.times", ""},
        {"trajectory.velocities", ""},
        {"trajectory.file", ""},
        {"trajectory.center", ""},
        {"trajectory.normal", ""},
        {"trajectory.start_angle", number(s.trajectory.start_angle)},
        {"trajectory.tool_frame", ""},
        {"trajectory.points", ""},
        {"trajectory.posture", ""},
        {"trajectory.approach_duration", number(s.trajectory.approach_duration)},
        {"controller", ""},
        {"controller.type", ""},
        {"controller.model", ""},
        {"controller.urdf", kDefaultUrdf},
        {"controller.parameters", ""},
        {"controller.alpha", ""},
        {"controller.beta", ""},
        {"controller.K_I", ""},
        {"controller.K_c", ""},
        {"controller.R_c", ""},
        {"controller.gains", ""},
        {"controller.bandwidth", ""},
        {"controller.x_c0", ""},
        {"controller.K_p", ""},
        {"controller.K_d", ""},
        {"controller.velocity_cutoff", ""},
        {"torque_limits", ""},
        {"metrics", ""},
        {"metrics.settle_time", number(s.settle_time)},
        {"output", ""},
        {"output.dir", ""},
        {"output.decimation", ""},
        {"output.snapshots", ""},
        {"output.figures", boolean(s.output.figures)},
        {"output.lyapunov", boolean(s.output.lyapunov)},
        {"output.video", boolean(s.output.video)},
        {"budget", ""},
        {"budget.max_ticks", number(s.budget.max_ticks)},
        {"budget.max_plant_steps_per_tick", number(s.budget.max_plant_steps_per_tick)},
        {"budget.max_output_bytes", number(s.budget.max_output_bytes)},
        {"budget.max_pictures", number(s.budget.max_pictures)},
        {"budget.max_path_samples", number(s.budget.max_path_samples)},
    };
  }();
  return keys;
}

void check_builds(const Setup& setup) {
  // The same construction as a run: whatever a constructor rejects is found here.
  try {
    const RunParts parts = setup.make_parts();
  } catch (const std::exception& e) {
    throw ScenarioError(setup.scenario().source, "",
                        std::string("cannot build the run: ") + e.what());
  }
}

}  // namespace pera::scenario
