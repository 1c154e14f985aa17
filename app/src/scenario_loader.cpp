#include "pera/app/scenario_loader.hpp"

#include "pera/app/number_text.hpp"
#include "pera/app/resource_paths.hpp"
#include "pera/app/scenario_setup.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

namespace pera::app {

ScenarioError::ScenarioError(std::string location, std::string key_path, std::string message)
    : std::runtime_error(location + ": " + (key_path.empty() ? "" : key_path + ": ") + message),
      location_(std::move(location)),
      key_path_(std::move(key_path)),
      detail_(std::move(message)) {}

long Scenario::periods() const { return std::lround(duration / control_period); }

namespace {

// Where values came from: the file, or a --set override (whose nodes have no useful mark).
struct Context {
  std::string source;
  std::vector<std::pair<std::string, std::string>> overrides;  // key path, "--set text"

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

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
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

// Reads the keys of one YAML mapping, remembering which ones the schema knows, so that
// finish() can reject the rest (Drake's loader rejects unknown keys by default, and so do we).
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const Context& ctx)
      : node_(node), path_(std::move(path)), ctx_(ctx) {
    if (!node_.IsMap()) {
      ctx_.fail(path_.empty() ? std::string() : path_, node_,
                "expected a mapping of keys to values, got " + describe(node_));
    }
    std::vector<std::string> seen;
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      for (const auto& s : seen) {
        if (s == key) ctx_.fail(join(path_, key), kv.first, "duplicate key");
      }
      seen.push_back(key);
    }
  }

  bool has(const std::string& key) {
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
                    "missing (required); is '" + other + "' a misspelling of it?");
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
        ctx_.fail(join(path_, key), kv.first, "unknown key (expected one of: " + expected + ")");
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
  if (!node.IsScalar()) ctx.fail(path, node, "expected a number, got " + describe(node));
  const std::string& s = node.Scalar();
  double value = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || first == last) {
    ctx.fail(path, node, "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(value)) ctx.fail(path, node, "expected a finite number, got '" + s + "'");
  return value;
}

double read_positive(const YAML::Node& node, const std::string& path, const Context& ctx) {
  const double v = read_number(node, path, ctx);
  if (!(v > 0.0)) ctx.fail(path, node, "must be positive (not " + node.Scalar() + ")");
  return v;
}

long read_integer(const YAML::Node& node, const std::string& path, const Context& ctx) {
  if (!node.IsScalar()) ctx.fail(path, node, "expected a whole number, got " + describe(node));
  const std::string& s = node.Scalar();
  long value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) {
    ctx.fail(path, node, "expected a whole number, got '" + s + "'");
  }
  return value;
}

std::string read_word(const YAML::Node& node, const std::string& path, const Context& ctx,
                      const std::vector<std::string>& choices) {
  if (!node.IsScalar()) ctx.fail(path, node, "expected a word, got " + describe(node));
  const std::string& s = node.Scalar();
  std::string list;
  for (const auto& c : choices) {
    if (c == s) return s;
    list += (list.empty() ? "" : ", ") + c;
  }
  ctx.fail(path, node, "unknown value '" + s + "' (expected one of: " + list + ")");
}

enum class Sign { kAny, kPositive, kNonNegative };

Vector read_vector(const YAML::Node& node, const std::string& path, const Context& ctx, int n,
                   Sign sign = Sign::kAny) {
  if (!node.IsSequence()) {
    ctx.fail(path, node,
             "expected a list of " + std::to_string(n) + " numbers, got " + describe(node));
  }
  if (static_cast<int>(node.size()) != n) {
    ctx.fail(path, node,
             "expected a list of " + std::to_string(n) + " numbers (one per joint), got " +
                 std::to_string(node.size()));
  }
  Vector v(n);
  for (int i = 0; i < n; ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const YAML::Node item = node[static_cast<std::size_t>(i)];
    v(i) = read_number(item, p, ctx);
    if (sign == Sign::kPositive && !(v(i) > 0.0)) {
      ctx.fail(p, item, "must be positive (not " + item.Scalar() + ")");
    }
    if (sign == Sign::kNonNegative && !(v(i) >= 0.0)) {
      ctx.fail(p, item, "must not be negative (not " + item.Scalar() + ")");
    }
  }
  return v;
}

