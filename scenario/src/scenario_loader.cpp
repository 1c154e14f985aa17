#include "pera/scenario/scenario_loader.hpp"

#include "pera/common/bounded_file.hpp"
#include "pera/scenario/setup.hpp"
#include "pera/scenario/yaml_location.hpp"
#include "spec_draft.hpp"
#include "yaml_reading.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <sstream>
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

namespace loader {
namespace {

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
// Stage 1, parse: the top level; each section has its reader (spec_draft.hpp).

Draft parse_stage(const YAML::Node& root, const Context& ctx) {
  Draft d;
  Scenario& s = d.s;
  MapReader top(root, "", ctx);
  s.source = ctx.source;
  s.name = std::filesystem::path(ctx.source).stem().string();
  if (top.has("name")) {
    const YAML::Node n = root["name"];
    s.name = read_text(n, "name", ctx, "a word");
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
  s.duration = read_key_number(top.at("duration"), "duration", ctx);
  if (top.has("control_period")) {
    s.control_period = read_key_number(root["control_period"], "control_period", ctx);
  }
  read_plant(top.at("plant"), ctx, d);
  read_controller(top.at("controller"), ctx, d);
  read_trajectory(top.at("trajectory"), ctx, d);
  read_initial_state(top.at("initial_state"), ctx, d);
  if (top.has("torque_limits")) {
    s.torque_limits = read_key_numbers(root["torque_limits"], "torque_limits", ctx);
  }
  if (top.has("metrics")) {
    MapReader m(root["metrics"], "metrics", ctx);
    if (m.has("certificate")) {
      s.certificate = *kind_of<CertificateMode>(
          read_key_word(m.node()["certificate"], "metrics.certificate", ctx));
    }
    if (m.has("settle_time")) {
      s.settle_time = read_key_number(m.node()["settle_time"], "metrics.settle_time", ctx);
    }
    if (m.has("error_threshold")) {
      s.error_threshold =
          read_key_number(m.node()["error_threshold"], "metrics.error_threshold", ctx);
    }
    if (m.has("coupled_loop")) {
      s.coupled_loop = read_bool(m.node()["coupled_loop"], "metrics.coupled_loop", ctx);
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
    if (path == spec.urdf) {
      spec.description = description;
      break;
    }
  }
  if (spec.description) return;
  std::error_code ec;
  if (!std::filesystem::exists(spec.urdf, ec)) ctx.fail_at(key, not_found);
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
  // A variation reads no URDF its earlier spec read: the same resolved path is the same file.
  // Only a description as the file gives it: a plant whose masses were changed
  // (plant.mass_scale, plant.payload) holds a changed copy under the file's path, which the
  // validate stage would change again.
  if (const Scenario* p = d.previous) {
    if (p->plant.model.kind == ModelKind::kUrdf && p->plant.model.description &&
        p->plant.masses.empty()) {
      cache.emplace_back(p->plant.model.urdf, p->plant.model.description);
    }
    if (p->controller.model.kind == ModelKind::kUrdf && p->controller.model.description) {
      cache.emplace_back(p->controller.model.urdf, p->controller.model.description);
    }
  }
  resolve_model(d.s.plant.model, d.plant_urdf, "plant.urdf", ctx, read_urdf, cache);
  resolve_model(d.s.controller.model, d.controller_urdf, "controller.urdf", ctx, read_urdf, cache);
}

Scenario parse_with_context(const std::string& text, Context ctx,
                            const std::vector<Override>& overrides, const UrdfReader& read_urdf,
                            const Scenario* previous = nullptr) {
  YAML::Node root;
  std::optional<YAML::Mark> second;
  try {
    root = YAML::Load(text);
    second = second_document(text);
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
  d.previous = previous;
  resolve_stage(d, ctx, read_urdf);
  if (ctx.too_many_joints) throw *ctx.too_many_joints;  // the robots' joint counts came first
  validate_stage(d, ctx);
  YAML::Emitter out;
  out << root;
  d.s.resolved_yaml = std::string(out.c_str()) + "\n";
  d.s.locations = std::make_shared<const SpecLocations>(SpecLocations{ctx.source, ctx.locations});
  return std::move(d.s);
}

}  // namespace
}  // namespace loader

using loader::Context;
using loader::parse_with_context;

Scenario parse_spec(const std::string& yaml_text, const std::string& source_name,
                    const std::vector<Override>& overrides, const UrdfReader& read_urdf) {
  return parse_with_context(yaml_text, Context{source_name, {}, {}, {}}, overrides, read_urdf);
}

Scenario parse_variation(const std::string& yaml_text, const std::string& source_name,
                         const std::vector<Override>& overrides, const Scenario& previous) {
  return parse_with_context(yaml_text, Context{source_name, {}, {}, {}}, overrides, {}, &previous);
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
  if (read == common::BoundedRead::kNotRegular) {  // became one since the check above
    throw ScenarioError(path, "", "is not a regular file");
  }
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
