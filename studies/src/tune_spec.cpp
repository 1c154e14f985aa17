// Reading a tune file (tune.hpp): each key checked where it stands, and every free gain's bounds
// and every variation validated against the base scenario as --set would, before any run.
#include "pera/studies/tune.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "gain_override.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/yaml_location.hpp"
#include "study_file.hpp"

namespace pera::studies {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& key,
                       const std::string& message) {
  scenario::fail_at_node(source, node, key, message);
}

std::vector<double> numbers(const std::string& source, const YAML::Node& node,
                            const std::string& key) {
  if (!node.IsSequence() || node.size() == 0) fail(source, node, key, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& v : node) {
    double x = 0.0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(source, v, key, "expected a number");
    }
    if (!(x > 0.0) || !std::isfinite(x)) fail(source, v, key, "must be positive and finite");
    out.push_back(x);
  }
  return out;
}

// The tune file's YAML: a mapping of the known keys.
YAML::Node read_root(const std::string& path) {
  std::string text;
  return read_study_file(path, "tune", "base, free",
                         {"base", "free", "objective", "variations", "budget", "seed"}, text);
}

// base: its path relative to the tune file's folder, compiled once for every later check.
void read_base(const std::string& path, const YAML::Node& root, TuneSpec& spec) {
  if (!root["base"] || !root["base"].IsScalar()) fail(path, root, "base", "missing");
  const fs::path base(root["base"].Scalar());
  spec.base =
      (base.is_absolute() ? base : fs::path(path).parent_path() / base).lexically_normal().string();
  try {
    spec.base_setup = scenario::load_setup(spec.base);
  } catch (const scenario::ScenarioError& e) {
    fail(path, root["base"], "base", std::string("the base scenario: ") + e.what());
  }
}

// One entry of free, key: {min: [...], max: [...]}; the base scenario must take the gain at
// either bound.
TuneFree read_free(const std::string& path, const YAML::Node& key, const YAML::Node& bounds,
                   const TuneSpec& spec) {
  TuneFree f;
  f.key = key.Scalar();
  const std::string at = "free." + f.key;
  // yaml-cpp keeps a mapping's repeated keys: a gain freed twice would be two search dimensions,
  // the first undone by the second's override in every run.
  for (const TuneFree& other : spec.free) {
    if (other.key == f.key) fail(path, key, at, "freed twice");
  }
  if (!bounds.IsMap() || !bounds["min"] || !bounds["max"] || bounds.size() != 2) {
    fail(path, bounds, at, "expected {min: [...], max: [...]}");
  }
  f.min = numbers(path, bounds["min"], at + ".min");
  f.max = numbers(path, bounds["max"], at + ".max");
  if (f.min.size() != f.max.size()) fail(path, bounds, at, "min and max of different lengths");
  for (std::size_t i = 0; i < f.min.size(); ++i) {
    if (!(f.min[i] <= f.max[i])) fail(path, bounds, at, "needs min <= max");
  }
  for (const auto& bound : {f.min, f.max}) {
    try {
      (void)scenario::load_setup(spec.base, {gain_override(f.key, bound)}, spec.base_setup.get());
    } catch (const scenario::ScenarioError& e) {
      fail(path, key, at, e.what());
    }
  }
  return f;
}

// One entry of variations (at: its key path in messages), a mapping of key paths to values, as
// the --set overrides it stands for; the base scenario must take them.
std::vector<scenario::Override> read_variation(const std::string& path, const YAML::Node& v,
                                               const std::string& at, const TuneSpec& spec) {
  if (!v.IsMap() || v.size() == 0) fail(path, v, at, "expected {key.path: value}");
  std::vector<scenario::Override> set;
  for (const auto& kv : v) {
    YAML::Emitter out;
    out.SetMapFormat(YAML::Flow);
    out.SetSeqFormat(YAML::Flow);
    out << kv.second;
    set.push_back({kv.first.Scalar() + "=" + out.c_str()});
  }
  try {
    (void)scenario::load_setup(spec.base, set, spec.base_setup.get());
  } catch (const scenario::ScenarioError& e) {
    fail(path, v, at, e.what());
  }
  return set;
}

void read_objective(const std::string& path, const YAML::Node& root, TuneSpec& spec) {
  if (!root["objective"]) return;
  spec.objective = root["objective"].Scalar();
  if (spec.objective != "max_abs_error_after_settle" &&
      spec.objective != "rms_error_after_settle") {
    fail(path, root["objective"], "objective",
         "expected max_abs_error_after_settle or rms_error_after_settle");
  }
}

void read_variations(const std::string& path, const YAML::Node& root, TuneSpec& spec) {
  const YAML::Node v = root["variations"];
  if (!v) return;
  if (!v.IsSequence()) fail(path, v, "variations", "expected a list of override mappings");
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = "variations[" + std::to_string(i) + "]";
    spec.variations.push_back(read_variation(path, v[i], at, spec));
  }
}

// budget and seed, where given (else the defaults of TuneSpec).
void read_budget_and_seed(const std::string& path, const YAML::Node& root, TuneSpec& spec) {
  if (root["budget"]) {
    const double b = root["budget"].as<double>(0.0);
    if (!(b >= 1.0 && b <= 1e5 && b == std::floor(b))) {
      fail(path, root["budget"], "budget", "must be a whole number of evaluations in 1..1e5");
    }
    spec.budget = static_cast<long>(b);
  }
  if (root["seed"]) {
    const double s = root["seed"].as<double>(-1.0);
    if (!(s >= 0.0 && s <= 9e15 && s == std::floor(s))) {
      fail(path, root["seed"], "seed", "must be a whole number in [0, 9e15]");
    }
    spec.seed = static_cast<std::uint64_t>(s);
  }
}

}  // namespace

TuneSpec load_tune(const std::string& path) {
  TuneSpec spec;
  spec.source = path;
  const YAML::Node root = read_root(path);
  read_base(path, root, spec);
  const YAML::Node free = root["free"];
  if (!free || !free.IsMap() || free.size() == 0) {
    fail(path, free ? free : root, "free", "expected a mapping of gain key paths to {min, max}");
  }
  for (const auto& kv : free) spec.free.push_back(read_free(path, kv.first, kv.second, spec));
  read_objective(path, root, spec);
  read_variations(path, root, spec);
  read_budget_and_seed(path, root, spec);
  return spec;
}

}  // namespace pera::studies