// The PERA's motor limits [N m] (DESIGN.md), the default for the paper's analytic model.
Vector pera_motor_limits() {
  Vector v(3);
  v << 18.77, 3.32, 7.72;
  return v;
}

// A URDF path as written in a scenario: absolute, or relative to the scenario file's folder or
// one of its parents (so "assets/pera/pera.urdf" works from configs/ and from tests/ alike),
// to the working directory, or to the data folder (so that the installed pera finds the
// installed PERA's from anywhere). The default is the PERA's.
constexpr const char* kDefaultUrdf = "assets/pera/pera.urdf";

std::string resolve_urdf(const std::string& written, const Context& ctx) {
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
    if (const fs::path data = fs::path(data_dir()) / p; fs::is_regular_file(data, ec)) {
      return data.lexically_normal().string();
    }
  }
  return fs::absolute(p, ec).lexically_normal().string();
}

// Loaded URDFs of this scenario by resolved path: plant and controller share one description.
using DescriptionCache =
    std::vector<std::pair<std::string, std::shared_ptr<const urdf::RobotDescription>>>;

ModelSpec read_model(MapReader& section, const Context& ctx, DescriptionCache& cache,
                     const std::vector<std::string>& choices = {"paper", "urdf"},
                     const std::string& default_type = "") {
  ModelSpec spec;
  const std::string model_key = section.path("model");
  if (!default_type.empty() && !section.has("model")) {
    spec.type = default_type;
  } else {
    spec.type = read_word(section.at("model"), model_key, ctx, choices);
  }
  if (spec.type == "urdf") {
    section.forbid("parameters",
                   "belongs to model 'paper' (a URDF model's parameters are the file)");
    std::string written = kDefaultUrdf;
    YAML::Node where = section.node();
    if (section.has("urdf")) {
      where.reset(section.node()["urdf"]);  // reset, not =: assignment writes through
      if (!where.IsScalar() || where.Scalar().empty()) {
        ctx.fail(section.path("urdf"), where, "expected a file path");
      }
      written = where.Scalar();
    }
    spec.urdf = resolve_urdf(written, ctx);
    for (const auto& [path, d] : cache) {
      if (path == spec.urdf) spec.description = d;
    }
    if (!spec.description && !std::filesystem::is_regular_file(spec.urdf)) {
      ctx.fail(section.path("urdf"), where,
               "URDF file '" + written +
                   "' not found (looked next to the scenario, in its parent folders and in the "
                   "working directory)");
    }
    if (!spec.description) {
      try {
        spec.description =
            std::make_shared<const urdf::RobotDescription>(urdf::RobotDescription::load(spec.urdf));
      } catch (const urdf::DescriptionError& e) {
        ctx.fail(section.path("urdf"), where, e.what());
      }
      cache.emplace_back(spec.urdf, spec.description);
    }
    return spec;
  }
  section.forbid("urdf", "belongs to model 'urdf'");
  if (section.has("parameters")) {
    MapReader p(section.node()["parameters"], section.path("parameters"), ctx);
    auto param = [&](const char* key, double& value) {
      if (p.has(key)) value = read_positive(p.node()[key], p.path(key), ctx);
    };
    model::PaperModelParameters& m = spec.paper;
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
  return spec;
}

int model_dof(const ModelSpec& m) { return m.type == "urdf" ? m.description->dof() : 3; }

plant::JointFriction read_friction(const YAML::Node& node, const Context& ctx, int n) {
  MapReader f(node, "plant.friction", ctx);
  plant::JointFriction friction;
  if (f.has("viscous")) {
    friction.viscous =
        read_vector(node["viscous"], "plant.friction.viscous", ctx, n, Sign::kNonNegative);
  }
  if (f.has("coulomb")) {
    friction.coulomb =
        read_vector(node["coulomb"], "plant.friction.coulomb", ctx, n, Sign::kNonNegative);
  }
  if (f.has("coulomb_velocity")) {
    friction.coulomb_velocity =
        read_positive(node["coulomb_velocity"], "plant.friction.coulomb_velocity", ctx);
  }
  f.finish();
  return friction;
}

plant::SensorOptions read_sensors(const YAML::Node& node, const Context& ctx, int n) {
  MapReader r(node, "plant.sensors", ctx);
  plant::SensorOptions o;
  if (r.has("counts_per_revolution")) {
    const YAML::Node c = node["counts_per_revolution"];
    o.counts_per_revolution = read_integer(c, "plant.sensors.counts_per_revolution", ctx);
    if (o.counts_per_revolution < 1) {
      ctx.fail("plant.sensors.counts_per_revolution", c, "must be at least 1 (omit it for none)");
    }
  }
  if (r.has("noise_std")) {
    o.noise_std =
        read_vector(node["noise_std"], "plant.sensors.noise_std", ctx, n, Sign::kNonNegative);
  }
  if (r.has("seed")) {
    const YAML::Node c = node["seed"];
    const long seed = read_integer(c, "plant.sensors.seed", ctx);
    if (seed < 0) ctx.fail("plant.sensors.seed", c, "must not be negative");
    o.seed = static_cast<std::uint64_t>(seed);
  }
  if (r.has("delay_ticks")) {
    const YAML::Node c = node["delay_ticks"];
    const long d = read_integer(c, "plant.sensors.delay_ticks", ctx);
    if (d < 0 || d > 1000) ctx.fail("plant.sensors.delay_ticks", c, "must be in 0..1000");
    o.delay_ticks = static_cast<int>(d);
  }
  r.finish();
  return o;
}

bool read_bool(const YAML::Node& node, const std::string& path, const Context& ctx) {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  ctx.fail(path, node, "expected true or false, got " + describe(node));
}

Eigen::Vector3d read_point(const YAML::Node& node, const std::string& path, const Context& ctx) {
  const Vector v = read_vector(node, path, ctx, 3);
  return Eigen::Vector3d(v(0), v(1), v(2));
}

double read_in_range(const YAML::Node& node, const std::string& path, const Context& ctx,
                     double low, double high) {
  const double v = read_number(node, path, ctx);
  if (!(v >= low && v <= high)) {
    ctx.fail(path, node,
             "must be in [" + format_number(low) + ", " + format_number(high) + "] (not " +
                 node.Scalar() + ")");
  }
  return v;
}

SnapshotSpec read_snapshots(const YAML::Node& node, const std::string& path, const Context& ctx,
                            double duration) {
  SnapshotSpec spec;
  MapReader m(node, path, ctx);
  if (m.has("times")) {
    const YAML::Node t = m.node()["times"];
    if (!t.IsSequence()) ctx.fail(m.path("times"), t, "expected a list of times in seconds");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string p = m.path("times") + "[" + std::to_string(i) + "]";
      spec.times.push_back(read_in_range(t[i], p, ctx, 0.0, duration));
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
    c.finish();
  }
  m.finish();
  return spec;
}

Scenario read_scenario(const YAML::Node& root, const Context& ctx) {
  Scenario s;
  MapReader top(root, "", ctx);
  s.source = ctx.source;
  if (top.has("name")) {
    const YAML::Node n = root["name"];
    if (!n.IsScalar() || n.Scalar().empty()) ctx.fail("name", n, "expected a word");
    s.name = n.Scalar();
    for (char c : s.name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
        ctx.fail("name", n, "use letters, digits, '_', '-' and '.' only (it names files)");
      }
    }
  } else {
    s.name = std::filesystem::path(ctx.source).stem().string();
  }

  s.duration = read_positive(top.at("duration"), "duration", ctx);
  if (top.has("control_period")) {
    s.control_period = read_positive(root["control_period"], "control_period", ctx);
  }
  if (s.control_period > s.duration) {
    ctx.fail("control_period", root["control_period"],
             "must not exceed the duration (" + format_number(s.duration) + " s)");
  }
  const double ticks = s.duration / s.control_period;
  if (std::abs(ticks - std::round(ticks)) > 1e-6 * ticks) {
    ctx.fail("duration", root["duration"],
             "must be a whole number of control periods (" + format_short(ticks) + " here)");
  }
  if (ticks > 1e9) ctx.fail("control_period", root["control_period"], "too small: over 1e9 ticks");

  // Plant.
  DescriptionCache urdfs;
  {
    MapReader p(top.at("plant"), "plant", ctx);
    s.plant.type = read_word(p.at("type"), "plant.type", ctx, {"model", "bullet"});
    if (s.plant.type == "bullet") {
      // Bullet simulates the physical arm: a URDF robot, never the paper's analytic model.
      s.plant.model = read_model(p, ctx, urdfs, {"urdf"}, "urdf");
      p.forbid("substep", "belongs to plant type 'model' (the Bullet plant has physics_step)");
      if (p.has("physics_step")) {
        const YAML::Node h = p.node()["physics_step"];
        s.plant.bullet.physics_step = read_positive(h, "plant.physics_step", ctx);
        const double steps = s.control_period / s.plant.bullet.physics_step;
        if (!(std::round(steps) >= 1.0) || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
          ctx.fail("plant.physics_step", h,
                   "must divide the control period (" + format_number(s.control_period) +
                       " s) into a whole number of steps (" + format_short(steps) + " here)");
        }
      }
      if (p.has("integrator")) {
        s.plant.bullet.integrator =
            read_word(p.node()["integrator"], "plant.integrator", ctx, {"rk4", "euler"}) == "rk4"
                ? plant::BulletIntegrator::kRk4
                : plant::BulletIntegrator::kSemiImplicitEuler;
      }
      if (p.has("collision_shapes")) {
        s.plant.bullet.collision_shapes =
            read_word(p.node()["collision_shapes"], "plant.collision_shapes", ctx,
                      {"true", "false"}) == "true";
      }
      if (p.has("friction")) {
        s.plant.friction = read_friction(p.node()["friction"], ctx, model_dof(s.plant.model));
      }
    } else {
      s.plant.model = read_model(p, ctx, urdfs);
      if (p.has("substep")) {
        s.plant.substep = read_positive(p.node()["substep"], "plant.substep", ctx);
      }
      for (const char* key : {"physics_step", "integrator", "collision_shapes", "friction"}) {
        p.forbid(key, "belongs to plant type 'bullet'");
      }
    }
    if (p.has("sensors")) {
      s.plant.sensors = read_sensors(p.node()["sensors"], ctx, model_dof(s.plant.model));
    }
    p.finish();
  }
  const int n = model_dof(s.plant.model);

  // Controller.
  {
    MapReader c(top.at("controller"), "controller", ctx);
    const std::string type =
        read_word(c.at("type"), "controller.type", ctx, {"saturated", "unsaturated"});
    s.controller.model = read_model(c, ctx, urdfs);
    if (model_dof(s.controller.model) != n) {
      ctx.fail("controller.model", c.node()["model"],
               "has " + std::to_string(model_dof(s.controller.model)) +
                   " joints, the plant's robot " + std::to_string(n));
    }
    control::PassivityGains& g = s.controller.gains;
    if (type == "saturated") {
      g.shaping = control::PotentialShaping::kSaturated;
      g.alpha = read_vector(c.at("alpha"), "controller.alpha", ctx, n, Sign::kPositive);
      g.beta = read_vector(c.at("beta"), "controller.beta", ctx, n, Sign::kPositive);
      c.forbid("K_I", "belongs to controller type 'unsaturated' (Proposition 1)");
    } else {
      g.shaping = control::PotentialShaping::kLinear;
      g.k_i = read_vector(c.at("K_I"), "controller.K_I", ctx, n, Sign::kPositive);
      c.forbid("alpha", "belongs to controller type 'saturated' (Proposition 3)");
      c.forbid("beta", "belongs to controller type 'saturated' (Proposition 3)");
    }
    g.k_c = read_vector(c.at("K_c"), "controller.K_c", ctx, n, Sign::kPositive);
    g.r_c = read_vector(c.at("R_c"), "controller.R_c", ctx, n, Sign::kPositive);
    s.controller.x_c0 = Vector::Zero(n);
    if (c.has("x_c0")) s.controller.x_c0 = read_vector(c.node()["x_c0"], "controller.x_c0", ctx, n);
    c.finish();
  }

  // Trajectory (read before the initial state: an offset start is relative to q_d(0)).
  {
    MapReader t(top.at("trajectory"), "trajectory", ctx);
    s.trajectory.type = read_word(t.at("type"), "trajectory.type", ctx, {"circle", "hold"});
    if (s.trajectory.type == "circle") {
      s.trajectory.radius = read_positive(t.at("radius"), "trajectory.radius", ctx);
      if (n != 3) {
        ctx.fail("trajectory.type", t.node()["type"],
                 "'circle' is the PERA's 3-joint trajectory; this robot has " + std::to_string(n) +
                     " joints");
      }
      // The circle is defined through the controller model's forearm length (DESIGN.md).
      const double l2 = forearm_length(s.controller.model);
      if (!(l2 > 0.0)) {
        ctx.fail("trajectory.type", t.node()["type"],
                 "the controller's URDF has no frame beyond its last joint (like the PERA's "
                 "tool0) to give the circle's forearm length");
      }
      if (!(s.trajectory.radius < l2)) {
        ctx.fail("trajectory.radius", t.node()["radius"],
                 "must be smaller than the controller model's forearm length L2 = " +
                     format_number(l2) + " m");
      }
      s.trajectory.period = read_positive(t.at("period"), "trajectory.period", ctx);
      t.forbid("q", "belongs to trajectory type 'hold'");
    } else {
      s.trajectory.hold_q = read_vector(t.at("q"), "trajectory.q", ctx, n);
      t.forbid("radius", "belongs to trajectory type 'circle'");
      t.forbid("period", "belongs to trajectory type 'circle'");
    }
    if (t.has("approach_duration")) {
      const YAML::Node a = t.node()["approach_duration"];
      s.trajectory.approach_duration = read_number(a, "trajectory.approach_duration", ctx);
      if (s.trajectory.approach_duration < 0.0) {
        ctx.fail("trajectory.approach_duration", a, "must not be negative (0: no approach)");
      }
    }
    t.finish();
  }

  // Initial state.
  {
    MapReader i(top.at("initial_state"), "initial_state", ctx);
    const bool has_q = i.has("q");
    const bool has_offset = i.has("q_offset_from_desired");
    if (has_q == has_offset) {
      ctx.fail("initial_state", i.node(), "give exactly one of q, q_offset_from_desired");
    }
    if (has_q) {
      s.q0 = read_vector(i.node()["q"], "initial_state.q", ctx, n);
    } else {
      if (s.trajectory.approach_duration > 0.0) {
        ctx.fail("initial_state.q_offset_from_desired", i.node()["q_offset_from_desired"],
                 "cannot be combined with trajectory.approach_duration (the approach starts at "
                 "initial_state.q)");
      }
      s.q0 = read_vector(i.node()["q_offset_from_desired"], "initial_state.q_offset_from_desired",
                         ctx, n) +
             make_target_trajectory(s.trajectory, s.controller.model)->sample(0.0).q;
    }
    s.q_dot0 = Vector::Zero(n);
    if (i.has("q_dot")) s.q_dot0 = read_vector(i.node()["q_dot"], "initial_state.q_dot", ctx, n);
    if (s.trajectory.approach_duration > 0.0 && !s.q_dot0.isZero(0.0)) {
      ctx.fail("initial_state.q_dot", i.node()["q_dot"],
               "must be zero with trajectory.approach_duration (the approach starts at rest)");
    }
    i.finish();
  }

  // Torque limits: a URDF robot's come from its <limit effort> (the plant's robot first, it is
  // the physical one); a scenario may lower them, never raise them. The paper's model has none
  // of its own: the PERA's motors by default.
  const ModelSpec& limited = s.plant.model.type == "urdf" ? s.plant.model : s.controller.model;
  const bool from_urdf = limited.type == "urdf";
  const Vector urdf_limits = from_urdf ? limited.description->effort_limits() : Vector();
  s.torque_limits = from_urdf ? urdf_limits : pera_motor_limits();
  if (top.has("torque_limits")) {
    s.torque_limits = read_vector(root["torque_limits"], "torque_limits", ctx, n, Sign::kPositive);
    for (int i = 0; from_urdf && i < n; ++i) {
      if (s.torque_limits(i) > urdf_limits(i)) {
        const auto& d = *limited.description;
        const std::string joint =
            d.joints()[static_cast<std::size_t>(d.moving_joints()[static_cast<std::size_t>(i)])]
                .name;
        ctx.fail("torque_limits[" + std::to_string(i) + "]",
                 root["torque_limits"][static_cast<std::size_t>(i)],
                 "must not exceed the URDF's effort limit of joint '" + joint + "' (" +
                     format_number(urdf_limits(i)) +
                     " N m): a scenario may lower limits, never raise them");
      }
    }
  }

  if (top.has("metrics")) {
    MapReader m(root["metrics"], "metrics", ctx);
    if (m.has("settle_time")) {
      const YAML::Node st = m.node()["settle_time"];
      s.settle_time = read_number(st, "metrics.settle_time", ctx);
      if (!(s.settle_time >= 0.0 && s.settle_time < s.duration)) {
        ctx.fail("metrics.settle_time", st,
                 "must be in [0, duration) = [0, " + format_number(s.duration) + ")");
      }
    }
    m.finish();
  }

  // Recording: every 1 ms by default, whatever the control period (at least every tick).
  s.decimation = std::max(1, static_cast<int>(std::floor(1e-3 / s.control_period + 1e-9)));
  s.output_dir = "runs/" + s.name;
  if (top.has("output")) {
    MapReader o(root["output"], "output", ctx);
    if (o.has("dir")) {
      const YAML::Node d = o.node()["dir"];
      if (!d.IsScalar() || d.Scalar().empty()) ctx.fail("output.dir", d, "expected a folder path");
      s.output_dir = d.Scalar();
    }
    if (o.has("decimation")) {
      const YAML::Node d = o.node()["decimation"];
      const long k = read_integer(d, "output.decimation", ctx);
      if (k < 1 || k > 1000000) ctx.fail("output.decimation", d, "must be in 1..1000000");
      s.decimation = static_cast<int>(k);
    }
    if (o.has("snapshots")) {
      s.snapshots = read_snapshots(o.node()["snapshots"], "output.snapshots", ctx, s.duration);
    }
    if (o.has("figures")) s.figures = read_bool(o.node()["figures"], "output.figures", ctx);
    o.finish();
  }
  top.finish();
  return s;
}

// Applies `--set a.b.c=value` to the document: creates missing mappings along the path.
void apply_override(YAML::Node& root, const Override& o, Context& ctx) {
  const std::string location = "--set " + o.text;
  const auto eq = o.text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(location, "", "expected key.path=value");
  }
  const std::string path = o.text.substr(0, eq);
  const std::string value_text = o.text.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw ScenarioError(location, path, "empty key in the path");
    keys.push_back(k);
  }
  if (path.back() == '.') throw ScenarioError(location, path, "empty key in the path");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(location, path, "value is not valid YAML: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) {
    throw ScenarioError(location, path, "expected a value after '='");
  }
  YAML::Node node = root;
  std::string so_far;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    so_far = join(so_far, keys[i]);
    YAML::Node child = node[keys[i]];
    if (!child.IsDefined() || child.IsNull()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[keys[i]];
    } else if (!child.IsMap()) {
      throw ScenarioError(location, so_far, "is not a mapping, cannot set a key inside it");
    }
    node.reset(child);  // reset, not '=': assignment would overwrite the referenced node
  }
  node[keys.back()] = value;
  ctx.overrides.emplace_back(path, location);
}

Scenario parse_with_context(const std::string& text, Context ctx,
                            const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(ctx.source + ":" + std::to_string(e.mark.line + 1) + ":" +
                            std::to_string(e.mark.column + 1),
                        "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw ScenarioError(ctx.source, "", "empty scenario (expected a mapping of keys to values)");
  }
  if (!root.IsMap()) ctx.fail("", root, "expected a mapping of keys to values at the top");
  for (const auto& o : overrides) apply_override(root, o, ctx);
  Scenario s = read_scenario(root, ctx);
  YAML::Emitter out;
  out << root;
  s.resolved_yaml = std::string(out.c_str()) + "\n";
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides) {
  return parse_with_context(yaml_text, Context{source_name, {}}, overrides);
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, "", "cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides);
}

}  // namespace pera::app
